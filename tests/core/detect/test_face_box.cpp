#include "core/detect/face_box.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace mf::detect;

TEST_CASE("an upright eye pair gives an axis-aligned box (eq. 4.12 with theta = 0)", "[detect][facebox]") {
    FaceBoxConfig config{0.5, 0.5, 0.5, 1.5};
    const Face face = faceFromEyes({100, 100}, {140, 100}, config, 0.8);
    CHECK(face.tiltDegrees == Approx(0.0).margin(1e-9));
    CHECK(face.corners[0].x == Approx(80));   // A: x1 - d1
    CHECK(face.corners[0].y == Approx(80));   // d3 above the eyes
    CHECK(face.corners[2].x == Approx(160));  // D: x2 + d2
    CHECK(face.corners[2].y == Approx(160));  // d4 below
    const cv::Rect2d box = face.boundingBox();
    CHECK(box.x == Approx(80));
    CHECK(box.width == Approx(80));
    CHECK(box.height == Approx(80));
    CHECK(face.score == 0.8);
}

TEST_CASE("a tilted eye pair tilts the box with it (eqs. 4.10-4.12)", "[detect][facebox]") {
    const double theta = 25.0 * std::numbers::pi / 180.0;
    const cv::Point2f p1(200, 200), p2(200 + 50 * std::cos(theta), 200 + 50 * std::sin(theta));
    CHECK(tiltDegrees(p1, p2) == Approx(25.0));
    FaceBoxConfig config;
    const Face face = faceFromEyes(p1, p2, config, 1.0);
    CHECK(face.tiltDegrees == Approx(25.0));
    // Edge AB is parallel to the eye line, AC perpendicular; the sides have the configured lengths.
    const cv::Point2f ab = face.corners[1] - face.corners[0], ac = face.corners[3] - face.corners[0];
    CHECK(std::atan2(ab.y, ab.x) * 180.0 / std::numbers::pi == Approx(25.0));
    CHECK(ab.dot(ac) == Approx(0.0).margin(1e-2));
    CHECK(cv::norm(ab) == Approx(50.0 * (1.0 + config.left + config.right)).epsilon(1e-5));
    CHECK(cv::norm(ac) == Approx(50.0 * (config.above + config.below)).epsilon(1e-5));
    // The forehead side (A) lies above the eye line (image y points down).
    CHECK(face.corners[0].y < p1.y);
}
