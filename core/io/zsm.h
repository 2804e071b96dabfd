#pragma once
// ZSM files: the surface face model in the source document's format (Appendix A (b)).
//   # TEXT                   comment; those before the f line are the model's comments
//   f NUM DESCRIPTION        the number of surface features; the first line that is not a comment
//   s ID DESCRIPTION         surface feature ID (0 .. NUM-1) and its one-line description
//   r ID NUM                 rows of the control net (along u)
//   c ID NUM                 columns of the control net (along v)
//   d ID 4                   numbers per control point: always 4 (X Y Z W)
//   o ID ORDER               order (degree + 1) in both u and v; the document uses 4 (bicubic)
//   * ID ROW COL X Y Z W     control point (ROW, COL): Cartesian X Y Z and weight W, stored
//                            homogeneous as (W*X, W*Y, W*Z, W)
//   | ID NUM,  > ID INDEX t  u knot count (= rows + order) and u knot INDEX
//   - ID NUM,  ^ ID INDEX t  v knot count (= columns + order) and v knot INDEX
// Note that `c` and `-` mean other things than in ZCM. Orders 2 to 8 are read; one order serves
// both directions, so a surface whose u and v degrees differ cannot be written.
//
// Reading collects, then checks (as ZCM): every surface defined once, every setting given once,
// every index in range and given once, knots valid, weights finite and > 0; every error is
// reported as "FILE:LINE: rule". Writing is canonical (comments, f, then per surface s, r, c, d, o,
// * row by row, |, >..., -, ^...) and round-trips byte for byte.

#include "core/model/face_model.h"
#include "core/util/result.h"

#include <string>
#include <string_view>

namespace mf {

Result<SurfaceModel> parseZsm(std::string_view text, const std::string& fileName);
Result<SurfaceModel> readZsm(const std::string& path);  // refuses files over modeltext::kMaxModelFileBytes

// Refuses (and writes nothing for) a model that fails validateSurfaceModel, the reader's limits,
// or has a surface with different u and v degrees.
Result<std::string> formatZsm(const SurfaceModel& model);
Status writeZsm(const std::string& path, const SurfaceModel& model);  // atomic: temporary, then rename

}  // namespace mf
