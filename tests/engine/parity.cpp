#include "tests/engine/parity.h"

#include <catch2/catch.hpp>

#include <glm/trigonometric.hpp>

namespace mf::test {

double gridParameter(double start, double end, int i, int count) {
    return i == count - 1 ? end : start + (end - start) * i / (count - 1);
}

std::vector<SurfaceSample> gridSamples(const std::vector<Surface<double>>& surfaces, int grid) {
    std::vector<SurfaceSample> samples;
    for (int k = 0; k < static_cast<int>(surfaces.size()); ++k) {
        const auto& s = surfaces[static_cast<size_t>(k)];
        for (int i = 0; i < grid; ++i)
            for (int j = 0; j < grid; ++j)
                samples.push_back(
                    {k, gridParameter(s.uStart(), s.uEnd(), i, grid), gridParameter(s.vStart(), s.vEnd(), j, grid)});
    }
    return samples;
}

Parity compareWithReference(const std::vector<Surface<double>>& surfaces, const std::vector<SurfaceSample>& samples,
                            std::span<const gpu::GpuVertex> vertices) {
    REQUIRE(vertices.size() == samples.size());
    std::vector<Vec3<double>> points, normals;
    Vec3<double> lo(1e300), hi(-1e300);
    for (const SurfaceSample& s : samples) {
        const Surface<double>& surface = surfaces[static_cast<size_t>(s.surface)];
        points.push_back(surfacePoint(surface, s.u, s.v));
        normals.push_back(surfaceNormal(surface, s.u, s.v));
        lo = glm::min(lo, points.back());
        hi = glm::max(hi, points.back());
    }
    const double diagonal = glm::length(hi - lo);
    Parity parity;
    for (size_t k = 0; k < points.size(); ++k) {
        const Vec3<double> p(vertices[k].position), n(vertices[k].normal);
        parity.maxPositionError = std::max(parity.maxPositionError, glm::length(p - points[k]) / diagonal);
        const double cosine = std::clamp(glm::dot(glm::normalize(n), normals[k]), -1.0, 1.0);
        parity.maxNormalDegrees = std::max(parity.maxNormalDegrees, glm::degrees(std::acos(cosine)));
    }
    return parity;
}

}  // namespace mf::test
