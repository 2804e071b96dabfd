#include "core/detect/area_resize.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

using namespace mf::detect;

namespace {

// Half a level for the rounding, plus float error and the slivers of source pixels under 1/1000 of a
// pixel that the weights leave out at a cell's ends.
constexpr double kAreaTolerance = 0.75;

// The area average in double: each target pixel is the mean of the source over its cell of cellX x
// cellY source pixels (the last cells cut at the source's edge), each source pixel weighted by the
// part of it the cell covers.
cv::Mat exactAreaMean(const cv::Mat& src, cv::Size size, double cellX, double cellY) {
    const auto cover = [](int s, double from, double to) { return std::max(0.0, std::min(to, s + 1.0) - std::max(from, double(s))); };
    cv::Mat out(size, CV_64FC(src.channels()));
    for (int ty = 0; ty < size.height; ++ty)
        for (int tx = 0; tx < size.width; ++tx) {
            const double x0 = tx * cellX, x1 = std::min((tx + 1) * cellX, double(src.cols));
            const double y0 = ty * cellY, y1 = std::min((ty + 1) * cellY, double(src.rows));
            for (int c = 0; c < src.channels(); ++c) {
                double sum = 0.0, weight = 0.0;
                for (int sy = static_cast<int>(y0); sy < y1; ++sy)
                    for (int sx = static_cast<int>(x0); sx < x1; ++sx) {
                        const double w = cover(sx, x0, x1) * cover(sy, y0, y1);
                        sum += w * src.ptr<uchar>(sy)[sx * src.channels() + c];
                        weight += w;
                    }
                out.ptr<double>(ty)[tx * src.channels() + c] = sum / weight;
            }
        }
    return out;
}

// The largest difference between the 8-bit image and the exact means.
double farthest(const cv::Mat& ours, const cv::Mat& exact) {
    cv::Mat asDouble;
    ours.convertTo(asDouble, CV_64F);
    return cv::norm(asDouble, exact, cv::NORM_INF);
}

cv::Mat smoothNoise(cv::Size size, int type, int seed) {
    cv::Mat image(size, type);
    cv::RNG rng(seed);
    rng.fill(image, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(image, image, {0, 0}, 0.7);  // smooth and rough regions both
    return image;
}

}  // namespace

TEST_CASE("resizeArea averages each target cell at the scan's pyramid scales", "[detect][resize]") {
    const cv::Mat image = smoothNoise({500, 375}, CV_8U, 7);
    AreaResizeBuffers buffers;
    int compared = 0;
    for (const cv::Size size : {cv::Size(500, 375), cv::Size(333, 640)}) {
        cv::Mat source;
        cv::resize(image, source, size, 0, 0, cv::INTER_LINEAR);
        for (double face = 42.0; face <= std::min(size.width, size.height); face *= 1.19 * 1.19) {
            const double scale = 40.0 / face;
            cv::Mat ours(cvRound(size.height * scale), cvRound(size.width * scale), CV_8U);
            resizeArea(source, ours, scale, buffers);
            INFO("size " << size << " scale " << scale);
            // cv::resize's INTER_AREA is the same average: at most a level apart after rounding.
            CHECK(farthest(ours, exactAreaMean(source, ours.size(), 1.0 / scale, 1.0 / scale)) <= kAreaTolerance);
            cv::Mat theirs;
            cv::resize(source, theirs, {}, scale, scale, cv::INTER_AREA);
            CHECK(cv::norm(ours, theirs, cv::NORM_INF) <= 1.0);
            ++compared;
        }
    }
    CHECK(compared > 10);
}

TEST_CASE("resizeArea averages each channel of a colour photo reduced to the working size", "[detect][resize]") {
    const cv::Mat photo = smoothNoise({874, 1200}, CV_8UC3, 11);
    AreaResizeBuffers buffers;
    for (const cv::Size size : {cv::Size(874, 1200), cv::Size(1126, 661)}) {
        cv::Mat source;
        cv::resize(photo, source, size, 0, 0, cv::INTER_LINEAR);
        const double scale = 640.0 / std::max(size.width, size.height);
        cv::Mat ours(cvRound(size.height * scale), cvRound(size.width * scale), CV_8UC3);
        resizeArea(source, ours, scale, buffers);
        INFO("size " << size);
        CHECK(farthest(ours, exactAreaMean(source, ours.size(), 1.0 / scale, 1.0 / scale)) <= kAreaTolerance);
    }
}

TEST_CASE("resizeAreaTo averages each target cell for any target size", "[detect][resize]") {
    const cv::Mat image = smoothNoise({280, 320}, CV_8U, 3);
    AreaResizeBuffers buffers;
    // Candidate crops resampled to the document's canonical width 100: reductions by whole and broken
    // factors, one axis reduced and the other enlarged (then cv::resize's own INTER_AREA), both enlarged.
    for (const cv::Size crop : {cv::Size(260, 300), cv::Size(200, 150), cv::Size(173, 211), cv::Size(120, 40)})
        for (const cv::Size target : {cv::Size(100, 115), cv::Size(100, 40), cv::Size(50, 75), cv::Size(87, 200)}) {
            const cv::Mat source = image(cv::Rect({3, 5}, crop));  // a view, as the candidates' crops are
            cv::Mat ours(target, CV_8U), theirs;
            resizeAreaTo(source, ours, buffers);
            cv::resize(source, theirs, target, 0, 0, cv::INTER_AREA);
            INFO("crop " << crop << " target " << target);
            CHECK(cv::norm(ours, theirs, cv::NORM_INF) <= 1.0);
            if (target.width <= crop.width && target.height <= crop.height)
                CHECK(farthest(ours, exactAreaMean(source, target, double(crop.width) / target.width,
                                                   double(crop.height) / target.height)) <= kAreaTolerance);
        }
}
