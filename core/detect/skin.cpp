#include "core/detect/skin.h"

#include "core/detect/colour.h"

#include <opencv2/imgproc.hpp>

namespace mf::detect {
namespace {

bool in(int v, int lo, int hi) { return v >= lo && v <= hi; }

}  // namespace

bool inRgbSkinTable(int r, int g, int b, const SkinConfig& config) {
    const int rg = r - g, gb = g - b, rb = r - b, rbg = r + b - 2 * g;
    if (in(r, 70, 85)) return in(rg, 30, 55) && in(gb, -5, 35) && in(b, 20, 255) && in(g, 30, 255);
    if (in(r, 86, 100)) return in(rg, 30, 60) && in(gb, -5, 40) && in(b, 30, 255) && in(g, 40, 255);
    if (in(r, 101, 150))
        return (in(rg, 0, 30) && in(gb, -10, 45) && in(rb, 15, 75) && in(rbg, -15, 285)) ||
               (in(rg, 31, 75) && in(gb, -5, 90) && in(rb, -255, 120) && in(rbg, -20, 285) && in(g, 50, 255));
    if (in(r, 151, 200))
        return (in(rg, 15, config.band151FirstRGMax) && in(gb, -5, 40) && in(rb, 20, 255) && in(rbg, -20, 285)) ||
               (in(rg, 31, 85) && in(gb, -15, 70) && in(rb, 20, 255) && in(rbg, 0, 285) && in(b, 40, 255));
    if (in(r, 201, 255))
        return (in(rg, 5, 25) && in(gb, 40, 70) && in(rbg, -30, 285)) ||
               (in(rg, 26, 100) && in(gb, 0, 70) && in(rbg, -15, 285));
    return false;  // R < 70: too dark for the model
}

bool isSkinPixel(int r, int g, int b, const SkinConfig& config) {
    if (!(r > g && g > b) || !inRgbSkinTable(r, g, b, config)) return false;  // eq. 4.3, Table 4.1
    const YCbCr c = rgbToYCbCr(r, g, b);                                          // eq. 3.25
    return c.y >= config.yMin && c.y <= config.yMax && c.cb >= config.cbMin && c.cb <= config.cbMax &&
           c.cr >= config.crMin && c.cr <= config.crMax;
}

cv::Mat segmentSkin(const cv::Mat& bgr, const SkinConfig& config) {
    cv::Mat smoothed;  // a new buffer: the caller's image must not be smoothed in place
    if (config.medianKernel > 1) cv::medianBlur(bgr, smoothed, config.medianKernel | 1);
    else smoothed = bgr;
    cv::Mat mask(bgr.size(), CV_8U);
    for (int y = 0; y < smoothed.rows; ++y) {
        const cv::Vec3b* in = smoothed.ptr<cv::Vec3b>(y);
        uchar* out = mask.ptr<uchar>(y);
        for (int x = 0; x < smoothed.cols; ++x)
            out[x] = isSkinPixel(in[x][2], in[x][1], in[x][0], config) ? 255 : 0;
    }
    return mask;
}

}  // namespace mf::detect
