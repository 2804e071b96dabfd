#version 450
// Last pass of the compute evaluator: a vertex on a seam takes the position of the seam owner's
// vertex at the same point (engine/compute_grid.h), so both surfaces hold the same bits there;
// its normal stays its own surface's.
#extension GL_GOOGLE_include_directive : require

#include "engine/gpu_layout.h"

layout(local_size_x = 64) in;
layout(std430, set = 1, binding = 0) buffer Vertices { GpuVertex vertices[]; };
layout(std430, set = 1, binding = 3) readonly buffer Copies { ivec2 copies[]; };  // (vertex, from)
layout(push_constant) uniform Count { int count; } copyCount;

void main() {
    int k = int(gl_GlobalInvocationID.x);
    if (k >= copyCount.count) return;
    vertices[copies[k].x].position = vertices[copies[k].y].position;
}
