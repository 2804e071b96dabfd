#pragma once
// Proportion files (assets/proportions.txt): the named measurements and ratios of
// core/model/proportions.h. Lines:
//   # TEXT                                 comment; those before the first m line are kept
//   m NAME TERM [TERM ...] DESCRIPTION     a measurement: the mean of its TERMs, each A:B, the
//                                          distance between points A and B; a point is a landmark
//                                          index (iBUG 68, zero-based) or several joined by +
//                                          (their mean): 31:35, 19:37+38
//   r NAME NUMERATOR DENOMINATOR IDEAL DESCRIPTION
//                                          a ratio of two measurements; IDEAL a canon's value or -
// Names are 1 to 64 of A-Z a-z 0-9 _ . -, unique; a ratio names measurements of the file. Errors
// are "FILE:LINE: rule", every one found.

#include "core/model/proportions.h"
#include "core/util/result.h"

#include <string>
#include <string_view>

namespace mf {

inline constexpr int kProportionLandmarks = 68;  // iBUG

Result<Proportions> parseProportions(std::string_view text, const std::string& fileName);
Result<Proportions> readProportions(const std::string& path);

}  // namespace mf
