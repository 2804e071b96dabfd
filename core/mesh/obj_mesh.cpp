#include "core/mesh/obj_mesh.h"

#include "core/util/atomic_file.h"

#include <charconv>

#include <glm/geometric.hpp>
#include <cmath>

namespace mf {
namespace {

std::vector<std::string_view> splitFields(std::string_view line) {
    std::vector<std::string_view> fields;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
        if (j > i) fields.push_back(line.substr(i, j - i));
        i = j;
    }
    return fields;
}

Error lineError(const std::string& fileName, int line, const std::string& message) {
    return Error{fileName + ":" + std::to_string(line) + ": " + message};
}

bool parseNumber(std::string_view text, double& out) {
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, out);
    return ec == std::errc() && ptr == end;
}

}  // namespace

Result<ObjMesh> parseObj(std::string_view text, const std::string& fileName) {
    ObjMesh mesh;
    int lineNumber = 0;
    size_t pos = 0;
    while (pos < text.size()) {
        const size_t eol = text.find('\n', pos);
        std::string_view line = text.substr(pos, eol == std::string_view::npos ? std::string_view::npos : eol - pos);
        pos = eol == std::string_view::npos ? text.size() : eol + 1;
        ++lineNumber;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (const size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        const auto fields = splitFields(line);
        if (fields.empty()) continue;
        if (fields[0] == "v") {
            if (fields.size() != 4 && fields.size() != 5)
                return lineError(fileName, lineNumber, "a vertex needs 3 coordinates x y z (and an optional w)");
            glm::dvec3 p;
            for (int k = 0; k < 3; ++k) {
                if (!parseNumber(fields[static_cast<size_t>(k) + 1], p[k]))
                    return lineError(fileName, lineNumber, "'" + std::string(fields[static_cast<size_t>(k) + 1]) + "' is not a number");
                if (!std::isfinite(p[k]))
                    return lineError(fileName, lineNumber, "vertex coordinate '" + std::string(fields[static_cast<size_t>(k) + 1]) + "' is not finite");
            }
            mesh.vertices.push_back(p);
        } else if (fields[0] == "f") {
            if (fields.size() < 4) return lineError(fileName, lineNumber, "a face needs at least 3 corners");
            if (fields.size() - 1 > kMaxObjFaceCorners)
                return lineError(fileName, lineNumber, "a face has more than " + std::to_string(kMaxObjFaceCorners) + " corners");
            std::vector<int> face;
            for (size_t k = 1; k < fields.size(); ++k) {
                const std::string_view corner = fields[k].substr(0, fields[k].find('/'));
                long long index = 0;
                auto [ptr, ec] = std::from_chars(corner.data(), corner.data() + corner.size(), index);
                if (ec != std::errc() || ptr != corner.data() + corner.size() || index == 0)
                    return lineError(fileName, lineNumber, "face corner '" + std::string(fields[k]) + "' is not a vertex index (1-based, or negative)");
                const long long count = static_cast<long long>(mesh.vertices.size());
                const long long zeroBased = index > 0 ? index - 1 : count + index;
                if (zeroBased < 0 || zeroBased >= count)
                    return lineError(fileName, lineNumber, "face corner " + std::to_string(index) + " refers to a vertex not defined yet (" +
                                                               std::to_string(count) + " so far)");
                face.push_back(static_cast<int>(zeroBased));
            }
            for (size_t a = 0; a < face.size(); ++a)
                for (size_t b = a + 1; b < face.size(); ++b)
                    if (face[a] == face[b])
                        return lineError(fileName, lineNumber, "face uses vertex " + std::to_string(face[a] + 1) + " twice");
            for (size_t k = 1; k + 1 < face.size(); ++k) mesh.triangles.push_back({face[0], face[k], face[k + 1]});
            mesh.faces.push_back(std::move(face));
        } else if (fields[0] == "vt" || fields[0] == "vn" || fields[0] == "vp" || fields[0] == "o" || fields[0] == "g" ||
                   fields[0] == "s" || fields[0] == "usemtl" || fields[0] == "mtllib" || fields[0] == "l") {
            continue;  // not needed for a scan's geometry
        } else {
            return lineError(fileName, lineNumber, "unknown statement '" + std::string(fields[0]) + "'");
        }
    }
    if (mesh.vertices.empty()) return Error{fileName + ": no vertices"};
    return mesh;
}

std::vector<glm::dvec3> vertexNormals(const ObjMesh& mesh) {
    std::vector<glm::dvec3> normals(mesh.vertices.size(), glm::dvec3(0));
    for (const auto& t : mesh.triangles) {
        const glm::dvec3& a = mesh.vertices[static_cast<size_t>(t[0])];
        const glm::dvec3 n = glm::cross(mesh.vertices[static_cast<size_t>(t[1])] - a, mesh.vertices[static_cast<size_t>(t[2])] - a);
        for (int v : t) normals[static_cast<size_t>(v)] += n;
    }
    for (glm::dvec3& n : normals)
        if (const double length = glm::length(n); length > 0) n /= length;
    return normals;
}

Result<ObjMesh> readObj(const std::string& path) {
    auto text = readTextFile(path, kMaxObjFileBytes);
    if (!text) return text.error();
    return parseObj(*text, path);
}

}  // namespace mf
