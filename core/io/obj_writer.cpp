#include "core/io/obj_writer.h"

#include "core/util/atomic_file.h"
#include "core/nurbs/grid_eval.h"

#include <cstdio>

namespace mf {
namespace {

std::vector<double> uniform(double start, double end, int count) {
    std::vector<double> t(static_cast<size_t>(count));
    for (int i = 0; i < count; ++i)
        t[static_cast<size_t>(i)] = i == count - 1 ? end : start + (end - start) * i / (count - 1);
    return t;
}

void appendLine(std::string& out, const char* format, double a, double b, double c) {
    char line[96];
    std::snprintf(line, sizeof line, format, a, b, c);
    out += line;
}

}  // namespace

Result<std::string> formatObjMesh(const SurfaceModel& model, int tess) {
    if (tess < 2 || tess > 1024) return Error{"tessellation " + std::to_string(tess) + " is outside 2..1024"};
    if (Status s = validateSurfaceModel(model); !s) return s.error();
    std::string out = "# MimicFace surface model, " + std::to_string(model.features.size()) + " surfaces, " +
                      std::to_string(tess) + " x " + std::to_string(tess) + " points each\n";
    long first = 1;  // OBJ indices start at 1
    for (const SurfaceFeature& f : model.features) {
        const Surface<double>& s = f.surface;
        auto grid = SurfaceGridEvaluator<double>::create(s, uniform(s.uStart(), s.uEnd(), tess),
                                                         uniform(s.vStart(), s.vEnd(), tess));
        if (!grid) return Error{"surface " + std::to_string(f.id) + ": " + grid.error().message};
        std::vector<Vec3<double>> points(grid->numPoints()), normals(grid->numPoints());
        if (Status e = grid->positionsNormals(points, normals); !e) return e.error();
        out += "o " + f.description + "\n";
        for (const auto& p : points) appendLine(out, "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
        for (const auto& n : normals) appendLine(out, "vn %.6f %.6f %.6f\n", n.x, n.y, n.z);
        // Vertex (i, j) is i * tess + j; (u, v) counter-clockwise, so the faces face N = Su x Sv.
        for (int i = 0; i + 1 < tess; ++i)
            for (int j = 0; j + 1 < tess; ++j) {
                const long a = first + i * tess + j, b = a + tess, c = b + 1, d = a + 1;
                out += "f " + std::to_string(a) + "//" + std::to_string(a) + " " + std::to_string(b) + "//" +
                       std::to_string(b) + " " + std::to_string(c) + "//" + std::to_string(c) + "\n";
                out += "f " + std::to_string(a) + "//" + std::to_string(a) + " " + std::to_string(c) + "//" +
                       std::to_string(c) + " " + std::to_string(d) + "//" + std::to_string(d) + "\n";
            }
        first += static_cast<long>(tess) * tess;
    }
    return out;
}

Status writeObjMesh(const std::string& path, const SurfaceModel& model, int tess) {
    auto text = formatObjMesh(model, tess);
    if (!text) return Error{path + ": " + text.error().message + " (nothing written)"};
    return writeFileAtomically(path, *text);
}

}  // namespace mf
