#pragma once
// Writing 8-bit RGBA images as PNG (zlib-compressed, no filters beyond "Sub"), atomically.

#include "core/util/result.h"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mf {

// rgba holds width * height * 4 bytes, rows top to bottom.
std::vector<uint8_t> encodePng(int width, int height, std::span<const uint8_t> rgba);
Status writePng(const std::string& path, int width, int height, std::span<const uint8_t> rgba);

}  // namespace mf
