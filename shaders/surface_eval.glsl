// The model's buffers (descriptor set 0, engine/gpu_model.h) and rational surface evaluation with
// the shared basis source, for every shader that evaluates surfaces. Include after
// engine/gpu_layout.h.

layout(std430, set = 0, binding = 0) readonly buffer Surfaces { GpuSurface surfaces[]; };
layout(std430, set = 0, binding = 1) readonly buffer ControlPoints { vec4 controlPoints[]; };
layout(std430, set = 0, binding = 2) readonly buffer Knots { float knotValues[]; };
layout(std430, set = 0, binding = 3) readonly buffer Patches { GpuPatch patches[]; };
layout(std430, set = 0, binding = 4) readonly buffer Seams { GpuPatchSeams seams[]; };

// Whether evaluation applies the degenerate-normal rule (for surfaces flagged
// kSurfaceMayDegenerate). The engine builds each pipeline twice, and uses the one without the
// rule wherever it can: on lavapipe the mere presence of the rule's code triples the cost of an
// evaluation, even where no point takes it.
layout(constant_id = 0) const bool kApplyDegenerateRule = true;

#define MF_KNOTS_PARAM int knotBase
#define MF_KNOTS_ARG knotBase
#define MF_KNOT(i) knotValues[knotBase + (i)]
#define MF_MAX_DERIV 1
#include "core/nurbs/shared_basis.h"

// Homogeneous point and first partial derivatives at (u, v) inside the knot span (spanU, spanV),
// for degrees p, q (the surface's).
void evaluateHomogeneousOfDegree(GpuSurface s, int p, int q, int spanU, int spanV, float u, float v, out vec4 point,
                                 out vec4 du, out vec4 dv) {
    float nu[MF_MAX_DERIV + 1][MF_MAX_ORDER];
    float nv[MF_MAX_DERIV + 1][MF_MAX_ORDER];
    mfBasisDerivs(spanU, u, p, 1, s.knotUOffset, nu);
    mfBasisDerivs(spanV, v, q, 1, s.knotVOffset, nv);
    point = vec4(0.0);
    du = vec4(0.0);
    dv = vec4(0.0);
    for (int k = 0; k <= p; ++k) {
        int rowStart = s.controlOffset + (spanU - p + k) * s.cols + spanV - q;
        vec4 row = vec4(0.0);
        vec4 rowDv = vec4(0.0);
        for (int l = 0; l <= q; ++l) {
            vec4 p = controlPoints[rowStart + l];
            row += nv[0][l] * p;
            rowDv += nv[1][l] * p;
        }
        point += nu[0][k] * row;
        du += nu[1][k] * row;
        dv += nu[0][k] * rowDv;
    }
}

void evaluateHomogeneous(GpuSurface s, int spanU, int spanV, float u, float v, out vec4 point, out vec4 du,
                         out vec4 dv) {
    // Bicubic, as every face surface: with constant degrees the compiler unrolls the basis and the
    // blend completely and keeps them in registers (several times faster on lavapipe).
    if (s.degreeU == 3 && s.degreeV == 3)
        evaluateHomogeneousOfDegree(s, 3, 3, spanU, spanV, u, v, point, du, dv);
    else
        evaluateHomogeneousOfDegree(s, s.degreeU, s.degreeV, spanU, spanV, u, v, point, du, dv);
}

// The point at (u, v) inside the knot span (spanU, spanV), without derivatives (a third of the work),
// for degrees p, q.
vec3 evaluatePointOfDegree(GpuSurface s, int p, int q, int spanU, int spanV, float u, float v) {
    float nu[MF_MAX_DERIV + 1][MF_MAX_ORDER];
    float nv[MF_MAX_DERIV + 1][MF_MAX_ORDER];
    mfBasisDerivs(spanU, u, p, 0, s.knotUOffset, nu);
    mfBasisDerivs(spanV, v, q, 0, s.knotVOffset, nv);
    vec4 point = vec4(0.0);
    for (int k = 0; k <= p; ++k) {
        int rowStart = s.controlOffset + (spanU - p + k) * s.cols + spanV - q;
        vec4 row = vec4(0.0);
        for (int l = 0; l <= q; ++l) row += nv[0][l] * controlPoints[rowStart + l];
        point += nu[0][k] * row;
    }
    return point.xyz / point.w;
}

