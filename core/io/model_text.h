#pragma once
// What the ZCM and ZSM readers share (Appendix A): the reader's limits, line scanning, field
// parsing, error collection, and the collect-then-validate placement of indexed values (control
// points, knots) that may come in any order.
//
// Lines: leading blanks are skipped; the first character is the line's tag and the rest its
// fields, separated by blanks; a trailing '\r' is dropped (files from Windows). Blank lines are
// skipped anywhere. A line whose tag is '#' is a comment; the comments before the header line are
// kept (the model's `comments`), later ones are ignored.

#include "core/nurbs/basis.h"
#include "core/util/result.h"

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
inline constexpr size_t kMaxReportedErrors = 100;

// Orders (degree + 1) the core evaluates: 2 .. kMaxOrder. The document uses 4 (cubic).
inline constexpr bool orderIsSupported(long long order) {
    return order >= 2 && order <= kMaxOrder;
}
std::string supportedOrders();  // "orders 2 to 8 (degree 1 to 7) are supported"

// Errors as "FILE:LINE: message", in the order found; past kMaxReportedErrors only counted.
class ErrorList {
public:
    explicit ErrorList(std::string fileName) : fileName_(std::move(fileName)) {}
    void add(int line, const std::string& message);  // line 0: the file as a whole
    bool empty() const { return total_ == 0; }
    Error error() const;  // every message, one per line

private:
    std::string fileName_;
    std::vector<std::string> messages_;
    size_t total_ = 0;
};

struct TextLine {
    int number = 0;
    char tag = 0;
    std::string_view fields;
};

// Calls onLine(TextLine) for each line with content and onComment(lineNumber, text) for each
// comment, text without its '#' and one following blank.
template <class OnLine, class OnComment>
void scanLines(std::string_view text, OnLine onLine, OnComment onComment) {
    int number = 0;
    while (!text.empty()) {
        ++number;
        const size_t end = text.find('\n');
        std::string_view line = text.substr(0, end);
        text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        const size_t start = line.find_first_not_of(" \t\f\v");
        if (start == std::string_view::npos) continue;
        line.remove_prefix(start);
        if (line[0] == '#') {
            line.remove_prefix(1);
            if (!line.empty() && line[0] == ' ') line.remove_prefix(1);
            onComment(number, line);
        } else {
            onLine(TextLine{number, line[0], line.substr(1)});
        }
    }
}

// The fields of one line, read left to right. Each reader reports a missing or malformed field on
// the line's ErrorList, naming it by `what`, and returns nullopt; the caller then drops the line.
class Fields {
public:
    Fields(const TextLine& line, ErrorList& errors) : rest_(line.fields), line_(line.number), errors_(errors) {}

    std::optional<int> integer(const std::string& what, int min, int max);
    std::optional<int> count(const std::string& what, int max);  // 1 .. max, max being a reader limit
    std::optional<double> number(const std::string& what);       // finite
    bool more() const;                                           // another field follows
    std::string rest();                                          // the remaining text, trimmed (a description)
    bool finish();                                               // reports unexpected extra fields

private:
    std::optional<std::string_view> word(const std::string& what);
    // The next field as an integer; `outOfRange` is set (and value meaningless) past long long.
    std::optional<long long> wholeNumber(const std::string& what, std::string_view& text, bool& outOfRange);

    std::string_view rest_;
    int line_;
    ErrorList& errors_;
};

// A count or setting given on its own line (`- 0 19`); line 0 until given.
struct Declared {
    int value = 0;
    int line = 0;
    bool given() const { return line > 0; }
};

// Records d, or reports that `what` was already given (each setting is given once).
void declare(Declared& d, int value, int line, const std::string& what, ErrorList& errors);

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
                                                               ErrorList& errors);

// One error on the header line for the feature ids in `missing` (sorted) that have no definition
// line (`f ID ...` in ZCM, `s ID ...` in ZSM) although the header declares `count` features.
void reportMissingFeatures(const std::vector<int>& missing, int count, const std::string& kind, char tag,
                           int headerLine, ErrorList& errors);

// Writing: "# text\n" for each comment, the form scanLines reads back unchanged.
std::string commentLines(const std::vector<std::string>& comments);

}  // namespace mf::modeltext
