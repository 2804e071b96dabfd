#pragma once
// Number formatting for error messages: the shortest text that reads back to the same value.

#include <charconv>
#include <string>

namespace mf {

inline std::string formatNumber(double value) {
    char buffer[32];
    auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return ec == std::errc() ? std::string(buffer, end) : std::string("?");
}

}  // namespace mf
