#pragma once
// Where the compute evaluator samples each surface, so that neighbouring surfaces share their
// samples along every seam, and which vertices take their positions from another surface's.
//
// Samples are laid per knot span, n equal parameter steps each, n = round(L / h) for the span's
// length L (the longest of its isolines), at least 1 in a surface's first and last spans so that
// the grid reaches every boundary, and 0 in a span shorter than h / 2, whose ends its neighbours
// sample. Spans that meet across a seam (engine/patch_seams.h: edges with an owner) form one
// class, which takes its members' longest L; a u-span's steps serve both of its surface's
// v-boundaries, which knot harmonisation makes consistent. Then two surfaces sample a shared edge
// at the same points, and the owner's vertex lends its position to the other's: positions there
// agree bitwise; normals stay each side's own. One spacing h serves the whole model, chosen so
// that it has about grid x grid vertices per surface: the samples are even in arc length.

#include "core/nurbs/surface.h"
#include "engine/gpu_types.h"

#include <span>
#include <utility>
#include <vector>

namespace mf {

struct SurfaceGrid {
    std::vector<double> u, v;  // increasing, from the domain's start to its end
    int firstVertex = 0;       // vertex (i, j) is firstVertex + i * v.size() + j
};

struct ComputeGrid {
    std::vector<SurfaceGrid> surfaces;
    std::vector<std::pair<int, int>> seamCopies;  // (vertex, the vertex whose position it takes)
    int vertexCount = 0;
    double spacing = 0;  // h, in the model's units
};

// patches and seams: GpuModel's for these surfaces.
ComputeGrid planComputeGrid(std::span<const Surface<double>> surfaces, std::span<const gpu::GpuPatch> patches,
                            std::span<const gpu::GpuPatchSeams> seams, int grid);

// The editor's default target for adaptiveComputeGrid: samples about this many pixels apart.
inline constexpr double kDefaultComputeEdgePixels = 10.0;

// The grids an adaptive density chooses from, coarse to fine (steps of 1.2-1.4 in spacing).
inline constexpr int kComputeGridLadder[] = {9, 13, 17, 21, 25, 33, 41, 49, 65, 81, 97, 129};

// The spacing planComputeGrid chooses for each grid of kComputeGridLadder.
std::vector<double> ladderSpacings(std::span<const Surface<double>> surfaces, std::span<const gpu::GpuPatch> patches,
                                   std::span<const gpu::GpuPatchSeams> seams);

// The coarsest grid of the ladder whose samples appear at most edgePixels apart on screen, where a
// model unit spans pixelsPerUnit pixels (the finest grid where none does). `current`, a grid in
// use, is kept while its samples appear between edgePixels / 1.5 and 1.1 edgePixels apart, so
// that small zooms do not re-plan.
int adaptiveComputeGrid(std::span<const double> spacings, double pixelsPerUnit, double edgePixels, int current = 0);

}  // namespace mf
