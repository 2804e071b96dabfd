#include "core/detect/run_components.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdint>
#include <tuple>
#include <vector>

using namespace mf::detect;

namespace {

// Bands of smoothed noise: blobs, rings, blobs inside rings, diagonal necks, pixels on the border.
cv::Mat noiseBands(cv::RNG& rng, int t) {
    cv::Mat noise(40 + t % 45, 50 + t % 61, CV_8U);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(noise, noise, {0, 0}, 1.0 + 0.1 * (t % 10));
    cv::normalize(noise, noise, 0, 255, cv::NORM_MINMAX);
    return (noise > 110 + t % 40) & (noise < 170 + t % 30);
}

}  // namespace

TEST_CASE("RunComponents gives the components cv::connectedComponentsWithStats labels, in raster order",
          "[detect][runs]") {
    cv::RNG rng(4);
    int compared = 0;
    for (int t = 0; t < 120; ++t) {
        const cv::Mat binary = noiseBands(rng, t);
        for (const int connectivity : {4, 8}) {
            for (const bool ofSet : {true, false}) {
                const cv::Mat pixels = ofSet ? binary : binary == 0;
                cv::Mat labels, stats, centroids;
                const int count = cv::connectedComponentsWithStats(pixels, labels, stats, centroids, connectivity, CV_32S);
                RunComponents found;
                found.find(binary, connectivity, ofSet);
                REQUIRE(static_cast<int>(found.components().size()) == count - 1);
                std::vector<bool> matched(static_cast<size_t>(count), false);
                cv::Point previous(-1, -1);
                for (size_t i = 0; i < found.components().size(); ++i) {
                    const RunComponent& c = found.components()[i];
                    // The label of the component's first pixel (its first run's start) identifies it.
                    const PixelRun& first = found.runs()[static_cast<size_t>(c.firstRun)];
                    const int label = labels.at<int>(first.y, first.x0);
                    INFO("image " << t << ", connectivity " << connectivity << ", set " << ofSet << ", component " << i);
                    REQUIRE(label > 0);
                    CHECK_FALSE(matched[static_cast<size_t>(label)]);
                    matched[static_cast<size_t>(label)] = true;
                    CHECK(std::tie(first.y, first.x0) > std::tie(previous.y, previous.x));  // raster order
                    previous = {first.x0, first.y};
                    const cv::Rect box(stats.at<int>(label, cv::CC_STAT_LEFT), stats.at<int>(label, cv::CC_STAT_TOP),
                                       stats.at<int>(label, cv::CC_STAT_WIDTH), stats.at<int>(label, cv::CC_STAT_HEIGHT));
                    REQUIRE(c.box == box);
                    CHECK(c.area == stats.at<int>(label, cv::CC_STAT_AREA));
                    const cv::Mat own = labels(box) == label;
                    CHECK(cv::countNonZero(found.mask(static_cast<int>(i)) != own) == 0);
                    // Exact integer sums, so the moments equal cv::moments' to the last bit.
                    const cv::Moments a = c.moments(), b = cv::moments(own, true);
                    CHECK((a.m00 == b.m00 && a.m10 == b.m10 && a.m01 == b.m01 && a.m20 == b.m20 && a.m11 == b.m11 &&
                           a.m02 == b.m02 && a.mu20 == b.mu20 && a.mu11 == b.mu11 && a.mu02 == b.mu02));
                    ++compared;
                }
            }
        }
    }
    CHECK(compared > 5000);
}

TEST_CASE("RunComponents joins diagonal neighbours in 8-connectivity only", "[detect][runs]") {
    cv::Mat image = cv::Mat::zeros(12, 20, CV_8U);
    cv::rectangle(image, {1, 1, 6, 6}, 255, 1);                        // a square ring
    image.at<uchar>(3, 3) = 255;                                       // a pixel inside it: its own component
    const cv::Point diamond[] = {{12, 2}, {11, 3}, {13, 3}, {12, 4}};  // touching only diagonally
    for (const cv::Point& p : diamond) image.at<uchar>(p) = 255;
    cv::rectangle(image, {15, 5, 3, 4}, 255, cv::FILLED);  // a solid block
    RunComponents found;
    found.find(image, 8);
    REQUIRE(found.components().size() == 4);
    // Raster order of first pixels: the ring (row 1), the diamond (row 2), the dot (row 3), the block.
    std::vector<std::int64_t> areas;
    for (const RunComponent& c : found.components()) areas.push_back(c.area);
    CHECK(areas == std::vector<std::int64_t>{20, 4, 1, 12});
    found.find(image, 4);
    CHECK(found.components().size() == 7);  // the diamond's four pixels apart
}

TEST_CASE("RunComponents of an empty image, and of a full one", "[detect][runs]") {
    RunComponents found;
    found.find(cv::Mat::zeros(10, 12, CV_8U), 8);
    CHECK(found.components().empty());
    found.find(cv::Mat(9, 13, CV_8U, cv::Scalar(1)), 4);  // any non-zero value is set
    REQUIRE(found.components().size() == 1);
    CHECK(found.components()[0].area == 9 * 13);
    CHECK(found.components()[0].box == cv::Rect(0, 0, 13, 9));
}
