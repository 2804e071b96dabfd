#version 450
// The compute evaluator: every surface at every point of its parameter grid (engine/compute_grid.h),
// position and unit normal, with the shared basis source (core/nurbs/shared_basis.h) the CPU
// reference includes. As the CPU grid evaluator does, a grid row blends the degree + 1 control
// rows of its u-span into the homogeneous row curve R(v) (and dR/du) in shared memory once; each
// grid point then costs a (degree + 1)-term blend with its column's v-basis. Row and column bases
// come from the first pass (tabulate_columns.comp). Workgroup k evaluates block firstBlock + k,
// a few hundred to a few thousand points of one surface (lavapipe spends tens of microseconds
// setting up each workgroup and each dispatch, so both are kept few), in chunks of rows whose
// row curves fit in shared memory.
#extension GL_GOOGLE_include_directive : require

#include "engine/gpu_layout.h"
#include "shaders/surface_eval.glsl"
#include "shaders/grid.glsl"

const int kGroupSize = 64;
const int kMaxSharedColumns = 1024;  // rows x control columns; wider nets take the point-by-point path

layout(local_size_x = kGroupSize) in;
layout(std430, set = 1, binding = 0) writeonly buffer Vertices { GpuVertex vertices[]; };
layout(std430, set = 1, binding = 1) readonly buffer Columns { GpuBasisColumn columns[]; };
layout(std430, set = 1, binding = 4) readonly buffer Blocks { GpuGridBlock blocks[]; };
layout(push_constant) uniform Dispatch { int firstBlock; } dispatch;

shared vec4 rowCurve[kMaxSharedColumns];
shared vec4 rowCurveDu[kMaxSharedColumns];

void storeVertex(GpuGridBlock b, int i, int j, vec3 position, vec3 normal) {
    vertices[b.firstVertex + i * b.gridV + j] = GpuVertex(vec4(position, 1.0), vec4(normal, 0.0));
}

void main() {
    GpuGridBlock b = blocks[dispatch.firstBlock + int(gl_WorkGroupID.x)];
    GpuSurface s = surfaces[b.surface];
    int lane = int(gl_LocalInvocationID.x);

    if (s.cols > kMaxSharedColumns) {
        for (int k = lane; k < b.rows * b.gridV; k += kGroupSize) {
            int i = b.firstRow + k / b.gridV, j = k % b.gridV;
            float u = gridParameters[b.firstU + i], v = gridParameters[b.firstV + j];
            vec3 position, normal;
            evaluateInSpan(s, columns[b.firstU + i].span, columns[b.firstV + j].span, u, v, position, normal);
            storeVertex(b, i, j, position, normal);
        }
        return;
    }

    int chunkRows = kMaxSharedColumns / s.cols;
    for (int first = b.firstRow; first < b.firstRow + b.rows; first += chunkRows) {
        int rows = min(chunkRows, b.firstRow + b.rows - first);
        for (int k = lane; k < rows * s.cols; k += kGroupSize) {
            int r = k / s.cols, c = k % s.cols;
            GpuBasisColumn rowBasis = columns[b.firstU + first + r];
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

        for (int k = lane; k < rows * b.gridV; k += kGroupSize) {
            int r = k / b.gridV, j = k % b.gridV, i = first + r;
            GpuBasisColumn column = columns[b.firstV + j];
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
                float u = gridParameters[b.firstU + i], v = gridParameters[b.firstV + j];
                evaluateInSpan(s, columns[b.firstU + i].span, spanV, u, v, position, normal);  // the nudge rule
            } else {
                normal = n * inversesqrt(dot(n, n));
            }
            storeVertex(b, i, j, position, normal);
        }
        barrier();  // the next chunk overwrites the row curves
    }
}
