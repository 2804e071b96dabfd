#pragma once
// Line-oriented text readers (ZCM, ZSM, expression, preset, crease, shape and capture files): line
// scanning, field parsing and error collection with "FILE:LINE: rule" messages.
//
// Lines: leading blanks are skipped; the first character is the line's tag and the rest its
// fields, separated by blanks; a trailing '\r' is dropped (files from Windows). Blank lines are
// skipped anywhere. A line whose tag is '#' is a comment.

#include "core/util/result.h"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mf::text {

inline constexpr size_t kMaxReportedErrors = 100;

// Names of expression units, presets and shapes: 1 to kMaxNameLength of A-Z a-z 0-9 _ . -
inline constexpr size_t kMaxNameLength = 64;
inline constexpr const char* kNameRule = "must be 1 to 64 of A-Z a-z 0-9 _ . -";
bool isName(std::string_view name);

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

// Writing: "# text\n" for each comment, the form scanLines reads back unchanged.
std::string commentLines(const std::vector<std::string>& comments);

}  // namespace mf::text
