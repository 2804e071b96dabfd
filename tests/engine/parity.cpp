#include "tests/engine/parity.h"

#include <catch2/catch.hpp>

#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace mf::test {

SurfaceSample patchSample(const std::vector<Surface<double>>& surfaces, const gpu::GpuPatch& patch, double tu,
                          double tv) {
    const Surface<double>& s = surfaces[static_cast<size_t>(patch.surface)];
    const double u0 = s.knotsU[static_cast<size_t>(patch.spanU)], u1 = s.knotsU[static_cast<size_t>(patch.spanU + 1)];
    const double v0 = s.knotsV[static_cast<size_t>(patch.spanV)], v1 = s.knotsV[static_cast<size_t>(patch.spanV + 1)];
    return {patch.surface, tu == 1 ? u1 : u0 + (u1 - u0) * tu, tv == 1 ? v1 : v0 + (v1 - v0) * tv};
}

std::vector<SurfaceSample> gridSamples(const ComputeGrid& grid) {
    std::vector<SurfaceSample> samples;
    for (size_t k = 0; k < grid.surfaces.size(); ++k)
        for (double u : grid.surfaces[k].u)
            for (double v : grid.surfaces[k].v) samples.push_back({static_cast<int>(k), u, v});
    return samples;
}

namespace {

// t moved just past a full-multiplicity interior knot within 1e-12 of it (to its other side), or t.
double onJoint(const std::vector<double>& knots, int degree, double t) {
    const double range = knots.back() - knots.front();
    for (size_t k = static_cast<size_t>(degree) + 1; k + static_cast<size_t>(degree) + 1 < knots.size(); ++k)
        if (std::abs(knots[k] - t) <= 1e-12 * range && knotMultiplicity<double>(knots, knots[k]) >= degree)
            return t <= knots[k] ? knots[k] + 1e-9 * range : knots[k] - 1e-9 * range;
    return t;
}

}  // namespace

Parity compareWithReference(const std::vector<Surface<double>>& surfaces, const std::vector<SurfaceSample>& samples,
                            std::span<const gpu::GpuVertex> vertices) {
    REQUIRE(vertices.size() == samples.size());
    std::vector<Vec3<double>> points, normals, otherSide;
    Vec3<double> lo(1e300), hi(-1e300);
    for (const SurfaceSample& s : samples) {
        const Surface<double>& surface = surfaces[static_cast<size_t>(s.surface)];
        points.push_back(surfacePoint(surface, s.u, s.v));
        normals.push_back(surfaceNormal(surface, s.u, s.v));
        // On a C0 joint of the representation (core/nurbs/joints.h) the normal has two one-sided
        // values; float may round the parameter to the other side of the knot: either is right.
        const double u = onJoint(surface.knotsU, surface.degreeU, s.u),
                     v = onJoint(surface.knotsV, surface.degreeV, s.v);
        otherSide.push_back(u != s.u || v != s.v ? surfaceNormal(surface, u, v) : normals.back());
        lo = glm::min(lo, points.back());
        hi = glm::max(hi, points.back());
    }
    const double diagonal = glm::length(hi - lo);
    Parity parity;
    for (size_t k = 0; k < points.size(); ++k) {
        const Vec3<double> p(vertices[k].position), n(vertices[k].normal);
        parity.maxPositionError = std::max(parity.maxPositionError, glm::length(p - points[k]) / diagonal);
        const double cosine = std::clamp(
            std::max(glm::dot(glm::normalize(n), normals[k]), glm::dot(glm::normalize(n), otherSide[k])), -1.0, 1.0);
        const double degrees = glm::degrees(std::acos(cosine));
        if (degrees > parity.maxNormalDegrees) parity.maxNormalDegrees = degrees, parity.worstNormal = samples[k];
    }
    return parity;
}

SeamCheck checkSeams(const std::vector<Surface<double>>& surfaces, const std::vector<SurfaceSample>& samples,
                     std::span<const gpu::GpuVertex> vertices) {
    REQUIRE(vertices.size() == samples.size());
    struct Boundary {
        size_t index;
        Vec3<double> point;
    };
    std::vector<Boundary> boundary;
    Vec3<double> lo(1e300), hi(-1e300);
    for (size_t k = 0; k < samples.size(); ++k) {
        const SurfaceSample& x = samples[k];
        const Surface<double>& s = surfaces[static_cast<size_t>(x.surface)];
        if (x.u != s.uStart() && x.u != s.uEnd() && x.v != s.vStart() && x.v != s.vEnd()) continue;
        boundary.push_back({k, surfacePoint(s, x.u, x.v)});
        lo = glm::min(lo, boundary.back().point);
        hi = glm::max(hi, boundary.back().point);
    }
    const double tolerance = 1e-9 * glm::length(hi - lo);
    std::sort(boundary.begin(), boundary.end(),
              [](const Boundary& a, const Boundary& b) { return a.point.x < b.point.x; });
    SeamCheck check;
    for (size_t a = 0; a < boundary.size(); ++a)
        for (size_t b = a + 1; b < boundary.size() && boundary[b].point.x - boundary[a].point.x <= tolerance; ++b) {
            const size_t i = boundary[a].index, j = boundary[b].index;
            if (samples[i].surface == samples[j].surface ||
                glm::length(boundary[a].point - boundary[b].point) > tolerance)
                continue;
            ++check.pairs;
            const glm::vec4 &p = vertices[i].position, &q = vertices[j].position;
            if (p.x != q.x || p.y != q.y || p.z != q.z) {
                ++check.differing;
                if (check.firstDiffering.size() < 4) check.firstDiffering.push_back({i, j});
                check.largestGap = std::max(check.largestGap, double(glm::length(glm::vec3(p) - glm::vec3(q))));
            }
        }
    return check;
}

}  // namespace mf::test
