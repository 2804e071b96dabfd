#pragma once
// What the ZCM and ZSM readers share (Appendix A) beyond core/util/text_reader.h: the reader's
// limits and the collect-then-validate placement of indexed values (control points, knots) that
// may come in any order. The comments before the header line are kept (the model's `comments`),
// later ones are ignored.

#include "core/nurbs/basis.h"
#include "core/util/result.h"
#include "core/util/text_reader.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mf::modeltext {


// The reader's limits, far above any face model, so that a hostile count is refused before
// anything is allocated: the generic face has 34 curves of ~20 control points and 21 nets of ~5 x 9.
inline constexpr std::uintmax_t kMaxModelFileBytes = 16u << 20;  // 16 MiB
inline constexpr int kMaxFeatures = 1000;                        // `h NUM` (ZCM), `f NUM` (ZSM)
inline constexpr int kMaxCurveControlPoints = 65536;             // `- ID NUM` (ZCM)
inline constexpr int kMaxNetSide = 1024;                         // `r ID NUM`, `c ID NUM` (ZSM)
inline constexpr int kMaxKnots = kMaxCurveControlPoints + kMaxOrder;

// Orders (degree + 1) the core evaluates: 2 .. kMaxOrder. The document uses 4 (cubic).
inline constexpr bool orderIsSupported(long long order) {
    return order >= 2 && order <= kMaxOrder;
}
std::string supportedOrders();  // "orders 2 to 8 (degree 1 to 7) are supported"

// One indexed value as read: a control point (row, col, X Y Z W; curves use col 0) or a knot
// (row = index, value[0] = t).
struct Entry {
    int line = 0;
    int row = 0;
    int col = 0;
    std::array<double, 4> value{};
};

// How placement names what it checks, e.g. {"surface 7", "control point", true} gives
// "surface 7 control point (3,12)"; grid == false gives "curve 0 knot 5".
struct EntryNames {
    std::string owner;
    std::string item;
    bool grid = false;
};

// The rows x cols values in row-major order, once every entry's index is inside the net, given
// once, and none is missing; otherwise nullopt with each problem reported (missing ones on
// `declaredLine`). Allocates only for entries that were read, never for a declared count alone.
std::optional<std::vector<std::array<double, 4>>> placeEntries(std::vector<Entry> entries, int rows, int cols,
                                                               int declaredLine, const EntryNames& names,
                                                               text::ErrorList& errors);

// One error on the header line for the feature ids in `missing` (sorted) that have no definition
// line (`f ID ...` in ZCM, `s ID ...` in ZSM) although the header declares `count` features.
void reportMissingFeatures(const std::vector<int>& missing, int count, const std::string& kind, char tag,
                           int headerLine, text::ErrorList& errors);

}  // namespace mf::modeltext
