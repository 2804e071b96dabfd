#version 450
// Compiles the shared basis source as GLSL, as the engine's evaluators will include it, and
// evaluates the cubic basis at parameters from a buffer. Built twice: float, and with
// -DMF_CHECK_DOUBLE the double-precision twin (shaderFloat64) for parity with the CPU reference.
#extension GL_GOOGLE_include_directive : require

#ifdef MF_CHECK_DOUBLE
#define MF_REAL double
#define RealVec4 dvec4
#else
#define MF_REAL float
#define RealVec4 vec4
#endif

layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) readonly buffer Knots { MF_REAL knotValues[]; };
layout(std430, set = 0, binding = 1) readonly buffer Params { MF_REAL params[]; };
layout(std430, set = 0, binding = 2) writeonly buffer Basis { RealVec4 basisOut[]; };
layout(push_constant) uniform Push { int n; int count; } pc;

#define MF_KNOTS_PARAM int knotBase
#define MF_KNOTS_ARG knotBase
#define MF_KNOT(i) knotValues[knotBase + (i)]
#include "core/nurbs/shared_basis.h"

void main() {
    int index = int(gl_GlobalInvocationID.x);
    if (index >= pc.count) return;
    Real u = params[index];
    int span = mfFindSpan(pc.n, 3, u, 0);
    Real values[4];
    Real derivs[4];
    mfCubicBasis(span, u, 0, values, derivs);
    basisOut[2 * index] = RealVec4(values[0], values[1], values[2], values[3]);
    basisOut[2 * index + 1] = RealVec4(derivs[0], derivs[1], derivs[2], derivs[3]);
}
