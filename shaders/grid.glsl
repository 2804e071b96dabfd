// The compute evaluator's push constants and grid parameters (shared by its two passes).
layout(push_constant) uniform Grid { int gridU; int gridV; int surface; } grid;

// Parameter i of count, uniform over [start, end] and exact at the end.
float gridParameter(float start, float end, int i, int count) {
    return i == count - 1 ? end : start + (end - start) * float(i) / float(count - 1);
}
