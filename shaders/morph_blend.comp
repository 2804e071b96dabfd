#version 450
// Morph blending (core/model/morph.h's formula): control point i becomes
//   P' = P + sum_k w_k dP_k,  W' = max(W + sum_k w_k dW_k, 1e-6),
// written homogeneous (W' P', W') into the buffer every evaluator reads.
layout(local_size_x = 64) in;
layout(std430, set = 0, binding = 0) readonly buffer Base { vec4 base[]; };      // (x, y, z, w)
layout(std430, set = 0, binding = 1) readonly buffer Deltas { vec4 deltas[]; };  // target k at k * count
layout(std430, set = 0, binding = 2) readonly buffer Weights { float weights[]; };
layout(std430, set = 0, binding = 3) writeonly buffer Controls { vec4 controls[]; };
layout(std430, set = 0, binding = 4) readonly buffer Masks { uint masks[]; };  // engine/morph_blender.cpp
layout(push_constant) uniform Counts { int count; int targets; } counts;

void main() {
    int i = int(gl_GlobalInvocationID.x);
    if (i >= counts.count) return;
    vec4 blended = base[i];
    // A unit at weight 0, or whose deltas on this workgroup's points are all zero, adds nothing:
    // skipping it (the same branch for every invocation) saves its reads. A capture has few units
    // active at a time, and each unit moves a part of the face.
    int words = (counts.targets + 31) / 32, block = int(gl_WorkGroupID.x);
    for (int k = 0; k < counts.targets; ++k) {
        const float weight = weights[k];
        const bool moves = (masks[block * words + k / 32] & (1u << (k % 32))) != 0u;
        if (weight != 0.0 && moves) blended += weight * deltas[k * counts.count + i];
    }
    float w = max(blended.w, 1e-6);
    controls[i] = vec4(blended.xyz * w, w);
}
