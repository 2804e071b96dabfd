#include "core/model/scan_region.h"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <algorithm>
#include <cmath>

namespace mf {
namespace {

struct LoopPoint {
    glm::dvec2 at;  // projected
    glm::dvec2 uv;  // domain
};

// The boundary loop: bottom (u up), right (v up), top (u down), left (v down); a collapsed side
// contributes its first point only.
std::vector<std::pair<glm::dvec3, glm::dvec2>> boundaryLoop(const Surface<double>& s, int n) {
    std::vector<std::pair<glm::dvec3, glm::dvec2>> loop;
    const double u0 = s.uStart(), u1 = s.uEnd(), v0 = s.vStart(), v1 = s.vEnd();
    for (int side = 0; side < 4; ++side)
        for (int k = 0; k < n; ++k) {
            const double a = static_cast<double>(k) / n;
            const glm::dvec2 uv = side == 0   ? glm::dvec2(u0 + (u1 - u0) * a, v0)
                                  : side == 1 ? glm::dvec2(u1, v0 + (v1 - v0) * a)
                                  : side == 2 ? glm::dvec2(u1 - (u1 - u0) * a, v1)
                                              : glm::dvec2(u0, v1 - (v1 - v0) * a);
            const glm::dvec3 p = surfacePoint(s, uv.x, uv.y);
            if (!loop.empty() && glm::distance(loop.back().first, p) < 1e-9) continue;
            loop.emplace_back(p, uv);
        }
    if (loop.size() > 1 && glm::distance(loop.back().first, loop.front().first) < 1e-9) loop.pop_back();
    return loop;
}

double cross2(const glm::dvec2& a, const glm::dvec2& b) {
    return a.x * b.y - a.y * b.x;
}

bool inside(const std::vector<LoopPoint>& loop, const glm::dvec2& x) {
    int winding = 0;
    for (size_t i = 0; i < loop.size(); ++i) {
        const glm::dvec2 a = loop[i].at, b = loop[(i + 1) % loop.size()].at;
        if (a.y <= x.y) {
            if (b.y > x.y && cross2(b - a, x - a) > 0) ++winding;
        } else if (b.y <= x.y && cross2(b - a, x - a) < 0) {
            --winding;
        }
    }
    return winding != 0;
}

// Mean value coordinates (Hormann and Floater 2006, eq. for arbitrary polygons) of x applied to
// the loop's parameters; x strictly inside.
glm::dvec2 meanValueParameters(const std::vector<LoopPoint>& loop, const glm::dvec2& x) {
    const size_t n = loop.size();
    std::vector<glm::dvec2> d(n);
    std::vector<double> r(n), tanHalf(n);
    for (size_t i = 0; i < n; ++i) {
        d[i] = loop[i].at - x;
        r[i] = glm::length(d[i]);
        if (r[i] < 1e-12) return loop[i].uv;
    }
    for (size_t i = 0; i < n; ++i) {
        const size_t j = (i + 1) % n;
        const double area = cross2(d[i], d[j]), dot = glm::dot(d[i], d[j]);
        // tan(alpha / 2) = (r_i r_j - d_i . d_j) / (d_i x d_j); on an edge the point is the edge's blend.
        if (std::abs(area) < 1e-14 * r[i] * r[j]) {
            if (dot < 0) return (r[j] * loop[i].uv + r[i] * loop[j].uv) / (r[i] + r[j]);
            tanHalf[i] = 0;
        } else {
            tanHalf[i] = (r[i] * r[j] - dot) / area;
        }
    }
    glm::dvec2 sum(0);
    double total = 0;
    for (size_t i = 0; i < n; ++i) {
        const double w = (tanHalf[(i + n - 1) % n] + tanHalf[i]) / r[i];
        sum += w * loop[i].uv, total += w;
    }
    return sum / total;
}

}  // namespace

ScanRegion scanRegion(const Surface<double>& patch, std::span<const glm::dvec3> vertices,
                      std::span<const glm::dvec3> normals, const ScanRegionOptions& options) {
    ScanRegion out;
    const auto loop3 = boundaryLoop(patch, options.samplesPerSide);
    if (loop3.size() < 3) return out;
    // Newell's normal: the loop's area vector, pointing the way the patch faces (u right, v up
    // seen from outside runs counter-clockwise).
    glm::dvec3 normal(0), centre(0);
    for (size_t i = 0; i < loop3.size(); ++i) {
        normal += glm::cross(loop3[i].first, loop3[(i + 1) % loop3.size()].first);
        centre += loop3[i].first;
    }
    if (!(glm::length(normal) > 0)) return out;
    normal = glm::normalize(normal), centre /= static_cast<double>(loop3.size());
    const glm::dvec3 e1 =
        glm::normalize(glm::cross(std::abs(normal.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0), normal));
    const glm::dvec3 e2 = glm::cross(normal, e1);
    auto project = [&](const glm::dvec3& p) { return glm::dvec2(glm::dot(p - centre, e1), glm::dot(p - centre, e2)); };
    std::vector<LoopPoint> loop;
    for (const auto& [p, uv] : loop3) loop.push_back({project(p), uv});
    for (size_t k = 0; k < vertices.size(); ++k) {
        if (!(glm::length(normals[k]) > 0)) continue;
        const glm::dvec3 n = glm::normalize(normals[k]);
        if (glm::dot(n, normal) < options.minFacing) continue;
        const glm::dvec2 x = project(vertices[k]);
        if (!inside(loop, x)) continue;
        glm::dvec2 uv = meanValueParameters(loop, x);
        uv.x = std::clamp(uv.x, patch.uStart(), patch.uEnd()), uv.y = std::clamp(uv.y, patch.vStart(), patch.vEnd());
        if (glm::distance(surfacePoint(patch, uv.x, uv.y), vertices[k]) > options.maxDistance) continue;
        if (glm::dot(surfaceNormal(patch, uv.x, uv.y), n) < options.minNormalCosine) continue;
        out.samples.push_back({vertices[k], uv.x, uv.y});
        out.vertices.push_back(static_cast<int>(k));
    }
    return out;
}

}  // namespace mf
