#include "core/io/point_list.h"

#include "core/util/atomic_file.h"

#include <charconv>
#include <cmath>
#include <string_view>

namespace mf {
namespace {

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

}  // namespace

Result<std::vector<glm::dvec3>> parsePointList(const std::string& text, const std::string& fileName) {
    std::vector<glm::dvec3> points;
    size_t lineStart = 0;
    for (int lineNumber = 1; lineStart < text.size(); ++lineNumber) {
        size_t lineEnd = text.find('\n', lineStart);
        if (lineEnd == std::string::npos) lineEnd = text.size();
        std::string_view line(text.data() + lineStart, lineEnd - lineStart);
        lineStart = lineEnd + 1;
        if (size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);

        const std::string where = fileName + ":" + std::to_string(lineNumber) + ": ";
        double values[3];
        int count = 0;
        size_t i = 0;
        while (true) {
            while (i < line.size() && isSpace(line[i])) ++i;
            if (i == line.size()) break;
            size_t j = i;
            while (j < line.size() && !isSpace(line[j])) ++j;
            const std::string_view word = line.substr(i, j - i);
            if (count == 3) return Error{where + "more than 3 numbers (expected x y z)"};
            double value = 0;
            auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
            if (ec != std::errc() || ptr != word.data() + word.size())
                return Error{where + "'" + std::string(word) + "' is not a number"};
            if (!std::isfinite(value)) return Error{where + "'" + std::string(word) + "' is not finite"};
            values[count++] = value;
            i = j;
        }
        if (count == 0) continue;
        if (count != 3) return Error{where + "expected 3 numbers x y z, found " + std::to_string(count)};
        if (points.size() == kMaxPointListPoints)
            return Error{where + "more than " + std::to_string(kMaxPointListPoints) + " points"};
        points.emplace_back(values[0], values[1], values[2]);
    }
    return points;
}

Result<std::vector<glm::dvec3>> readPointList(const std::string& path) {
    auto text = readTextFile(path);
    if (!text) return text.error();
    return parsePointList(*text, path);
}

}  // namespace mf
