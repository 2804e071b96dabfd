#include "core/detect/colour.h"

#include <catch2/catch.hpp>

using namespace mf::detect;

TEST_CASE("rgbToYCbCr follows eq. 3.2", "[detect][colour]") {
    const YCbCr red = rgbToYCbCr(255, 0, 0);
    CHECK(red.y == Approx(0.299 * 255));
    CHECK(red.cb == Approx(-0.169 * 255 + 128));
    CHECK(red.cr == Approx(0.5 * 255 + 128));
    const YCbCr grey = rgbToYCbCr(100, 100, 100);
    CHECK(grey.y == Approx(100.0));
    CHECK(grey.cb == Approx(128.0).margin(1e-9));
    CHECK(grey.cr == Approx(128.0).margin(1e-9));
}

TEST_CASE("bgrToYCbCr matches the per-pixel conversion and yCbCrToBgr inverts it", "[detect][colour]") {
    cv::Mat bgr(1, 3, CV_8UC3);
    bgr.at<cv::Vec3b>(0, 0) = {120, 150, 200};
    bgr.at<cv::Vec3b>(0, 1) = {10, 200, 30};
    bgr.at<cv::Vec3b>(0, 2) = {250, 5, 90};
    const cv::Mat ycbcr = bgrToYCbCr(bgr);
    for (int x = 0; x < 3; ++x) {
        const cv::Vec3b p = bgr.at<cv::Vec3b>(0, x);
        const YCbCr expected = rgbToYCbCr(p[2], p[1], p[0]);
        const cv::Vec3f got = ycbcr.at<cv::Vec3f>(0, x);
        CHECK(got[0] == Approx(expected.y).margin(1e-3));
        CHECK(got[1] == Approx(expected.cb).margin(1e-3));
        CHECK(got[2] == Approx(expected.cr).margin(1e-3));
    }
    const cv::Mat back = yCbCrToBgr(ycbcr);
    for (int x = 0; x < 3; ++x)
        for (int c = 0; c < 3; ++c) CHECK(std::abs(back.at<cv::Vec3b>(0, x)[c] - bgr.at<cv::Vec3b>(0, x)[c]) <= 2);
}

TEST_CASE("isColourImage tells grey from colour", "[detect][colour]") {
    CHECK_FALSE(isColourImage(cv::Mat(20, 20, CV_8UC3, cv::Scalar(90, 90, 90))));
    CHECK_FALSE(isColourImage(cv::Mat(20, 20, CV_8UC1, cv::Scalar(90))));
    CHECK_FALSE(isColourImage(cv::Mat()));
    CHECK(isColourImage(cv::Mat(20, 20, CV_8UC3, cv::Scalar(120, 150, 200))));
}

TEST_CASE("eq. 4.1 rescales Y only outside [0.9, 1]", "[detect][colour]") {
    LuminanceConfig config;
    config.enabled = true;
    const cv::Mat dark(10, 10, CV_8UC3, cv::Scalar(40, 50, 70));  // Y ~ 55, ratio ~ 0.43
    const NormalisedImage fixed = normaliseLuminance(dark, config);
    CHECK(fixed.adjusted);
    CHECK(fixed.ratio < 0.9);
    CHECK(cv::mean(bgrToYCbCr(fixed.bgr))[0] == Approx(0.5 * (cv::mean(bgrToYCbCr(dark))[1] + cv::mean(bgrToYCbCr(dark))[2])).epsilon(0.03));

    const cv::Mat normal(10, 10, CV_8UC3, cv::Scalar(110, 120, 130));  // Y ~ 121, ratio ~ 0.95
    const NormalisedImage kept = normaliseLuminance(normal, config);
    CHECK_FALSE(kept.adjusted);
    CHECK(kept.ratio == Approx(luminanceRatio(bgrToYCbCr(normal))));
    CHECK(cv::norm(kept.bgr, normal, cv::NORM_INF) == 0.0);
}
