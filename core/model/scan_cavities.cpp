#include "core/model/scan_cavities.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace mf {
namespace {

// Moeller-Trumbore: the ray o + t d (t in (0, tMax]) meets the triangle.
bool rayHits(const glm::dvec3& o, const glm::dvec3& d, double tMax, const glm::dvec3& a, const glm::dvec3& b,
             const glm::dvec3& c) {
    const glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(d, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-14) return false;
    const glm::dvec3 s = o - a;
    const double u = glm::dot(s, p) / det;
    if (u < 0 || u > 1) return false;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(d, q) / det;
    if (v < 0 || u + v > 1) return false;
    const double t = glm::dot(e2, q) / det;
    return t > 0 && t <= tMax;
}

constexpr int kRingRays = 8;

}  // namespace

std::vector<char> cavityVertices(const ObjMesh& mesh, std::span<const glm::dvec3> normals, double depth) {
    std::vector<char> out(mesh.vertices.size(), 0);
    if (!(depth > 0) || mesh.triangles.empty()) return out;
    // Triangles binned in a uniform grid of cells `depth` wide, by bounding box.
    const double cell = depth;
    auto key = [&](const glm::dvec3& p) {
        const auto c = glm::floor(p / cell);
        return (static_cast<long long>(c.x) * 73856093LL) ^ (static_cast<long long>(c.y) * 19349663LL) ^
               (static_cast<long long>(c.z) * 83492791LL);
    };
    std::unordered_map<long long, std::vector<int>> grid;
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& tri = mesh.triangles[t];
        glm::dvec3 lo(1e300), hi(-1e300);
        for (int v : tri)
            lo = glm::min(lo, mesh.vertices[static_cast<size_t>(v)]),
            hi = glm::max(hi, mesh.vertices[static_cast<size_t>(v)]);
        const glm::dvec3 c0 = glm::floor(lo / cell), c1 = glm::floor(hi / cell);
        for (double x = c0.x; x <= c1.x; ++x)
            for (double y = c0.y; y <= c1.y; ++y)
                for (double z = c0.z; z <= c1.z; ++z)
                    grid[key(glm::dvec3(x + 0.5, y + 0.5, z + 0.5) * cell)].push_back(static_cast<int>(t));
    }
    std::vector<size_t> seen(mesh.triangles.size(), static_cast<size_t>(-1));
    size_t stamp = 0;
    auto hits = [&](size_t vertex, const glm::dvec3& d) {
        const glm::dvec3 o = mesh.vertices[vertex], end = o + depth * d;
        const glm::dvec3 c0 = glm::floor(glm::min(o, end) / cell), c1 = glm::floor(glm::max(o, end) / cell);
        ++stamp;
        for (double x = c0.x; x <= c1.x; ++x)
            for (double y = c0.y; y <= c1.y; ++y)
                for (double z = c0.z; z <= c1.z; ++z) {
                    auto found = grid.find(key(glm::dvec3(x + 0.5, y + 0.5, z + 0.5) * cell));
                    if (found == grid.end()) continue;
                    for (int t : found->second) {
                        if (seen[static_cast<size_t>(t)] == stamp) continue;
                        seen[static_cast<size_t>(t)] = stamp;
                        const auto& tri = mesh.triangles[static_cast<size_t>(t)];
                        if (std::find(tri.begin(), tri.end(), static_cast<int>(vertex)) != tri.end())
                            continue;  // its own fan
                        if (rayHits(o, d, depth, mesh.vertices[static_cast<size_t>(tri[0])],
                                    mesh.vertices[static_cast<size_t>(tri[1])],
                                    mesh.vertices[static_cast<size_t>(tri[2])]))
                            return true;
                    }
                }
        return false;
    };
    for (size_t i = 0; i < mesh.vertices.size() && i < normals.size(); ++i) {
        if (!(glm::length(normals[i]) > 0)) continue;
        const glm::dvec3 n = glm::normalize(normals[i]);
        const glm::dvec3 e1 =
            glm::normalize(glm::cross(std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0), n));
        const glm::dvec3 e2 = glm::cross(n, e1);
        // The normal and two rings of directions round it, 40 and 70 degrees off: a cavity is
        // where most of them meet the scan (the floor of a nostril looks out through its opening
        // along the normal, but not much wider).
        int hit = hits(i, n) ? 1 : 0, rays = 1;
        for (double tilt : {40.0, 70.0})
            for (int k = 0; k < kRingRays; ++k) {
                const double a = 2 * 3.14159265358979323846 * (k + 0.5 * (tilt > 50)) / kRingRays,
                             t = tilt * 3.14159265358979323846 / 180;
                hit += hits(i, std::cos(t) * n + std::sin(t) * (std::cos(a) * e1 + std::sin(a) * e2)) ? 1 : 0;
                ++rays;
            }
        out[i] = 2 * hit > rays ? 1 : 0;
    }
    return out;
}

}  // namespace mf
