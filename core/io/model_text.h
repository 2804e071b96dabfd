#pragma once
// What the ZCM and ZSM readers share (Appendix A) beyond core/util/text_reader.h: the reader's
// limits, the line skeleton of a model file (the header, then lines that each start with a
// feature id) and the collect-then-validate placement of indexed values (control points, knots)
// that may come in any order.

#include "core/nurbs/basis.h"
#include "core/util/result.h"
#include "core/util/text_reader.h"

#include <array>
#include <cstdint>
#include <functional>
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

// How a model format tells its lines apart; ZCM: {'h', "h NUM", "the number of curves", "ZCM",
// "curve model", 'f', "-=cu", "curve"}.
struct ModelFormat {
    char headerTag;
    const char* headerForm;     // as the errors quote it
    const char* headerMeaning;  // what its count is
    const char* name;           // "ZCM", "ZSM"
    const char* modelKind;      // "curve model", "surface model"
    char definitionTag;         // the line that defines a feature and gives its description
    std::string_view dataTags;  // the other lines' tags
    const char* featureKind;    // "curve", "surface"
};

// A feature's definition line, once given.
struct Definition {
    int line = 0;  // 0 until given
    std::string description;
};

// Reads a model file's lines. The comments before the header go to `comments` (later ones are
// ignored). The first other line must be the header, read by readHeader (its fields after the tag):
// the feature count, or nullopt when it reported an error (then nothing more is read). Every later
// line must carry the definition tag or a data tag and start with a feature id below the count;
// definitions[id] takes the definition lines (each once), readData(line, fields, id) the others.
// Returns the header, not given() when it is missing or wrong (reported).
text::Declared readModelLines(std::string_view text, const ModelFormat& format, text::ErrorList& errors,
                              std::vector<std::string>& comments, std::vector<Definition>& definitions,
                              const std::function<std::optional<int>(text::Fields&)>& readHeader,
                              const std::function<void(const text::TextLine&, text::Fields&, int id)>& readData);

// "curve 7", "surface 12".
std::string ownerName(const ModelFormat& format, int id);

// The weight of a control point as read, or nullopt (reported) unless it is > 0.
std::optional<double> positiveWeight(double weight, int line, const std::string& what, text::ErrorList& errors);

// A knot line's fields after the feature id: INDEX VALUE, the index below maxIndex.
void readKnot(const text::TextLine& line, text::Fields& fields, const std::string& what, int maxIndex,
              std::vector<Entry>& knots);

// The rows x cols values in row-major order, once every entry's index is inside the net, given
// once, and none is missing; otherwise nullopt with each problem reported (missing ones on
// `declaredLine`). Allocates only for entries that were read, never for a declared count alone.
std::optional<std::vector<std::array<double, 4>>> placeEntries(std::vector<Entry> entries, int rows, int cols,
                                                               int declaredLine, const EntryNames& names,
                                                               text::ErrorList& errors);

// One error on the header line for the features without a definition line (`f ID ...` in ZCM,
// `s ID ...` in ZSM) although the header declares them.
void reportMissingFeatures(const std::vector<Definition>& definitions, const ModelFormat& format,
                           const text::Declared& header, text::ErrorList& errors);

}  // namespace mf::modeltext
