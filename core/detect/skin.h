#pragma once
// Skin colour segmentation (section 4.2): median smoothing, then the RGB model of Table 4.1 with
// R > G > B (eq. 4.3) and the YCbCr ranges of eq. 3.25, pixel by pixel (eq. 4.2).

#include "core/detect/config.h"

#include <opencv2/core.hpp>

namespace mf::detect {

// Table 4.1 (Pham-Ngoc 2007): the explicit RGB skin boundaries, band by band of R.
bool inRgbSkinTable(int r, int g, int b, const SkinConfig& config);

// Eq. 4.2: delta(P) = 1 when R > G > B (eq. 4.3), Table 4.1 and eq. 3.25 hold for the pixel.
bool isSkinPixel(int r, int g, int b, const SkinConfig& config);

// The binary skin mask (CV_8U, 255 = skin) of a luminance-normalised BGR image.
cv::Mat segmentSkin(const cv::Mat& bgr, const SkinConfig& config);

}  // namespace mf::detect
