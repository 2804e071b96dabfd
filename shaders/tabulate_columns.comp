#version 450
// First pass of the compute evaluator: the v-basis of every grid column of one surface, which all
// its grid rows share (the CPU grid evaluator's tabulation), so that the second pass
// (evaluate_grid.comp) spends nothing per point on span search and basis functions.
#extension GL_GOOGLE_include_directive : require

#include "engine/gpu_layout.h"
#include "shaders/surface_eval.glsl"
#include "shaders/grid.glsl"

layout(local_size_x = 64) in;
layout(std430, set = 1, binding = 1) writeonly buffer Columns { GpuBasisColumn columns[]; };

void main() {
    int j = int(gl_GlobalInvocationID.x);
    if (j >= grid.gridV) return;
    GpuSurface s = surfaces[grid.surface];
    float v = gridParameters[grid.firstV + j];
    int span = mfFindSpan(s.cols - 1, s.degreeV, v, s.knotVOffset);
    float nv[MF_MAX_DERIV + 1][MF_MAX_ORDER];
    mfBasisDerivs(span, v, s.degreeV, 1, s.knotVOffset, nv);
    columns[grid.firstV + j] =
        GpuBasisColumn(vec4(nv[0][0], nv[0][1], nv[0][2], nv[0][3]), vec4(nv[1][0], nv[1][1], nv[1][2], nv[1][3]), span, 0, 0, 0);
}
