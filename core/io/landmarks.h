#pragma once
// Landmark files: the 68 Multi-PIE landmarks of a scan as vertex indices, read from the JSON of
// ICT-FaceKit's landmark data: an object whose "landmarks_multi_pie68" member is an array of 68
// non-negative integers (other members are ignored). Only that member is parsed, strictly: a
// general JSON reader is not needed for this one array.

#include "core/util/result.h"

#include <string>
#include <string_view>
#include <vector>

namespace mf {

inline constexpr int kMultiPieLandmarkCount = 68;

Result<std::vector<int>> parseLandmarks(std::string_view json, const std::string& fileName);
Result<std::vector<int>> readLandmarks(const std::string& path);

}  // namespace mf
