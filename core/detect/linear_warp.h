#pragma once
// Bilinear affine resampling of a grey image, byte for byte what
// cv::warpAffine(src, dst, cv::Mat(toSource), size, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
// cv::BORDER_REPLICATE) gives in OpenCV 4.6 (its WarpAffineInvoker, warpAffineBlockline and
// remapBilinear with the fixed-point table, vector and scalar paths alike), computed in one pass.
// The detector warps small outputs (the eye check's 40 x 40 crops, some 2,700 per pass over
// faces-dev, and the face check's normalised face, about 55 x 55). OpenCV writes a map of positions
// and weights per 64 x 64 block and then remaps it, with about 1 us per call of fixed cost (blocks,
// buffers, parallel_for_); one pass here is about 1.8x faster at these sizes (README, Speed).

#include <opencv2/core.hpp>

namespace mf::detect {

// src CV_8UC1 (a view is fine), under 32767 pixels a side as cv::remap requires; toSource maps an
// output pixel (x, y) to its source position. dst becomes CV_8UC1 of `size` (src's size when size
// is empty, as cv::warpAffine), reusing its buffer when it already has them; dst may be src.
void warpLinear(const cv::Mat& src, cv::Mat& dst, const cv::Matx23d& toSource, cv::Size size);

}  // namespace mf::detect
