#include "core/detect/haar_baseline.h"

#include <catch2/catch.hpp>

using namespace mf::detect;

TEST_CASE("the Haar baseline loads Debian's cascade and finds nothing in a flat image", "[detect][haar]") {
    auto haar = HaarDetector::load();
    REQUIRE(haar.ok());
    CHECK_THAT(haar->path(), Catch::EndsWith("haarcascade_frontalface_default.xml"));
    CHECK(haar->detect(cv::Mat(120, 160, CV_8UC3, cv::Scalar(90, 120, 150))).empty());
}

TEST_CASE("a missing cascade file is an error", "[detect][haar]") {
    const auto haar = HaarDetector::load("/nonexistent/cascade.xml");
    REQUIRE_FALSE(haar.ok());
    CHECK_THAT(haar.error().message, Catch::Contains("/nonexistent/cascade.xml"));
}
