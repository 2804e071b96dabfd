#include "core/detect/detector.h"

#include "synthetic_face.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

using namespace mf::detect;

TEST_CASE("a skin ellipse with two dark eyes is detected with its eyes", "[detect][detector]") {
    const test::SyntheticFace face = test::makeSyntheticFace();
    DetectDebug debug;
    const auto faces = detectFaces(face.image, DetectorConfig{}, &debug);
    REQUIRE(faces.ok());
    REQUIRE(faces->size() == 1);
    const Face& f = faces->front();
    CHECK(cv::norm(f.leftEye - face.leftEye) < 2.5);
    CHECK(cv::norm(f.rightEye - face.rightEye) < 2.5);
    CHECK(std::abs(f.tiltDegrees) < 2.0);
    CHECK((f.boundingBox() & cv::Rect2d(90, 80, 120, 160)).area() > 0.5 * f.boundingBox().area());
    CHECK(cv::countNonZero(debug.skin) > 0);
    CHECK(debug.eyes.size() == face.image.size());
}

TEST_CASE("a tilted synthetic face gives the tilt of its eye line", "[detect][detector]") {
    for (double degrees : {20.0, 30.0}) {
        INFO(degrees << " degrees");
        const test::SyntheticFace face = test::makeSyntheticFace(degrees);  // anticlockwise on screen
        const auto faces = detectFaces(face.image);
        REQUIRE(faces.ok());
        REQUIRE(faces->size() == 1);
        CHECK(faces->front().tiltDegrees == Approx(-degrees).margin(3.0));
        CHECK(cv::norm(faces->front().leftEye - face.leftEye) < 3.0);
    }
    // Beyond the bound (EyeConfig::maxTiltDegrees) the eye line is no upright face's.
    const test::SyntheticFace steep = test::makeSyntheticFace(45.0);
    const auto none = detectFaces(steep.image);
    REQUIRE(none.ok());
    CHECK(none->empty());
}

TEST_CASE("a skin-coloured bar is rejected by the aspect rule", "[detect][detector]") {
    cv::Mat image(300, 400, CV_8UC3, test::kBackgroundBgr);
    cv::rectangle(image, cv::Rect(20, 120, 360, 60), test::kSkinBgr, cv::FILLED);
    for (int x : {150, 200}) cv::ellipse(image, {x, 140}, {9, 5}, 0, 0, 360, {40, 40, 60}, cv::FILLED);
    DetectorConfig documentOnly;  // eq. 4.6 belongs to the document's candidate search
    documentOnly.scan.enabled = false;
    const auto faces = detectFaces(image, documentOnly);
    REQUIRE(faces.ok());
    CHECK(faces->empty());
}

TEST_CASE("greyscale and empty images are errors, not empty results", "[detect][detector]") {
    const test::SyntheticFace face = test::makeSyntheticFace();
    cv::Mat grey, grey3;
    cv::cvtColor(face.image, grey, cv::COLOR_BGR2GRAY);
    cv::cvtColor(grey, grey3, cv::COLOR_GRAY2BGR);
    const auto fromGrey3 = detectFaces(grey3);
    REQUIRE_FALSE(fromGrey3.ok());
    CHECK_THAT(fromGrey3.error().message, Catch::Contains("greyscale"));
    CHECK_FALSE(detectFaces(grey).ok());
    const auto empty = detectFaces(cv::Mat());
    REQUIRE_FALSE(empty.ok());
    CHECK_THAT(empty.error().message, Catch::Contains("empty"));
}

TEST_CASE("drawFaces draws on a copy", "[detect][detector]") {
    const test::SyntheticFace face = test::makeSyntheticFace();
    const auto faces = detectFaces(face.image);
    REQUIRE(faces.ok());
    const cv::Mat drawn = drawFaces(face.image, *faces);
    CHECK(drawn.size() == face.image.size());
    CHECK(cv::norm(drawn, face.image, cv::NORM_L1) > 0.0);
}

TEST_CASE("the eye-pair scan finds a face merged with skin-coloured background", "[detect][detector]") {
    // The synthetic face with a skin-coloured wall beside it: one skin region twice as wide as the
    // face, which the document's single hypothesis (the candidate is the face) misses.
    test::SyntheticFace face = test::makeSyntheticFace();
    face.image(cv::Rect(150, 60, 150, 200)).setTo(test::kSkinBgr);
    cv::ellipse(face.image, {150, 160}, {60, 80}, 0, 0, 360, test::kSkinBgr, cv::FILLED);
    for (cv::Point2f eye : {face.leftEye, face.rightEye})
        cv::ellipse(face.image, cv::Point(eye), {9, 5}, 0, 0, 360, {40, 40, 60}, cv::FILLED);
    cv::ellipse(face.image, {150, 200}, {18, 5}, 0, 0, 360, {60, 60, 140}, cv::FILLED);
    DetectorConfig documentOnly;
    documentOnly.scan.enabled = false;
    const auto withoutScan = detectFaces(face.image, documentOnly);
    REQUIRE(withoutScan.ok());
    CHECK(withoutScan->empty());
    // This test is about the scan's geometry, so the learned checks are off here.
    DetectorConfig scanOnly;
    scanOnly.eyeCheck.enabled = false;
    const auto faces = detectFaces(face.image, scanOnly);
    REQUIRE(faces.ok());
    REQUIRE(faces->size() == 1);
    CHECK(cv::norm(faces->front().leftEye - face.leftEye) < 3.0);
    CHECK(cv::norm(faces->front().rightEye - face.rightEye) < 3.0);
    // Drawn blobs are no eyes to the learned eye check (EyeCheckConfig), which vetoes them, but
    // Haar's frontal-face cascade takes the drawing for a face: the face-cascade route accepts it.
    DetectorConfig eyeCheckOnly;
    eyeCheckOnly.faceCascade.minWindows = 0;
    const auto vetoed = detectFaces(face.image, eyeCheckOnly);
    REQUIRE(vetoed.ok());
    CHECK(vetoed->empty());
    const auto checked = detectFaces(face.image);
    REQUIRE(checked.ok());
    REQUIRE(checked->size() == 1);
    CHECK(cv::norm(checked->front().leftEye - face.leftEye) < 3.0);
    CHECK(cv::norm(checked->front().rightEye - face.rightEye) < 3.0);
    CHECK(checked->front().eyeSupport == 0);
}
