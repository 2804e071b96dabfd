#version 450
// Tessellation levels of one patch (a knot span). An edge's level depends only on that edge: in
// adaptive mode, on the screen-space length of the polyline through its two corners and its
// midpoint, evaluated by parameter (the span found from it, mfFindSpanFrom) and, on an edge
// shared with another surface, by the edge's owner (GpuPatchSeams), so the two patches sharing an
// edge compute the same level from the same arithmetic and meet without cracks.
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
    vec3 position = evaluatePointInSpan(s, mfFindSpanFrom(s.rows - 1, p.spanU, uv.x, s.knotUOffset),
                                        mfFindSpanFrom(s.cols - 1, p.spanV, uv.y, s.knotVOffset), uv.x, uv.y);
    vec4 clip = frame.viewProjection * vec4(position, 1.0);
    return vec3((clip.xy / clip.w * 0.5 + 0.5) * frame.viewport.xy, clip.w);
}

// Whether the patch is certainly outside the view: a rational patch with positive weights lies in
// the convex hull of its control window, so when every control point is beyond one clip plane the
// whole patch is. Such patches get level 0 and are discarded before evaluation.
bool outsideView(GpuSurface s, GpuPatch p) {
    // Largest distance inside the low planes (x >= -w, y >= -w, z >= 0) and smallest beyond the
    // high ones (x <= w, y <= w, z <= w) over the control window.
    vec3 maxInsideLow = vec3(-1e30), minBeyondHigh = vec3(1e30);
    for (int i = 0; i <= s.degreeU; ++i)
        for (int j = 0; j <= s.degreeV; ++j) {
            vec4 pw = controlPoints[s.controlOffset + (p.spanU - s.degreeU + i) * s.cols + p.spanV - s.degreeV + j];
            vec4 clip = frame.viewProjection * vec4(pw.xyz / pw.w, 1.0);
            maxInsideLow = max(maxInsideLow, vec3(clip.x + clip.w, clip.y + clip.w, clip.z));
            minBeyondHigh = min(minBeyondHigh, clip.xyz - vec3(clip.w));
        }
    return any(lessThan(maxInsideLow, vec3(0.0))) || any(greaterThan(minBeyondHigh, vec3(0.0)));
}

void main() {
    GpuPatch p = patches[patchIndex[0]];
    GpuSurface s = surfaces[p.surface];
    tessPatch = patchIndex[0];
    if (frame.tessellation.y == 0.0 && outsideView(s, p)) {  // never while capturing vertices
        gl_TessLevelOuter[0] = gl_TessLevelOuter[1] = gl_TessLevelOuter[2] = gl_TessLevelOuter[3] = 0.0;
        gl_TessLevelInner[0] = gl_TessLevelInner[1] = 0.0;
        tessLevels = vec2(0.0);
        return;
    }
    float fixedLevel = frame.tessellation.x;
    vec4 outer;
    if (fixedLevel > 0.0) {
        outer = vec4(fixedLevel);
    } else {
        // Each edge as (corner, midpoint, corner): the patch's 4 corners and 4 edge midpoints, and
        // for an edge shared with another surface its owner's three (GpuPatchSeams), all evaluated
        // in one loop (one copy of the evaluator in the compiled shader).
        const ivec3 ownEdges[4] = ivec3[4](ivec3(0, 4, 1), ivec3(0, 5, 2), ivec3(2, 6, 3), ivec3(1, 7, 3));
        int source[20];
        vec2 at[20];
        ivec3 edgePoints[4];
        for (int k = 0; k < 8; ++k) {
            source[k] = patchIndex[0];
            at[k] = k < 4 ? vec2(float(k >> 1), float(k & 1)) : edgeCoordinates(k - 4, 0.5);
        }
        int count = 8;
        for (int e = 0; e < 4; ++e) {
            int map = seams[patchIndex[0]].edgeMap[e], owner = seams[patchIndex[0]].edgePatch[e];
            edgePoints[e] = ownEdges[e];
            if (owner < 0 || map >= kSeamCollapsedEdge) continue;  // collapsed: its own length, 0
            for (int c = 0; c < 3; ++c) {
                source[count + c] = owner;
                at[count + c] = edgeCoordinates(map & 3, 0.5 * float(c));
            }
            edgePoints[e] = ivec3(count, count + 1, count + 2);
            count += 3;
        }
        vec3 screen[20];
        for (int k = 0; k < count; ++k) {
            GpuPatch q = patches[source[k]];
            GpuSurface qs = surfaces[q.surface];
            screen[k] = toScreen(qs, q, patchParameters(qs, q, at[k]));
        }
        float maxLevel = frame.viewport.w;
        for (int e = 0; e < 4; ++e) {
            vec3 a = screen[edgePoints[e].x], m = screen[edgePoints[e].y], b = screen[edgePoints[e].z];
            bool behind = a.z <= 0.0 || m.z <= 0.0 || b.z <= 0.0;
            float pixels = length(m.xy - a.xy) + length(b.xy - m.xy);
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
