#version 450
// Evaluates the rational surface at the tessellated parameters of one patch with analytic
// normals (shaders/surface_eval.glsl, the shared basis source). Parameters come from the
// patch's knot interval; the span is found from the parameter (mfFindSpanFrom), so a vertex on an
// edge shared by two patches of a surface is computed identically by both; a vertex on a seam
// with another surface takes its position from the seam's owner (GpuPatchSeams), so both
// surfaces hold the same bits there. With -DMF_CAPTURE, every vertex is also appended to a
// storage buffer with its coordinates and patch, for the parity and seam tests.
#extension GL_GOOGLE_include_directive : require
#include "engine/gpu_layout.h"
#include "shaders/surface_eval.glsl"
#include "shaders/frame.glsl"

layout(quads, equal_spacing, ccw) in;
layout(location = 0) patch in int tessPatch;
layout(location = 1) patch in vec2 tessLevels;
layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec2 gridCoord;  // tessellation grid coordinates, for the wireframe
layout(location = 3) flat out int surfaceIndex;

#ifdef MF_CAPTURE
layout(std430, set = 1, binding = 1) buffer Capture {
    uint capturedCount;  // may pass the capacity: the host then knows records were lost
    uint capturePadding[3];
    GpuCapturedVertex captured[];
};
#endif

// The patch and tessellation coordinates whose evaluation gives this vertex's position: its own,
// or on an edge or corner shared with another surface, the owner's (GpuPatchSeams).
void positionSource(int patchIndex, vec2 t, out int source, out vec2 sourceT) {
    source = patchIndex;
    sourceT = t;
    bool uEdge = t.x == 0.0 || t.x == 1.0, vEdge = t.y == 0.0 || t.y == 1.0;
    if (uEdge && vEdge) {
        int c = 2 * int(t.x) + int(t.y);
        if (seams[patchIndex].cornerPatch[c] >= 0) {
            source = seams[patchIndex].cornerPatch[c];
            sourceT = vec2(float(seams[patchIndex].cornerMap[c] >> 1), float(seams[patchIndex].cornerMap[c] & 1));
        }
    } else if (uEdge || vEdge) {
        int e = uEdge ? (t.x == 0.0 ? 0 : 2) : (t.y == 0.0 ? 1 : 3);
        int map = seams[patchIndex].edgeMap[e];
        if (seams[patchIndex].edgePatch[e] >= 0) {
            float c = uEdge ? t.y : t.x;
            source = seams[patchIndex].edgePatch[e];
            sourceT = map >= kSeamCollapsedEdge ? vec2(float((map - kSeamCollapsedEdge) >> 1), float(map & 1))  // a corner
                               : edgeCoordinates(map & 3, map >= 4 ? 1.0 - c : c);
        }
    }
}

// Position and unit normal at tessellation coordinates t of a patch.
void evaluateAt(int patchIndex, vec2 t, out vec3 position, out vec3 normal) {
    GpuPatch p = patches[patchIndex];
    GpuSurface s = surfaces[p.surface];
    vec2 uv = patchParameters(s, p, t);
    evaluateInSpan(s, mfFindSpanFrom(s.rows - 1, p.spanU, uv.x, s.knotUOffset),
                   mfFindSpanFrom(s.cols - 1, p.spanV, uv.y, s.knotVOffset), uv.x, uv.y, position, normal);
}

void main() {
    vec2 t = gl_TessCoord.xy;
    int source;
    vec2 sourceT;
    positionSource(tessPatch, t, source, sourceT);
    // This patch's evaluation, and on a seam the owner's for the position (the normal stays this
    // patch's: a crease keeps each side's shading). The first reads one patch's data for all the
    // patch's vertices, which lavapipe loads once rather than per vertex.
    vec3 position, normal;
    evaluateAt(tessPatch, t, position, normal);
    if (source != tessPatch) {
        vec3 ownerNormal;
        evaluateAt(source, sourceT, position, ownerNormal);
    }
    worldPosition = position;
    worldNormal = normal;
    gridCoord = t * tessLevels;
    surfaceIndex = patches[tessPatch].surface;
    gl_Position = frame.viewProjection * vec4(position, 1.0);
#ifdef MF_CAPTURE
    uint slot = atomicAdd(capturedCount, 1u);
    if (slot < uint(captured.length()))
        captured[slot] = GpuCapturedVertex(vec4(position, 1.0), vec4(normal, 0.0), vec4(t, float(tessPatch), 0.0));
#endif
}
