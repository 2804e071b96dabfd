#version 450
// The compute evaluator: every surface at every point of its parameter grid (engine/compute_grid.h),
// position and unit normal, with the shared basis source (core/nurbs/shared_basis.h) the CPU
// reference includes. As the CPU grid evaluator does, a grid row blends the degree + 1 control
// rows of its u-span into the homogeneous row curve R(v) (and dR/du) in shared memory once; each
// grid point then costs a (degree + 1)-term blend with its column's v-basis. Row and column bases
// come from the first pass (tabulate_columns.comp). One workgroup takes grid.rowsPerGroup rows, so
// that short rows still keep its lanes busy. Dispatch: x over groups of rows, one surface per
// dispatch (push constant).
#extension GL_GOOGLE_include_directive : require

#include "engine/gpu_layout.h"
#include "shaders/surface_eval.glsl"
#include "shaders/grid.glsl"

const int kGroupSize = 64;
const int kMaxSharedColumns = 256;  // rows x control columns; wider nets take the point-by-point path

layout(local_size_x = kGroupSize) in;
layout(std430, set = 1, binding = 0) writeonly buffer Vertices { GpuVertex vertices[]; };
layout(std430, set = 1, binding = 1) readonly buffer Columns { GpuBasisColumn columns[]; };

shared vec4 rowCurve[kMaxSharedColumns];
shared vec4 rowCurveDu[kMaxSharedColumns];

void main() {
    GpuSurface s = surfaces[grid.surface];
    int firstRow = int(gl_WorkGroupID.x) * grid.rowsPerGroup;
    int rows = min(grid.rowsPerGroup, grid.gridU - firstRow);
    int lane = int(gl_LocalInvocationID.x);

    if (s.cols > kMaxSharedColumns) {
        for (int k = lane; k < rows * grid.gridV; k += kGroupSize) {
            int i = firstRow + k / grid.gridV, j = k % grid.gridV;
            float u = gridParameters[grid.firstU + i], v = gridParameters[grid.firstV + j];
            vec3 position, normal;
            evaluateInSpan(s, columns[grid.firstU + i].span, columns[grid.firstV + j].span, u, v, position, normal);
            vertices[grid.firstVertex + i * grid.gridV + j] = GpuVertex(vec4(position, 1.0), vec4(normal, 0.0));
        }
        return;
    }

    for (int k = lane; k < rows * s.cols; k += kGroupSize) {
        int r = k / s.cols, c = k % s.cols;
        GpuBasisColumn rowBasis = columns[grid.firstU + firstRow + r];
        vec4 curve = vec4(0.0), curveDu = vec4(0.0);
        for (int l = 0; l <= s.degreeU; ++l) {
            vec4 p = controlPoints[s.controlOffset + (rowBasis.span - s.degreeU + l) * s.cols + c];
            curve += rowBasis.values[l] * p;
            curveDu += rowBasis.derivs[l] * p;
        }
        rowCurve[k] = curve;
        rowCurveDu[k] = curveDu;
    }
    barrier();

    for (int k = lane; k < rows * grid.gridV; k += kGroupSize) {
        int r = k / grid.gridV, j = k % grid.gridV, i = firstRow + r;
        GpuBasisColumn column = columns[grid.firstV + j];
        int spanV = column.span;
        vec4 point = vec4(0.0), du = vec4(0.0), dv = vec4(0.0);
        for (int l = 0; l <= s.degreeV; ++l) {
            int c = r * s.cols + spanV - s.degreeV + l;
            point += column.values[l] * rowCurve[c];
            du += column.values[l] * rowCurveDu[c];
            dv += column.derivs[l] * rowCurve[c];
        }
        vec3 position = point.xyz / point.w;
        vec3 tu, tv;
        vec3 n = unnormalisedNormal(point, du, dv, position, tu, tv);
        vec3 normal;
        if (kApplyDegenerateRule && (s.flags & kSurfaceMayDegenerate) != 0 && normalIsDegenerate(s, n, tu, tv, point.w)) {
            float u = gridParameters[grid.firstU + i], v = gridParameters[grid.firstV + j];
            evaluateInSpan(s, columns[grid.firstU + i].span, spanV, u, v, position, normal);  // the nudge rule
        } else {
            normal = n * inversesqrt(dot(n, n));
        }
        vertices[grid.firstVertex + i * grid.gridV + j] = GpuVertex(vec4(position, 1.0), vec4(normal, 0.0));
    }
}
