#include "core/io/landmarks.h"

#include "core/util/atomic_file.h"

#include <cctype>
#include <charconv>

namespace mf {

Result<std::vector<int>> parseLandmarks(std::string_view json, const std::string& fileName) {
    static constexpr std::string_view kKey = "\"landmarks_multi_pie68\"";
    size_t pos = json.find(kKey);
    if (pos == std::string_view::npos) return Error{fileName + ": no \"landmarks_multi_pie68\" array"};
    pos += kKey.size();
    auto skipBlanks = [&] {
        while (pos < json.size() && std::isspace(static_cast<unsigned char>(json[pos]))) ++pos;
    };
    skipBlanks();
    if (pos >= json.size() || json[pos] != ':') return Error{fileName + ": expected ':' after \"landmarks_multi_pie68\""};
    ++pos;
    skipBlanks();
    if (pos >= json.size() || json[pos] != '[') return Error{fileName + ": \"landmarks_multi_pie68\" is not an array"};
    ++pos;
    std::vector<int> landmarks;
    while (true) {
        skipBlanks();
        if (pos < json.size() && json[pos] == ']' && landmarks.empty()) break;
        int value = -1;
        auto [ptr, ec] = std::from_chars(json.data() + pos, json.data() + json.size(), value);
        if (ec != std::errc() || value < 0)
            return Error{fileName + ": landmark " + std::to_string(landmarks.size()) + " is not a non-negative integer vertex index"};
        if (landmarks.size() == static_cast<size_t>(kMultiPieLandmarkCount))
            return Error{fileName + ": more than " + std::to_string(kMultiPieLandmarkCount) + " landmarks"};
        landmarks.push_back(value);
        pos = static_cast<size_t>(ptr - json.data());
        skipBlanks();
        if (pos < json.size() && json[pos] == ',') {
            ++pos;
            continue;
        }
        if (pos < json.size() && json[pos] == ']') break;
        return Error{fileName + ": expected ',' or ']' after landmark " + std::to_string(landmarks.size() - 1)};
    }
    if (landmarks.size() != static_cast<size_t>(kMultiPieLandmarkCount))
        return Error{fileName + ": " + std::to_string(landmarks.size()) + " landmarks, expected " +
                     std::to_string(kMultiPieLandmarkCount)};
    return landmarks;
}

Result<std::vector<int>> readLandmarks(const std::string& path) {
    auto text = readTextFile(path);
    if (!text) return text.error();
    return parseLandmarks(*text, path);
}

}  // namespace mf
