#include "core/model/surface_landmarks.h"

#include "core/model/feature_ids.h"
#include "core/nurbs/closest_point.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace mf {
namespace {

// The closest point of q on surface s: Gauss-Newton from the nearest sample of a grid.
SurfaceFoot closestOn(const Surface<double>& s, const glm::dvec3& q) {
    constexpr int kGrid = 32;
    double bestU = s.uStart(), bestV = s.vStart(), best = INFINITY;
    for (int i = 0; i <= kGrid; ++i)
        for (int j = 0; j <= kGrid; ++j) {
            const double u = s.uStart() + (s.uEnd() - s.uStart()) * i / kGrid;
            const double v = s.vStart() + (s.vEnd() - s.vStart()) * j / kGrid;
            const double d = glm::distance(surfacePoint(s, u, v), q);
            if (d < best) best = d, bestU = u, bestV = v;
        }
    return refineClosestPoint(s, q, bestU, bestV);
}

// A parameter within rounding of a domain end is that end (a landmark on a boundary curve).
double snapToEnds(double t, double start, double end) {
    const double tolerance = 1e-9 * (end - start);
    return std::abs(t - start) <= tolerance ? start : std::abs(t - end) <= tolerance ? end : t;
}

// iBUG 61-63 are the upper lip's inner edge, 65-67 the lower lip's.
int lipOf(int landmark) {
    if (landmark >= 61 && landmark <= 63) return sfUpperLip;
    if (landmark >= 65 && landmark <= 67) return sfLowerLip;
    return -1;
}

}  // namespace

const std::vector<std::string> kGenericLandmarkComments = {
    "The 68 iBUG (Multi-PIE) landmarks on the generic face: l INDEX SURFACE U V, each the closest point of the",
    "ICT scan's landmark vertex (landmarks.json) on the surfaces, written by mimicface build-generic.",
};

Result<std::vector<SurfacePoint>> findSurfaceLandmarks(const SurfaceModel& model, const ObjMesh& scan,
                                                       std::span<const int> landmarkVertices) {
    if (model.features.empty()) return Error{"the model has no surfaces"};
    std::vector<SurfacePoint> out;
    for (size_t k = 0; k < landmarkVertices.size(); ++k) {
        const int vertex = landmarkVertices[k];
        if (vertex < 0 || static_cast<size_t>(vertex) >= scan.vertices.size())
            return Error{"landmark " + std::to_string(k) + " is vertex " + std::to_string(vertex) + ", outside the scan's " +
                         std::to_string(scan.vertices.size()) + " vertices"};
        const glm::dvec3 q = scan.vertices[static_cast<size_t>(vertex)];
        const int lip = model.features.size() == kSurfaceFeatureCount ? lipOf(static_cast<int>(k)) : -1;
        SurfacePoint best;
        double bestDistance = INFINITY;
        for (size_t s = 0; s < model.features.size(); ++s) {
            if (lip >= 0 && static_cast<int>(s) != lip) continue;
            const SurfaceFoot f = closestOn(model.features[s].surface, q);
            const Surface<double>& surface = model.features[s].surface;
            if (f.distance < bestDistance)
                bestDistance = f.distance,
                best = {static_cast<int>(s), snapToEnds(f.u, surface.uStart(), surface.uEnd()),
                        snapToEnds(f.v, surface.vStart(), surface.vEnd())};
        }
        out.push_back(best);
    }
    return out;
}

glm::dvec3 pointOn(const SurfaceModel& model, const SurfacePoint& p) {
    return surfacePoint(model.features[static_cast<size_t>(p.surface)].surface, p.u, p.v);
}

}  // namespace mf
