// GPU-visible structures, declared once in the subset of C++ and GLSL that both compile
// (std430 layout; every member is a 4-byte int or float or a 16-byte-aligned vec4 at a 16-byte
// offset). C++ includes it through engine/gpu_types.h, which static_asserts sizes and offsets;
// shaders include it directly.
#ifndef MF_GPU_LAYOUT_H
#define MF_GPU_LAYOUT_H

// One surface of the compute evaluator's input: where its data lie in the shared buffers and
// the grid it is evaluated on (gridU x gridV points, uniform over its parameter domain).
struct GpuSurface {
    int degreeU;
    int degreeV;
    int rows;           // control points along u
    int cols;           // control points along v
    int controlOffset;  // first homogeneous control point (w x, w y, w z, w) in the control buffer
    int knotUOffset;    // first u knot in the knot buffer (rows + degreeU + 1 knots)
    int knotVOffset;    // first v knot (cols + degreeV + 1 knots)
    int vertexOffset;   // first output vertex; vertex (i, j) is vertexOffset + i * gridV + j
    int gridU;
    int gridV;
    int reserved0;
    int reserved1;
};

// An evaluated surface point: position (w = 1) and unit normal (w = 0).
struct GpuVertex {
    vec4 position;
    vec4 normal;
};

#endif  // MF_GPU_LAYOUT_H
