#pragma once
// Loading photos for detection, with the checks that keep bad input from crashing or exhausting
// memory: missing, empty, undecodable, zero-size and over-large files are errors that say so.

#include "core/util/result.h"

#include <opencv2/core.hpp>

#include <optional>
#include <string>

namespace mf::detect {

// The largest image accepted, in pixels (50 megapixels, e.g. 8660 x 5773).
inline constexpr long long kMaxImagePixels = 50'000'000;

// The size recorded in a PNG or JPEG header, without decoding; nullopt for other formats or a
// header that cannot be read (the decoder then has the last word).
std::optional<cv::Size> headerImageSize(const std::string& bytes);

// Reads and decodes an image as 8-bit BGR. Greyscale files decode to three equal channels, which
// the detector reports (isColourImage).
Result<cv::Mat> loadImage(const std::string& path, long long maxPixels = kMaxImagePixels);

}  // namespace mf::detect
