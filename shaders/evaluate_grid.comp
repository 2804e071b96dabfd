#version 450
// The compute evaluator: every surface at every point of its parameter grid (engine/compute_grid.h),
// position and unit normal, with the shared basis source (core/nurbs/shared_basis.h) the CPU reference includes.
// As the CPU grid evaluator does, one workgroup takes one grid row of one surface: it blends the
// degree + 1 control rows of its u-span into the homogeneous row curve R(v) (and dR/du) in shared
// memory once, then each grid point costs a (degree + 1)-term blend with its column's v-basis,
// tabulated by the first pass (tabulate_columns.comp). Dispatch: x over grid rows, one surface per
// dispatch (push constant).
#extension GL_GOOGLE_include_directive : require

#include "engine/gpu_layout.h"
#include "shaders/surface_eval.glsl"
#include "shaders/grid.glsl"

const int kGroupSize = 64;
const int kMaxSharedColumns = 256;  // wider nets take the point-by-point path

layout(local_size_x = kGroupSize) in;
layout(std430, set = 1, binding = 0) writeonly buffer Vertices { GpuVertex vertices[]; };
layout(std430, set = 1, binding = 1) readonly buffer Columns { GpuBasisColumn columns[]; };

shared vec4 rowCurve[kMaxSharedColumns];
shared vec4 rowCurveDu[kMaxSharedColumns];

void main() {
    int surfaceIndex = grid.surface;
    GpuSurface s = surfaces[surfaceIndex];
    int i = int(gl_WorkGroupID.x);
    int lane = int(gl_LocalInvocationID.x);
    float u = gridParameters[grid.firstU + i];
    int rowStart = grid.firstVertex + i * grid.gridV;
    int spanU = mfFindSpan(s.rows - 1, s.degreeU, u, s.knotUOffset);

    if (s.cols > kMaxSharedColumns) {
        for (int j = lane; j < grid.gridV; j += kGroupSize) {
            float v = gridParameters[grid.firstV + j];
            vec3 position, normal;
            evaluateInSpan(s, spanU, columns[grid.firstV + j].span, u, v, position, normal);
            vertices[rowStart + j] = GpuVertex(vec4(position, 1.0), vec4(normal, 0.0));
        }
        return;
    }

    float nu[MF_MAX_DERIV + 1][MF_MAX_ORDER];
    mfBasisDerivs(spanU, u, s.degreeU, 1, s.knotUOffset, nu);
    for (int c = lane; c < s.cols; c += kGroupSize) {
        vec4 r = vec4(0.0), ru = vec4(0.0);
        for (int k = 0; k <= s.degreeU; ++k) {
            vec4 p = controlPoints[s.controlOffset + (spanU - s.degreeU + k) * s.cols + c];
            r += nu[0][k] * p;
            ru += nu[1][k] * p;
        }
        rowCurve[c] = r;
        rowCurveDu[c] = ru;
    }
    barrier();

    for (int j = lane; j < grid.gridV; j += kGroupSize) {
        GpuBasisColumn column = columns[grid.firstV + j];
        int spanV = column.span;
        vec4 point = vec4(0.0), du = vec4(0.0), dv = vec4(0.0);
        for (int l = 0; l <= s.degreeV; ++l) {
            int c = spanV - s.degreeV + l;
            point += column.values[l] * rowCurve[c];
            du += column.values[l] * rowCurveDu[c];
            dv += column.derivs[l] * rowCurve[c];
        }
        vec3 position = point.xyz / point.w;
        vec3 tu, tv;
        vec3 n = unnormalisedNormal(point, du, dv, position, tu, tv);
        vec3 normal;
        if (kApplyDegenerateRule && (s.flags & kSurfaceMayDegenerate) != 0 && normalIsDegenerate(s, n, tu, tv, point.w)) {
            float v = gridParameters[grid.firstV + j];
            evaluateInSpan(s, spanU, spanV, u, v, position, normal);  // applies the nudge rule
        } else {
            normal = n * inversesqrt(dot(n, n));
        }
        vertices[rowStart + j] = GpuVertex(vec4(position, 1.0), vec4(normal, 0.0));
    }
}
