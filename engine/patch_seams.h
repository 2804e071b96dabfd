#pragma once
// Which patch evaluates the vertices that patches of different surfaces share, so that the GPU
// paths meet bitwise along every seam. Edges and corners on a surface's boundary are
// matched by geometry: two edges match when their points at 0, 1/4, 1/2, 3/4 and 1 along them
// agree (either way round) within 1e-7 of the model's size, corners when they coincide. The
// lowest-numbered patch of each match owns it. The tessellation shaders then evaluate a shared
// vertex's position with the owner's data at the owner's coordinates, the same arithmetic on the
// same inputs on both sides; the compute evaluator copies the owner's vertex.

#include "core/nurbs/surface.h"
#include "engine/gpu_types.h"

#include <span>
#include <vector>

namespace mf {

// One GpuPatchSeams per patch, in patch order.
std::vector<gpu::GpuPatchSeams> findPatchSeams(std::span<const Surface<double>> surfaces,
                                               std::span<const gpu::GpuPatch> patches);

}  // namespace mf
