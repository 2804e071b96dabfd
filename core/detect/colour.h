#pragma once
// Colour conversions and the luminance normalisation of the chapter-4 detector.

#include "core/detect/config.h"

#include <opencv2/core.hpp>

namespace mf::detect {

struct YCbCr {
    double y, cb, cr;
};

// Full-range RGB -> YCbCr, eq. 3.2 (thesis section 3.1.1.1).
inline YCbCr rgbToYCbCr(double r, double g, double b) {
    return {0.299 * r + 0.587 * g + 0.114 * b,
            -0.169 * r - 0.331 * g + 0.5 * b + 128.0,
            0.5 * r - 0.419 * g - 0.081 * b + 128.0};
}

// Step 1 of Figure 4.1: whether the image carries colour. A 3-channel image whose channels are
// (almost) equal everywhere is a greyscale photo saved as colour and counts as greyscale.
bool isColourImage(const cv::Mat& image);

// BGR 8-bit -> YCbCr as 32-bit float planes (Y, Cb, Cr), eq. 3.2.
cv::Mat bgrToYCbCr(const cv::Mat& bgr);
// YCbCr float -> BGR 8-bit, eq. 3.3 (saturated).
cv::Mat yCbCrToBgr(const cv::Mat& ycbcr);

// The luminance ratio of eq. 4.1 over the whole image: mean Y / (0.5 (mean Cb + mean Cr)).
double luminanceRatio(const cv::Mat& ycbcr);

struct NormalisedImage {
    cv::Mat bgr;        // the luminance-normalised colour image
    double ratio = 1.0; // eq. 4.1's ratio before correction
    bool adjusted = false;
};

// Eq. 4.1: where the ratio lies outside [ratioLow, ratioHigh], Y is divided by the ratio.
NormalisedImage normaliseLuminance(const cv::Mat& bgr, const LuminanceConfig& config);

}  // namespace mf::detect
