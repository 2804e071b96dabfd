#include "core/detect/skin.h"

#include <catch2/catch.hpp>

using namespace mf::detect;

TEST_CASE("skin pixels follow Table 4.1, eq. 4.3 and eq. 3.25", "[detect][skin]") {
    const SkinConfig config;
    CHECK(isSkinPixel(200, 150, 120, config));   // light skin
    CHECK(isSkinPixel(140, 100, 80, config));    // darker skin
    CHECK_FALSE(isSkinPixel(40, 80, 200, config));   // blue
    CHECK_FALSE(isSkinPixel(128, 128, 128, config)); // grey: R > G > B fails
    CHECK_FALSE(isSkinPixel(60, 40, 30, config));    // too dark for the table (R < 70)
    CHECK_FALSE(isSkinPixel(250, 240, 10, config));  // yellow: G - B too large
}

TEST_CASE("Table 4.1's R 151-200 band: the document's [15, 20] against our [15, 30]", "[detect][skin]") {
    SkinConfig config;
    CHECK(inRgbSkinTable(180, 155, 130, config));  // R - G = 25
    config.band151FirstRGMax = 20;                  // the table as printed
    CHECK_FALSE(inRgbSkinTable(180, 155, 130, config));
    CHECK(inRgbSkinTable(180, 163, 150, config));  // R - G = 17 is inside either way
}

TEST_CASE("segmentSkin marks exactly the skin half of an image", "[detect][skin]") {
    cv::Mat image(20, 40, CV_8UC3, cv::Scalar(200, 80, 40));
    image(cv::Rect(0, 0, 20, 20)).setTo(cv::Scalar(120, 150, 200));
    const cv::Mat mask = segmentSkin(image, SkinConfig{});
    CHECK(cv::countNonZero(mask(cv::Rect(0, 0, 20, 20))) >= 19 * 19);  // the median may trim the edge
    CHECK(cv::countNonZero(mask(cv::Rect(20, 0, 20, 20))) == 0);
}

TEST_CASE("segmentSkin leaves its input untouched", "[detect][skin]") {
    cv::Mat image(20, 20, CV_8UC3, cv::Scalar(200, 80, 40));
    image.at<cv::Vec3b>(10, 10) = {120, 150, 200};
    const cv::Mat before = image.clone();
    (void)segmentSkin(image, SkinConfig{});
    CHECK(cv::norm(image, before, cv::NORM_INF) == 0.0);
}
