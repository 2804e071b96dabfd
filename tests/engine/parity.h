#pragma once
// Comparing GPU-evaluated vertices with the CPU double reference.

#include "core/nurbs/surface.h"
#include "engine/compute_grid.h"
#include "engine/gpu_types.h"

#include <span>
#include <vector>

namespace mf::test {

struct SurfaceSample {
    int surface;
    double u, v;
};

struct Parity {
    double maxPositionError = 0;  // relative to the bounding-box diagonal of the reference points
    double maxNormalDegrees = 0;
    SurfaceSample worstNormal{-1, 0, 0};  // where the normals differ most
};

// vertices[k] is the GPU's evaluation of samples[k].
Parity compareWithReference(const std::vector<Surface<double>>& surfaces, const std::vector<SurfaceSample>& samples,
                            std::span<const gpu::GpuVertex> vertices);

// The seams between surfaces in GPU output: the pairs of vertices of different surfaces that lie
// on their surfaces' boundaries at the same point (the CPU double reference puts them within
// 1e-9 of the model's diagonal), and how many of those pairs differ in any bit of the position.
struct SeamCheck {
    int pairs = 0;
    int differing = 0;
    double largestGap = 0;                                  // between the positions of a differing pair
    std::vector<std::pair<size_t, size_t>> firstDiffering;  // up to 4 of them
};
SeamCheck checkSeams(const std::vector<Surface<double>>& surfaces, const std::vector<SurfaceSample>& samples,
                     std::span<const gpu::GpuVertex> vertices);

// The sample at tessellation coordinates (tu, tv) of a patch (a knot span), exact at the span's
// knots as the shaders are.
SurfaceSample patchSample(const std::vector<Surface<double>>& surfaces, const gpu::GpuPatch& patch, double tu,
                          double tv);

// The compute evaluator's samples (engine/compute_grid.h), in its vertex order.
std::vector<SurfaceSample> gridSamples(const ComputeGrid& grid);

}  // namespace mf::test
