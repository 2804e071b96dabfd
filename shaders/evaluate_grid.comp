#version 450
// The compute evaluator: every surface at every point of its parameter grid, position and unit
// normal, with the shared basis source (core/nurbs/shared_basis.h) the CPU reference includes.
// Dispatch: x over a surface's grid points (64 per group), y over surfaces.
#extension GL_GOOGLE_include_directive : require

#include "engine/gpu_layout.h"

#include "shaders/surface_eval.glsl"

layout(local_size_x = 64) in;
layout(std430, set = 1, binding = 0) writeonly buffer Vertices { GpuVertex vertices[]; };
layout(push_constant) uniform Grid { int gridU; int gridV; } grid;

void main() {
    int surfaceIndex = int(gl_GlobalInvocationID.y);
    GpuSurface s = surfaces[surfaceIndex];
    int index = int(gl_GlobalInvocationID.x);
    if (index >= grid.gridU * grid.gridV) return;
    int i = index / grid.gridV;
    int j = index - i * grid.gridV;
    float u0 = knotValues[s.knotUOffset + s.degreeU], u1 = knotValues[s.knotUOffset + s.rows];
    float v0 = knotValues[s.knotVOffset + s.degreeV], v1 = knotValues[s.knotVOffset + s.cols];
    float u = i == grid.gridU - 1 ? u1 : u0 + (u1 - u0) * float(i) / float(grid.gridU - 1);
    float v = j == grid.gridV - 1 ? v1 : v0 + (v1 - v0) * float(j) / float(grid.gridV - 1);
    vec3 position, normal;
    evaluateSurface(s, u, v, position, normal);
    vertices[surfaceIndex * grid.gridU * grid.gridV + index] = GpuVertex(vec4(position, 1.0), vec4(normal, 0.0));
}
