#version 450
// One vertex per patch: its index in the patch table (draws are split into ranges of patches with
// firstVertex, so gl_VertexIndex is the patch index). The patch data come from storage buffers.
layout(location = 0) out int patchIndex;

void main() {
    patchIndex = gl_VertexIndex;
    gl_Position = vec4(0.0);
}
