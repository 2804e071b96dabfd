// The compute evaluator's push constants and grid tables (shared by its passes): one surface's
// grid per dispatch, its parameters in the table of every surface's u then v samples
// (engine/compute_grid.h), and the bases at them (tabulate_columns.comp) indexed alike.
layout(push_constant) uniform Grid {
    int surface;
    int gridU;        // samples along u (grid rows)
    int gridV;        // and along v (grid columns)
    int firstVertex;  // of the surface's grid: vertex (i, j) is firstVertex + i * gridV + j
    int firstU;       // of its u samples in the parameter table
    int firstV;       // of its v samples
    int rowsPerGroup;  // grid rows per workgroup of the evaluation pass
} grid;

layout(std430, set = 1, binding = 2) readonly buffer GridParameters { float gridParameters[]; };
