#pragma once
// Point list files: one point per line as "x y z"; blank lines and lines starting with # are
// ignored (a # after the numbers starts a comment too). Errors name the file and line.

#include "core/util/result.h"

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace mf {

inline constexpr size_t kMaxPointListPoints = 1'000'000;

Result<std::vector<glm::dvec3>> parsePointList(const std::string& text, const std::string& fileName);
Result<std::vector<glm::dvec3>> readPointList(const std::string& path);

}  // namespace mf
