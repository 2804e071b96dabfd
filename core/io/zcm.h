#pragma once
// ZCM files: the curve face model in the source document's format (Appendix A (a)).
//   # TEXT                  comment; those before the h line are the model's comments
//   h NUM                   the number of curve features; the first line that is not a comment
//   f ID DESCRIPTION        curve feature ID (0 .. NUM-1) and its one-line description
//   - ID NUM                number of control points
//   = ID NUM                number of knots = control points + order (the document: + 4)
//   c ID INDEX X Y Z [W]    control point INDEX, Cartesian; W (weight) is MimicFace's backwards-
//                           compatible extension: absent reads as 1, and the writer omits it when
//                           every weight of the curve is 1
//   u ID INDEX t            knot INDEX
// The file has no order line: it is the knot count minus the control point count. The document
// uses 4 (cubic); orders 2 to 8 are read and written.
//
// After the h line, lines may come in any order. The reader collects every line, then checks:
// each of the NUM curves defined once by an f line, each count given once, every index in range
// and given once, knots valid (validateKnots), weights finite and > 0. It reports every error it
// finds, each as "FILE:LINE: rule", one per line of the Error's message.
//
// The writer writes the canonical form (comments, h, then per curve f, -, =, c..., u...) with
// numbers in the shortest text that reads back to the same double, so write, read, write gives
// identical bytes. A rational control point is written as (wx/w, wy/w, wz/w, w); reading it back
// gives the original homogeneous values to within one rounding.

#include "core/model/face_model.h"
#include "core/util/result.h"

#include <string>
#include <string_view>

namespace mf {

Result<CurveModel> parseZcm(std::string_view text, const std::string& fileName);
Result<CurveModel> readZcm(const std::string& path);  // refuses files over modeltext::kMaxModelFileBytes

// Refuses (and writes nothing for) a model that fails validateCurveModel or the reader's limits.
Result<std::string> formatZcm(const CurveModel& model);
Status writeZcm(const std::string& path, const CurveModel& model);  // atomic: temporary, then rename

}  // namespace mf
