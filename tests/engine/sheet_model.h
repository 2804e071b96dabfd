#pragma once
// A test model for the GPU evaluators: six sheets like face patches.

#include "core/nurbs/surface.h"

#include <vector>

namespace mf::test {

// Wavy height fields over grids, weights in [0.5, 2], non-uniform knots with repeated interior
// knots, degrees 1 to 3, side by side along x.
std::vector<Surface<double>> sheetModel();

}  // namespace mf::test
