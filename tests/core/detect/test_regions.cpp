#include "core/detect/regions.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

using namespace mf::detect;

TEST_CASE("eq. 4.4's threshold adapts to the image size", "[detect][regions]") {
    RegionConfig config;
    CHECK(areaThreshold({100, 100}, config) == config.minAreaPixels);
    CHECK(areaThreshold({2000, 1000}, config) == Approx(config.minAreaFraction * 2e6));
}

TEST_CASE("eq. 4.5 separates two blobs joined by a thin bridge", "[detect][regions]") {
    cv::Mat mask = cv::Mat::zeros(40, 100, CV_8U);
    mask(cv::Rect(0, 0, 40, 40)).setTo(255);
    mask(cv::Rect(60, 0, 40, 40)).setTo(255);
    mask(cv::Rect(40, 18, 20, 3)).setTo(255);  // the bridge: 3 of 40 rows
    cv::Mat labels;
    CHECK(cv::connectedComponents(mask, labels) == 2);  // background + one region
    CHECK(cv::connectedComponents(separateByProjection(mask, 0.15), labels) == 3);
}

TEST_CASE("fillHoles fills eye-sized holes but not large enclosed background", "[detect][regions]") {
    cv::Mat mask = cv::Mat::zeros(100, 100, CV_8U);
    mask(cv::Rect(0, 0, 100, 100)).setTo(255);
    mask(cv::Rect(20, 20, 6, 6)).setTo(0);    // 0.4 % of the box: filled
    mask(cv::Rect(50, 50, 40, 40)).setTo(0);  // 16 %: kept
    const cv::Mat filled = fillHoles(mask, 0.08);
    CHECK(cv::countNonZero(filled(cv::Rect(20, 20, 6, 6))) == 36);
    CHECK(cv::countNonZero(filled(cv::Rect(55, 55, 30, 30))) == 0);
}

TEST_CASE("eq. 4.6 rejects elongated regions", "[detect][regions]") {
    CHECK(passesAspectRule({60, 80}, 2.5));
    CHECK_FALSE(passesAspectRule({200, 40}, 2.5));
    CHECK_FALSE(passesAspectRule({40, 100}, 2.5));  // exactly 2.5 is not < 2.5
    CHECK_FALSE(passesAspectRule({0, 10}, 2.5));
}

TEST_CASE("findCandidates keeps the face-shaped region and drops noise and a bar", "[detect][regions]") {
    cv::Mat skin = cv::Mat::zeros(300, 400, CV_8U);
    cv::ellipse(skin, {100, 150}, {50, 70}, 0, 0, 360, 255, cv::FILLED);
    cv::rectangle(skin, cv::Rect(200, 130, 180, 40), 255, cv::FILLED);  // an arm: aspect 4.5
    cv::rectangle(skin, cv::Rect(10, 10, 5, 5), 255, cv::FILLED);       // noise below eq. 4.4's t
    CandidateDebug debug;
    const std::vector<Candidate> candidates = findCandidates(skin, RegionConfig{}, &debug);
    REQUIRE(candidates.size() == 1);
    CHECK((candidates[0].box & cv::Rect(50, 80, 101, 141)).area() >= 0.9 * candidates[0].box.area());
    CHECK(cv::countNonZero(debug.noiseReduced(cv::Rect(10, 10, 5, 5))) == 0);
}
