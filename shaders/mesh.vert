#version 450
// The compute path's vertex stage: the compute evaluator's grid vertices (positions and unit
// normals, already evaluated) pulled from their storage buffer. One indexed draw per surface, with
// vertexOffset at the surface's first vertex and firstInstance = the surface's index. The outputs
// match the tessellation path's, so both share shaders/surface.frag.
#extension GL_GOOGLE_include_directive : require
#include "engine/gpu_layout.h"
#include "shaders/frame.glsl"

layout(std430, set = 0, binding = 0) readonly buffer Vertices { GpuVertex vertices[]; };
layout(push_constant) uniform Grid { int firstVertex, gridV; } grid;  // of the surface drawn

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec2 gridCoord;  // grid row and column, for the wireframe
layout(location = 3) flat out int surfaceIndex;

void main() {
    GpuVertex v = vertices[gl_VertexIndex];
    int local = gl_VertexIndex - grid.firstVertex;
    worldPosition = v.position.xyz;
    worldNormal = v.normal.xyz;
    gridCoord = vec2(local / grid.gridV, local % grid.gridV);
    surfaceIndex = gl_InstanceIndex;
    gl_Position = frame.viewProjection * vec4(v.position.xyz, 1.0);
}
