#version 450
// The compute evaluator: every surface at every point of its parameter grid, position and unit
// normal, with the shared basis source (core/nurbs/shared_basis.h) the CPU reference includes.
// Dispatch: x over a surface's grid points (64 per group), y over surfaces.
#extension GL_GOOGLE_include_directive : require

#include "engine/gpu_layout.h"

layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) readonly buffer Surfaces { GpuSurface surfaces[]; };
layout(std430, set = 0, binding = 1) readonly buffer ControlPoints { vec4 controlPoints[]; };
layout(std430, set = 0, binding = 2) readonly buffer Knots { float knotValues[]; };
layout(std430, set = 0, binding = 3) writeonly buffer Vertices { GpuVertex vertices[]; };

#define MF_KNOTS_PARAM int knotBase
#define MF_KNOTS_ARG knotBase
#define MF_KNOT(i) knotValues[knotBase + (i)]
#define MF_MAX_DERIV 1
#include "core/nurbs/shared_basis.h"

// Homogeneous point and first partial derivatives at (u, v).
void evaluate(GpuSurface s, float u, float v, out vec4 point, out vec4 du, out vec4 dv) {
    int spanU = mfFindSpan(s.rows - 1, s.degreeU, u, s.knotUOffset);
    int spanV = mfFindSpan(s.cols - 1, s.degreeV, v, s.knotVOffset);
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

void main() {
    int surfaceIndex = int(gl_GlobalInvocationID.y);
    GpuSurface s = surfaces[surfaceIndex];
    int index = int(gl_GlobalInvocationID.x);
    if (index >= s.gridU * s.gridV) return;
    int i = index / s.gridV;
    int j = index - i * s.gridV;
    float u0 = knotValues[s.knotUOffset + s.degreeU], u1 = knotValues[s.knotUOffset + s.rows];
    float v0 = knotValues[s.knotVOffset + s.degreeV], v1 = knotValues[s.knotVOffset + s.cols];
    float u = i == s.gridU - 1 ? u1 : u0 + (u1 - u0) * float(i) / float(s.gridU - 1);
    float v = j == s.gridV - 1 ? v1 : v0 + (v1 - v0) * float(j) / float(s.gridV - 1);

    vec4 point, du, dv;
    evaluate(s, u, v, point, du, dv);
    vec3 position = point.xyz / point.w;
    // w dS/du and w dS/dv: the common factor 1/w does not change the normal's direction.
    vec3 tu = du.xyz - du.w * position;
    vec3 tv = dv.xyz - dv.w * position;
    vec3 n = cross(tu, tv);
    // A collapsed edge: take the normal nudged towards the domain centre (the CPU reference's rule,
    // core/nurbs/surface.h, with its float nudge of 1e-4 of the range).
    if (!(dot(n, n) > 4096.0 * 1.42e-14 * dot(tu, tu) * dot(tv, tv))) {
        float nu = u + ((u0 + u1) * 0.5 - u) * 2e-4;
        float nv = v + ((v0 + v1) * 0.5 - v) * 2e-4;
        evaluate(s, nu, nv, point, du, dv);
        vec3 p = point.xyz / point.w;
        n = cross(du.xyz - du.w * p, dv.xyz - dv.w * p);
    }
    float length2 = dot(n, n);
    vertices[s.vertexOffset + index] = GpuVertex(vec4(position, 1.0), vec4(length2 > 0.0 ? n * inversesqrt(length2) : vec3(0.0), 0.0));
}
