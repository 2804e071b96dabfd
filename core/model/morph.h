#pragma once
// Morph deltas (the mechanism of expressions): each target is a delta net (dx, dy, dz, dw per
// control point, on the Cartesian point and its weight), blended with per-frame weights:
//   P' = P + sum_k w_k dP_k,  W' = max(W + sum_k w_k dW_k, kMinimumBlendedWeight).
// Deltas act on Cartesian points, so a position delta moves a point by the same amount whatever
// its weight. The engine blends on the GPU with the same formula (shaders/morph_blend.comp).

#include "core/nurbs/homogeneous.h"
#include "core/util/result.h"

#include <glm/vec4.hpp>

#include <span>
#include <vector>

namespace mf {

inline constexpr double kMinimumBlendedWeight = 1e-6;  // keeps blended weights > 0

using DeltaNet = std::vector<glm::dvec4>;  // one (dx, dy, dz, dw) per control point

// base holds homogeneous control points; every delta net base.size() entries; one weight per net.
Result<std::vector<Vec4<double>>> blendMorphs(std::span<const Vec4<double>> base, std::span<const DeltaNet> deltas,
                                              std::span<const double> weights);

}  // namespace mf
