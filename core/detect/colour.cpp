#include "core/detect/colour.h"

#include <opencv2/core.hpp>

#include <cstdlib>
#include <vector>

namespace mf::detect {

bool isColourImage(const cv::Mat& image) {
    if (image.empty() || image.type() != CV_8UC3) return false;
    // Mean channel difference below 1 grey level: a grey photo stored as RGB (JPEG noise aside).
    constexpr double kMinMeanDifference = 1.0;
    // The sum only grows, so the answer is known once it reaches the colour mean's total: a colour photo
    // gets there within its first rows, instead of summing every pixel.
    const double enough = kMinMeanDifference * 2.0 * static_cast<double>(image.total());
    long long difference = 0;
    for (int y = 0; y < image.rows && static_cast<double>(difference) < enough; ++y) {
        const cv::Vec3b* row = image.ptr<cv::Vec3b>(y);
        for (int x = 0; x < image.cols; ++x)
            difference += std::abs(row[x][0] - row[x][1]) + std::abs(row[x][1] - row[x][2]);
    }
    return static_cast<double>(difference) >= enough;
}

cv::Mat bgrToYCbCr(const cv::Mat& bgr) {
    // eq. 3.2 with the columns reordered for OpenCV's B, G, R channel order.
    const cv::Matx34f m(0.114f, 0.587f, 0.299f, 0.0f,
                        0.5f, -0.331f, -0.169f, 128.0f,
                        -0.081f, -0.419f, 0.5f, 128.0f);
    cv::Mat source, out;
    bgr.convertTo(source, CV_32FC3);
    cv::transform(source, out, m);
    return out;
}

cv::Mat yCbCrToBgr(const cv::Mat& ycbcr) {
    // eq. 3.3: [R G B] = M ([Y Cb Cr] - [0 128 128]); rows reordered to B, G, R.
    const cv::Matx34f m(1.0f, 1.765f, 0.0f, -1.765f * 128.0f,
                        1.0f, -0.343f, -0.711f, (0.343f + 0.711f) * 128.0f,
                        1.0f, 0.0f, 1.4f, -1.4f * 128.0f);
    cv::Mat out, bgr;
    cv::transform(ycbcr, out, m);
    out.convertTo(bgr, CV_8UC3);
    return bgr;
}

double luminanceRatio(const cv::Mat& ycbcr) {
    const cv::Scalar mean = cv::mean(ycbcr);
    const double chroma = 0.5 * (mean[1] + mean[2]);
    return chroma > 0.0 ? mean[0] / chroma : 1.0;
}

NormalisedImage normaliseLuminance(const cv::Mat& bgr, const LuminanceConfig& config) {
    NormalisedImage result;
    result.bgr = bgr;
    if (!config.enabled) return result;
    cv::Mat ycbcr = bgrToYCbCr(bgr);
    result.ratio = luminanceRatio(ycbcr);
    if (result.ratio >= config.ratioLow && result.ratio <= config.ratioHigh) return result;
    if (result.ratio <= 0.0) return result;  // a black image: nothing to rescale
    std::vector<cv::Mat> planes;
    cv::split(ycbcr, planes);
    planes[0] /= result.ratio;
    cv::merge(planes, ycbcr);
    result.bgr = yCbCrToBgr(ycbcr);
    result.adjusted = true;
    return result;
}

}  // namespace mf::detect
