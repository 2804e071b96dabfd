#pragma once
// What the benchmarks share: timing, the machine's description, the benchmark surface.

#include "core/nurbs/surface.h"
#include "ui/cli/json.h"

#include <functional>
#include <string>

namespace mf::cli {

struct Timing {
    double medianSeconds = 0, bestSeconds = 0;
    int runs = 0;
};

// Runs `work` once to warm up, then at least 7 times and for at least `minSeconds` in all.
Timing measure(const std::function<void()>& work, double minSeconds = 0.5);

std::string cpuName();
// Adds "machine": {"cpu": ..., "hardware_threads": ...}.
void writeMachine(JsonWriter& json);

// Issue 2's benchmark surface: 8 x 8 control points, clamped uniform knots
// {0,0,0,0,.2,.4,.6,.8,1,1,1,1} in both directions, a wavy sheet with weights in [1, 2].
Surface<double> benchmarkSurface();

}  // namespace mf::cli
