#include "core/detect/area_resize.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

using namespace mf::detect;

TEST_CASE("resizeArea gives cv::resize's INTER_AREA bytes at the scan's pyramid scales", "[detect][resize]") {
    cv::Mat image(375, 500, CV_8U);
    cv::RNG rng(7);
    rng.fill(image, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(image, image, {0, 0}, 0.7);  // smooth and rough regions both
    AreaResizeBuffers buffers;
    int compared = 0;
    for (const cv::Size size : {cv::Size(500, 375), cv::Size(641, 479), cv::Size(333, 640)}) {
        cv::Mat source;
        cv::resize(image, source, size, 0, 0, cv::INTER_LINEAR);
        for (const double step : {1.4, 1.19})
            for (double face = 42.0; face <= std::min(size.width, size.height); face *= step) {
                const double scale = 40.0 / face;
                if (std::abs(1.0 / scale - std::round(1.0 / scale)) < 1e-12) continue;  // OpenCV's exact-mean path
                cv::Mat expected;
                cv::resize(source, expected, {}, scale, scale, cv::INTER_AREA);
                cv::Mat ours(expected.size(), CV_8U);
                resizeArea(source, ours, scale, buffers);
                INFO("size " << size << " scale " << scale);
                REQUIRE(cv::norm(ours, expected, cv::NORM_INF) == 0.0);
                ++compared;
            }
    }
    CHECK(compared > 40);
}

TEST_CASE("resizeArea gives cv::resize's INTER_AREA bytes for a colour photo reduced to the working size",
          "[detect][resize]") {
    cv::Mat photo(1200, 874, CV_8UC3);
    cv::RNG rng(11);
    rng.fill(photo, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(photo, photo, {0, 0}, 0.8);
    AreaResizeBuffers buffers;
    for (const cv::Size size : {cv::Size(874, 1200), cv::Size(1126, 661), cv::Size(1200, 1200), cv::Size(641, 500)}) {
        cv::Mat source;
        cv::resize(photo, source, size, 0, 0, cv::INTER_LINEAR);
        const double scale = 640.0 / std::max(size.width, size.height);
        cv::Mat expected;
        cv::resize(source, expected, {}, scale, scale, cv::INTER_AREA);
        cv::Mat ours(expected.size(), CV_8UC3);
        resizeArea(source, ours, scale, buffers);
        INFO("size " << size);
        REQUIRE(ours.size() == expected.size());
        CHECK(cv::norm(ours, expected, cv::NORM_INF) == 0.0);
    }
}

TEST_CASE("resizeAreaTo gives cv::resize's INTER_AREA bytes for any target size", "[detect][resize]") {
    cv::Mat image(320, 280, CV_8U);
    cv::RNG rng(3);
    rng.fill(image, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(image, image, {0, 0}, 0.7);
    AreaResizeBuffers buffers;
    int compared = 0;
    // Candidate crops resampled to the document's canonical width 100: reductions by whole and broken
    // factors, one axis reduced and the other enlarged, both enlarged.
    for (const cv::Size crop : {cv::Size(260, 300), cv::Size(200, 150), cv::Size(173, 211), cv::Size(101, 77),
                                cv::Size(100, 130), cv::Size(120, 40), cv::Size(60, 90), cv::Size(250, 201)})
        for (const cv::Size target : {cv::Size(100, 115), cv::Size(100, 40), cv::Size(50, 75), cv::Size(100, 130),
                                      cv::Size(87, 200), cv::Size(33, 19)}) {
            const cv::Mat source = image(cv::Rect({3, 5}, crop));  // a view, as the candidates' crops are
            cv::Mat expected, ours(target, CV_8U);
            cv::resize(source, expected, target, 0, 0, cv::INTER_AREA);
            resizeAreaTo(source, ours, buffers);
            INFO("crop " << crop << " target " << target);
            REQUIRE(cv::norm(ours, expected, cv::NORM_INF) == 0.0);
            ++compared;
        }
    CHECK(compared == 48);
}
