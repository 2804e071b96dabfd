#version 450
// First pass of the compute evaluator: the basis of every grid row (u) and column (v) of one
// surface, which the points of the row or column share (the CPU grid evaluator's tabulation), so
// that the second pass (evaluate_grid.comp) spends nothing per point on span search and basis
// functions. Entry k of the parameter table gets columns[k].
#extension GL_GOOGLE_include_directive : require

#include "engine/gpu_layout.h"
#include "shaders/surface_eval.glsl"
#include "shaders/grid.glsl"

layout(local_size_x = 64) in;
layout(push_constant) uniform Tabulation {
    int surface;
    int gridU, gridV;  // samples along u and v
    int firstU;        // of the surface's samples in the parameter table (its v samples follow)
} grid;
layout(std430, set = 1, binding = 1) writeonly buffer Columns { GpuBasisColumn columns[]; };

void main() {
    int k = int(gl_GlobalInvocationID.x);
    if (k >= grid.gridU + grid.gridV) return;
    GpuSurface s = surfaces[grid.surface];
    bool alongU = k < grid.gridU;
    int n = alongU ? s.rows - 1 : s.cols - 1, degree = alongU ? s.degreeU : s.degreeV;
    int knots = alongU ? s.knotUOffset : s.knotVOffset;
    float t = gridParameters[grid.firstU + k];
    int span = mfFindSpan(n, degree, t, knots);
    float b[MF_MAX_DERIV + 1][MF_MAX_ORDER];
    mfBasisDerivs(span, t, degree, 1, knots, b);
    columns[grid.firstU + k] =
        GpuBasisColumn(vec4(b[0][0], b[0][1], b[0][2], b[0][3]), vec4(b[1][0], b[1][1], b[1][2], b[1][3]), span, 0, 0, 0);
}
