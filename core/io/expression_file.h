#pragma once
// Expression files: the expression units of a surface face model (core/model/expression_set.h)
// as control-net deltas, in the spirit of ZSM (Appendix A). Lines:
//   # TEXT                           comment; those before the h line are the set's comments
//   h UNITS SURFACES                 the number of expression units, and of surfaces of the model
//                                    they belong to; the first line that is not a comment
//   e NAME                           starts unit NAME: 1 to 64 of A-Z a-z 0-9 _ . -, unique
//   d SURFACE ROW COL DX DY DZ [DW]  the unit's delta of control point (ROW, COL) of surface
//                                    SURFACE: Cartesian DX DY DZ (cm) and weight DW (absent: 0)
// A unit's control points without a d line do not move. Each d line belongs to the last e line
// before it; every control point is given at most once per unit.
//
// Reading needs the model: surface ids, rows and columns must be inside its nets, numbers finite,
// names unique, UNITS e lines, SURFACES equal to the model's. Every error is reported as
// "FILE:LINE: rule" (core/util/text_reader.h, as ZCM and ZSM); hostile counts are refused before
// anything is allocated for them. Writing is canonical (comments, h, then per unit e and its
// non-zero deltas in surface, row, column order, numbers in the shortest text that reads back to
// the same double, DW only when non-zero) and round-trips byte for byte.

#include "core/model/expression_set.h"
#include "core/util/result.h"

#include <cstddef>
#include <string>
#include <string_view>

namespace mf {

inline constexpr int kMaxExpressionUnits = 1000;
// The reader holds UNITS dense delta nets: their total size is bounded too (256 MiB of deltas).
inline constexpr size_t kMaxExpressionDeltas = size_t{1} << 23;

// Every unit has one delta net per surface of the model, of its net's size, finite; names valid and unique.
Status validateExpressionSet(const ExpressionSet& set, const SurfaceModel& model);

Result<ExpressionSet> parseExpressions(std::string_view text, const std::string& fileName, const SurfaceModel& model);
Result<ExpressionSet> readExpressions(const std::string& path,
                                      const SurfaceModel& model);  // size limit: kMaxTextFileBytes

Result<std::string> formatExpressions(const ExpressionSet& set, const SurfaceModel& model);
Status writeExpressions(const std::string& path, const ExpressionSet& set, const SurfaceModel& model);  // atomic

}  // namespace mf
