// The model's buffers (descriptor set 0, engine/gpu_model.h) and rational surface evaluation with
// the shared basis source, for every shader that evaluates surfaces. Include after
// engine/gpu_layout.h.

layout(std430, set = 0, binding = 0) readonly buffer Surfaces { GpuSurface surfaces[]; };
layout(std430, set = 0, binding = 1) readonly buffer ControlPoints { vec4 controlPoints[]; };
layout(std430, set = 0, binding = 2) readonly buffer Knots { float knotValues[]; };
layout(std430, set = 0, binding = 3) readonly buffer Patches { GpuPatch patches[]; };

#define MF_KNOTS_PARAM int knotBase
#define MF_KNOTS_ARG knotBase
#define MF_KNOT(i) knotValues[knotBase + (i)]
#define MF_MAX_DERIV 1
#include "core/nurbs/shared_basis.h"

// Homogeneous point and first partial derivatives at (u, v) inside the knot span (spanU, spanV).
void evaluateHomogeneous(GpuSurface s, int spanU, int spanV, float u, float v, out vec4 point, out vec4 du,
                         out vec4 dv) {
    float nu[MF_MAX_DERIV + 1][MF_MAX_ORDER];
    float nv[MF_MAX_DERIV + 1][MF_MAX_ORDER];
    mfBasisDerivs(spanU, u, s.degreeU, 1, s.knotUOffset, nu);
    mfBasisDerivs(spanV, v, s.degreeV, 1, s.knotVOffset, nv);
    point = vec4(0.0);
    du = vec4(0.0);
    dv = vec4(0.0);
    for (int k = 0; k <= s.degreeU; ++k) {
        int rowStart = s.controlOffset + (spanU - s.degreeU + k) * s.cols + spanV - s.degreeV;
        vec4 row = vec4(0.0);
        vec4 rowDv = vec4(0.0);
        for (int l = 0; l <= s.degreeV; ++l) {
            vec4 p = controlPoints[rowStart + l];
            row += nv[0][l] * p;
            rowDv += nv[1][l] * p;
        }
        point += nu[0][k] * row;
        du += nu[1][k] * row;
        dv += nu[0][k] * rowDv;
    }
}

// w dS/du x w dS/dv at a point of known position (the common factor 1/w^2 does not change the
// direction).
vec3 unnormalisedNormal(vec4 point, vec4 du, vec4 dv, vec3 position, out vec3 tu, out vec3 tv) {
    tu = du.xyz - du.w * position;
    tv = dv.xyz - dv.w * position;
    return cross(tu, tv);
}

// Position and unit normal at (u, v) inside the knot span (spanU, spanV), with the CPU
// reference's rule for collapsed edges (core/nurbs/surface.h): where dS/du x dS/dv vanishes,
// the normal is taken at (u, v) nudged towards the domain centre by 1e-4 of the range.
void evaluateInSpan(GpuSurface s, int spanU, int spanV, float u, float v, out vec3 position, out vec3 normal) {
    vec4 point, du, dv;
    evaluateHomogeneous(s, spanU, spanV, u, v, point, du, dv);
    position = point.xyz / point.w;
    vec3 tu, tv;
    vec3 n = unnormalisedNormal(point, du, dv, position, tu, tv);
    if (!(dot(n, n) > 4096.0 * 1.4210855e-14 * dot(tu, tu) * dot(tv, tv))) {
        float u0 = knotValues[s.knotUOffset + s.degreeU], u1 = knotValues[s.knotUOffset + s.rows];
        float v0 = knotValues[s.knotVOffset + s.degreeV], v1 = knotValues[s.knotVOffset + s.cols];
        float nudgedU = u + ((u0 + u1) * 0.5 - u) * 2e-4;
        float nudgedV = v + ((v0 + v1) * 0.5 - v) * 2e-4;
        int nudgedSpanU = mfFindSpan(s.rows - 1, s.degreeU, nudgedU, s.knotUOffset);
        int nudgedSpanV = mfFindSpan(s.cols - 1, s.degreeV, nudgedV, s.knotVOffset);
        evaluateHomogeneous(s, nudgedSpanU, nudgedSpanV, nudgedU, nudgedV, point, du, dv);
        n = unnormalisedNormal(point, du, dv, point.xyz / point.w, tu, tv);
    }
    float length2 = dot(n, n);
    normal = length2 > 0.0 ? n * inversesqrt(length2) : vec3(0.0);
}

// Position and unit normal at (u, v) anywhere in the surface's domain.
void evaluateSurface(GpuSurface s, float u, float v, out vec3 position, out vec3 normal) {
    int spanU = mfFindSpan(s.rows - 1, s.degreeU, u, s.knotUOffset);
    int spanV = mfFindSpan(s.cols - 1, s.degreeV, v, s.knotVOffset);
    evaluateInSpan(s, spanU, spanV, u, v, position, normal);
}
