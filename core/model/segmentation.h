#pragma once
// The generic face's segmentation as data (assets/generic_face_curves.txt): for each of the 34
// curve features, the scan vertices that are its data points, in curve order.
//
//   # TEXT                 comment
//   ID NAME POINT...       curve feature ID (0..33, each once), a one-word name, then its data
//                          points: a vertex index (0-based) or lmN, the vertex of Multi-PIE
//                          landmark N (0..67) in the landmark file
//
// Checks: every ID once, at least 2 points per curve, every vertex inside the scan, no point
// repeated by its successor (consecutive data points must differ for the chord parameterisation).

#include "core/model/feature_ids.h"
#include "core/util/result.h"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mf {

struct CurveDataPoints {
    CurveFeatureID id = cfNull;
    std::string name;          // e.g. "nose-centre"
    std::vector<int> vertices;  // scan vertex of each data point
};

// result[i].id == i for i in 0..kCurveFeatureCount-1.
Result<std::vector<CurveDataPoints>> parseCurveSegmentation(std::string_view text, const std::string& fileName,
                                                            std::span<const int> landmarks, int vertexCount);
Result<std::vector<CurveDataPoints>> readCurveSegmentation(const std::string& path, std::span<const int> landmarks,
                                                           int vertexCount);

}  // namespace mf
