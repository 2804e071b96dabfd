#include "core/model/segmentation.h"

#include "core/util/atomic_file.h"

#include <charconv>
#include <sstream>

namespace mf {
namespace {

bool parseInt(std::string_view text, int& out) {
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc() && ptr == text.data() + text.size();
}

}  // namespace

Result<std::vector<CurveDataPoints>> parseCurveSegmentation(std::string_view text, const std::string& fileName,
                                                            std::span<const int> landmarks, int vertexCount) {
    std::vector<CurveDataPoints> curves(kCurveFeatureCount);
    std::vector<int> definedOn(kCurveFeatureCount, 0);
    std::istringstream in{std::string(text)};
    std::string line;
    int lineNumber = 0;
    auto error = [&](const std::string& message) { return Error{fileName + ":" + std::to_string(lineNumber) + ": " + message}; };
    while (std::getline(in, line)) {
        ++lineNumber;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::istringstream fields(line);
        std::string idText, name, token;
        if (!(fields >> idText) || idText[0] == '#') continue;
        int id = -1;
        if (!parseInt(idText, id) || id < 0 || id >= kCurveFeatureCount)
            return error("'" + idText + "' is not a curve feature ID (0 to " + std::to_string(kCurveFeatureCount - 1) + ")");
        if (definedOn[static_cast<size_t>(id)] != 0)
            return error("curve " + idText + " is already defined on line " + std::to_string(definedOn[static_cast<size_t>(id)]));
        definedOn[static_cast<size_t>(id)] = lineNumber;
        if (!(fields >> name)) return error("curve " + idText + " has no name");
        CurveDataPoints& curve = curves[static_cast<size_t>(id)];
        curve.id = CurveFeatureID{id};
        curve.name = name;
        while (fields >> token) {
            int vertex = -1;
            if (token.size() > 2 && token.compare(0, 2, "lm") == 0) {
                int n = -1;
                if (!parseInt(std::string_view(token).substr(2), n) || n < 0 || static_cast<size_t>(n) >= landmarks.size())
                    return error("curve " + idText + ": '" + token + "' is not a landmark (lm0 to lm" +
                                 std::to_string(static_cast<int>(landmarks.size()) - 1) + ")");
                vertex = landmarks[static_cast<size_t>(n)];
            } else if (!parseInt(token, vertex) || vertex < 0) {
                return error("curve " + idText + ": '" + token + "' is neither a vertex index nor lmN");
            }
            if (vertex >= vertexCount)
                return error("curve " + idText + ": vertex " + std::to_string(vertex) + " (" + token + ") is outside the scan's " +
                             std::to_string(vertexCount) + " vertices");
            if (!curve.vertices.empty() && curve.vertices.back() == vertex)
                return error("curve " + idText + ": vertex " + std::to_string(vertex) + " repeats the point before it");
            curve.vertices.push_back(vertex);
        }
        if (curve.vertices.size() < 2) return error("curve " + idText + " needs at least 2 data points");
    }
    for (int id = 0; id < kCurveFeatureCount; ++id)
        if (definedOn[static_cast<size_t>(id)] == 0)
            return Error{fileName + ": curve " + std::to_string(id) + " (" + std::string(featureName(CurveFeatureID{id})) + ") is not defined"};
    return curves;
}

Result<std::vector<CurveDataPoints>> readCurveSegmentation(const std::string& path, std::span<const int> landmarks,
                                                           int vertexCount) {
    auto text = readTextFile(path);
    if (!text) return text.error();
    return parseCurveSegmentation(*text, path, landmarks, vertexCount);
}

}  // namespace mf
