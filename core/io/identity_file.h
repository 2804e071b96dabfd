#pragma once
// Identity files (.zid): a set of units that move nearly every control point, such as the ICT
// identity modes fitted to the generic face (assets/identities.zid), dense and quantised, where
// an expression file (core/io/expression_file.h) would list every control point with its own line.
// Lines:
//   # TEXT                      comment; those before the h line are the set's comments
//   h UNITS SURFACES STEP       the number of units, of surfaces of the model, and the quantum (cm)
//   e NAME                      starts a unit: 1 to 64 of A-Z a-z 0-9 _ . -, unique
//   s SURFACE N N N ...         the unit's deltas of surface SURFACE's whole net, row-major, three
//                               integers (DX DY DZ) per control point, in steps of STEP cm
// A unit's surfaces without an s line do not move; weights never do. Reading needs the model (ids
// and net sizes) and reports every error as "FILE:LINE: rule"; hostile counts are refused before
// anything is allocated for them. Writing is canonical (surfaces in id order, nets that move at
// all) and quantises every delta to the nearest step, so write, read, write gives the same bytes,
// and copies of a shared control point, which hold the same delta, keep the same delta.

#include "core/model/expression_set.h"
#include "core/util/result.h"

#include <string>
#include <string_view>

namespace mf {

inline constexpr int kMaxIdentityUnits = 1000;
inline constexpr double kMaxIdentityStep = 1.0;        // cm
inline constexpr long long kMaxIdentitySteps = 1'000'000'000;  // |N|

Result<ExpressionSet> parseIdentities(std::string_view text, const std::string& fileName, const SurfaceModel& model);
Result<ExpressionSet> readIdentities(const std::string& path, const SurfaceModel& model);

// step: the quantum, in (0, kMaxIdentityStep] cm; every delta must be within kMaxIdentitySteps steps.
Result<std::string> formatIdentities(const ExpressionSet& set, const SurfaceModel& model, double step);
Status writeIdentities(const std::string& path, const ExpressionSet& set, const SurfaceModel& model,
                       double step);  // atomic

}  // namespace mf
