#include "core/util/text_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace mf::text {

bool isName(std::string_view name) {
    if (name.empty() || name.size() > kMaxNameLength) return false;
    for (char c : name)
        if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.' ||
              c == '-'))
            return false;
    return true;
}

void ErrorList::add(int line, const std::string& message) {
    if (++total_ > kMaxReportedErrors) return;
    std::string where = fileName_ + ":";
    if (line > 0) where += std::to_string(line) + ":";
    messages_.push_back(where + " " + message);
}

Error ErrorList::error() const {
    std::string text;
    for (const std::string& m : messages_) {
        if (!text.empty()) text += '\n';
        text += m;
    }
    if (total_ > messages_.size())
        text += "\n" + fileName_ + ": " + std::to_string(total_ - messages_.size()) + " more errors not shown";
    return Error{text};
}

namespace {
constexpr std::string_view kBlanks = " \t\f\v";
}

std::optional<std::string_view> Fields::word(const std::string& what) {
    const size_t start = rest_.find_first_not_of(kBlanks);
    if (start == std::string_view::npos) {
        errors_.add(line_, "the line ends before " + what);
        return std::nullopt;
    }
    rest_.remove_prefix(start);
    const size_t end = std::min(rest_.find_first_of(kBlanks), rest_.size());
    const std::string_view w = rest_.substr(0, end);
    rest_.remove_prefix(end);
    return w;
}

std::optional<long long> Fields::wholeNumber(const std::string& what, std::string_view& text, bool& outOfRange) {
    const auto w = word(what);
    if (!w) return std::nullopt;
    text = *w;
    long long value = 0;
    auto [end, ec] = std::from_chars(w->data(), w->data() + w->size(), value);
    if (end != w->data() + w->size() || (ec != std::errc() && ec != std::errc::result_out_of_range)) {
        errors_.add(line_, what + " '" + std::string(*w) + "' is not an integer");
        return std::nullopt;
    }
    outOfRange = ec != std::errc();
    return value;
}

std::optional<int> Fields::integer(const std::string& what, int min, int max) {
    std::string_view text;
    bool outOfRange = false;
    const auto value = wholeNumber(what, text, outOfRange);
    if (!value) return std::nullopt;
    if (outOfRange || *value < min || *value > max) {
        errors_.add(line_,
                    what + " " + std::string(text) + " is outside " + std::to_string(min) + ".." + std::to_string(max));
        return std::nullopt;
    }
    return static_cast<int>(*value);
}

std::optional<int> Fields::count(const std::string& what, int max) {
    std::string_view text;
    bool outOfRange = false;
    const auto value = wholeNumber(what, text, outOfRange);
    if (!value) return std::nullopt;
    if (outOfRange || *value > max) {
        errors_.add(line_, what + " " + std::string(text) + " is over the reader's limit of " + std::to_string(max));
        return std::nullopt;
    }
    if (*value < 1) {
        errors_.add(line_, what + " is " + std::string(text) + ": it must be at least 1");
        return std::nullopt;
    }
    return static_cast<int>(*value);
}

std::optional<double> Fields::number(const std::string& what) {
    auto w = word(what);
    if (!w) return std::nullopt;
    std::string_view digits = *w;
    if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-') digits.remove_prefix(1);  // from_chars rejects '+'
    double value = 0;
    auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (end != digits.data() + digits.size() || (ec != std::errc() && ec != std::errc::result_out_of_range)) {
        errors_.add(line_, what + " '" + std::string(*w) + "' is not a number");
        return std::nullopt;
    }
    if (ec != std::errc() || !std::isfinite(value)) {
        errors_.add(line_, what + " '" + std::string(*w) + "' is not a finite number");
        return std::nullopt;
    }
    return value;
}

bool Fields::more() const {
    return rest_.find_first_not_of(kBlanks) != std::string_view::npos;
}

std::string Fields::rest() {
    const size_t start = rest_.find_first_not_of(kBlanks);
    if (start == std::string_view::npos) return {};
    const size_t end = rest_.find_last_not_of(kBlanks);
    std::string text(rest_.substr(start, end - start + 1));
    rest_ = {};
    return text;
}

bool Fields::finish() {
    if (!more()) return true;
    errors_.add(line_, "unexpected '" + rest() + "' at the end of the line");
    return false;
}

void declare(Declared& d, int value, int line, const std::string& what, ErrorList& errors) {
    if (d.given()) {
        errors.add(line, what + " is given twice (first on line " + std::to_string(d.line) + ")");
        return;
    }
    d = Declared{value, line};
}

std::string commentLines(const std::vector<std::string>& comments) {
    std::string text;
    for (const std::string& c : comments) text += "# " + c + "\n";
    return text;
}

}  // namespace mf::text
