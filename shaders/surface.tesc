#version 450
// Tessellation levels of one patch (a knot span). An edge's level depends only on that edge: in
// adaptive mode, on the screen-space length of the polyline through its two corners and its
// midpoint, evaluated by parameter (the span found from it, mfFindSpanFrom), so the two patches
// sharing an edge compute the same level from the same arithmetic and meet without cracks.
#extension GL_GOOGLE_include_directive : require
#include "engine/gpu_layout.h"
#include "shaders/surface_eval.glsl"
#include "shaders/frame.glsl"

layout(vertices = 1) out;
layout(location = 0) in int patchIndex[];
layout(location = 0) patch out int tessPatch;
layout(location = 1) patch out vec2 tessLevels;  // inner levels, for the wireframe

// Screen position (pixels) of the surface point at (u, v) of the patch; w <= 0 marks a point
// behind the eye.
vec3 toScreen(GpuSurface s, GpuPatch p, vec2 uv) {
    vec3 position, normal;
    evaluateInSpan(s, mfFindSpanFrom(s.rows - 1, p.spanU, uv.x, s.knotUOffset),
                   mfFindSpanFrom(s.cols - 1, p.spanV, uv.y, s.knotVOffset), uv.x, uv.y, position, normal);
    vec4 clip = frame.viewProjection * vec4(position, 1.0);
    return vec3((clip.xy / clip.w * 0.5 + 0.5) * frame.viewport.xy, clip.w);
}

void main() {
    GpuPatch p = patches[patchIndex[0]];
    GpuSurface s = surfaces[p.surface];
    tessPatch = patchIndex[0];
    float fixedLevel = frame.tessellation.x;
    vec4 outer;
    if (fixedLevel > 0.0) {
        outer = vec4(fixedLevel);
    } else {
        float u0 = knotValues[s.knotUOffset + p.spanU], u1 = knotValues[s.knotUOffset + p.spanU + 1];
        float v0 = knotValues[s.knotVOffset + p.spanV], v1 = knotValues[s.knotVOffset + p.spanV + 1];
        float um = 0.5 * (u0 + u1), vm = 0.5 * (v0 + v1);
        // Quad domain edges: outer[0] is u = 0, [1] v = 0, [2] u = 1, [3] v = 1 (gl_TessCoord);
        // each as (corner, midpoint, corner), evaluated in one loop (one copy of the evaluator in
        // the compiled shader).
        vec2 edges[4][3] = vec2[4][3](vec2[3](vec2(u0, v0), vec2(u0, vm), vec2(u0, v1)),
                                      vec2[3](vec2(u0, v0), vec2(um, v0), vec2(u1, v0)),
                                      vec2[3](vec2(u1, v0), vec2(u1, vm), vec2(u1, v1)),
                                      vec2[3](vec2(u0, v1), vec2(um, v1), vec2(u1, v1)));
        float maxLevel = frame.viewport.w;
        for (int e = 0; e < 4; ++e) {
            float pixels = 0.0;
            bool behind = false;
            vec3 previous = vec3(0.0);
            for (int k = 0; k < 3; ++k) {
                vec3 point = toScreen(s, p, edges[e][k]);
                behind = behind || point.z <= 0.0;
                if (k > 0) pixels += length(point.xy - previous.xy);
                previous = point;
            }
            outer[e] = behind ? maxLevel : clamp(ceil(pixels / frame.viewport.z), 1.0, maxLevel);
        }
    }
    gl_TessLevelOuter[0] = outer[0];
    gl_TessLevelOuter[1] = outer[1];
    gl_TessLevelOuter[2] = outer[2];
    gl_TessLevelOuter[3] = outer[3];
    gl_TessLevelInner[0] = max(outer[1], outer[3]);  // subdivisions along u
    gl_TessLevelInner[1] = max(outer[0], outer[2]);  // along v
    tessLevels = vec2(gl_TessLevelInner[0], gl_TessLevelInner[1]);
}