vec3 evaluatePointInSpan(GpuSurface s, int spanU, int spanV, float u, float v) {
    if (s.degreeU == 3 && s.degreeV == 3) return evaluatePointOfDegree(s, 3, 3, spanU, spanV, u, v);
    return evaluatePointOfDegree(s, s.degreeU, s.degreeV, spanU, spanV, u, v);
}

// w dS/du x w dS/dv at a point of known position (the common factor 1/w^2 does not change the
// direction).
vec3 unnormalisedNormal(vec4 point, vec4 du, vec4 dv, vec3 position, out vec3 tu, out vec3 tv) {
    tu = du.xyz - du.w * position;
    tv = dv.xyz - dv.w * position;
    return cross(tu, tv);
}

// core/nurbs/surface.h's normalIsDegenerate for w dS/du, w dS/dv and their cross product, in float.
bool normalIsDegenerate(GpuSurface s, vec3 cross, vec3 tu, vec3 tv, float w) {
    const float relative2 = 4096.0 * 1.4210855e-14;  // (64 eps)^2
    const float absolute2 = 1.1920929e-7;            // sqrt(eps)^2
    float uRange = knotValues[s.knotUOffset + s.rows] - knotValues[s.knotUOffset + s.degreeU];
    float vRange = knotValues[s.knotVOffset + s.cols] - knotValues[s.knotVOffset + s.degreeV];
    float w2 = 1.0 / (w * w);
    float du2 = dot(tu, tu) * w2, dv2 = dot(tv, tv) * w2, diagonal2 = s.diagonal * s.diagonal;
    return !(dot(cross, cross) * w2 * w2 > relative2 * du2 * dv2) || !(du2 * uRange * uRange > absolute2 * diagonal2) ||
           !(dv2 * vRange * vRange > absolute2 * diagonal2);
}

// Position and unit normal at (u, v) inside the knot span (spanU, spanV), with the CPU
// reference's rule for collapsed edges (core/nurbs/surface.h): where dS/du x dS/dv vanishes,
// the normal is taken at (u, v) nudged towards the domain centre by 1e-4 of the range. Only
// surfaces flagged kSurfaceMayDegenerate (coincident neighbouring control points) check.
void evaluateInSpan(GpuSurface s, int spanU, int spanV, float u, float v, out vec3 position, out vec3 normal) {
    vec4 point, du, dv;
    evaluateHomogeneous(s, spanU, spanV, u, v, point, du, dv);
    position = point.xyz / point.w;
    vec3 tu, tv;
    vec3 n = unnormalisedNormal(point, du, dv, position, tu, tv);
    if (kApplyDegenerateRule && (s.flags & kSurfaceMayDegenerate) != 0 && normalIsDegenerate(s, n, tu, tv, point.w)) {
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

// The parameters of tessellation coordinates t of a patch, exact at the span's knots.
vec2 patchParameters(GpuSurface s, GpuPatch p, vec2 t) {
    float u0 = knotValues[s.knotUOffset + p.spanU], u1 = knotValues[s.knotUOffset + p.spanU + 1];
    float v0 = knotValues[s.knotVOffset + p.spanV], v1 = knotValues[s.knotVOffset + p.spanV + 1];
    return vec2(t.x == 1.0 ? u1 : mix(u0, u1, t.x), t.y == 1.0 ? v1 : mix(v0, v1, t.y));
}

// Tessellation coordinates of the point at c along a patch's edge (u = 0, v = 0, u = 1, v = 1).
vec2 edgeCoordinates(int edge, float c) {
    return edge == 0 ? vec2(0.0, c) : edge == 1 ? vec2(c, 0.0) : edge == 2 ? vec2(1.0, c) : vec2(c, 1.0);
}
