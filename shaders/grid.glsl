// The compute evaluator's parameter table, shared by its passes: every surface's u samples, then
// its v samples (engine/compute_grid.h); the bases at them (tabulate_columns.comp) are indexed alike.
layout(std430, set = 1, binding = 2) readonly buffer GridParameters { float gridParameters[]; };
