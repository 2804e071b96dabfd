#include "core/detect/eyes.h"

#include "synthetic_face.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>

using namespace mf::detect;

TEST_CASE("the valley image (eq. 4.7) is bright on small dark features only", "[detect][eyes]") {
    cv::Mat grey(60, 60, CV_8U, cv::Scalar(200));
    cv::circle(grey, {20, 30}, 3, 50, cv::FILLED);            // eye-sized: inside the disk
    grey(cv::Rect(40, 0, 20, 60)).setTo(50);                  // a wide dark area
    const cv::Mat valley = valleyImage(grey, 5);
    CHECK(valley.at<uchar>(30, 20) == 150);
    CHECK(valley.at<uchar>(30, 50) == 0);
    CHECK(valley.at<uchar>(10, 10) == 0);
}

TEST_CASE("eccentricity: 0 for a disc, near 1 for a line", "[detect][eyes]") {
    cv::Mat disc = cv::Mat::zeros(40, 40, CV_8U), line = disc.clone();
    cv::circle(disc, {20, 20}, 10, 255, cv::FILLED);
    line(cv::Rect(5, 19, 30, 2)).setTo(255);
    CHECK(eccentricity(cv::moments(disc, true)) < 0.1);
    CHECK(eccentricity(cv::moments(line, true)) > 0.99);
}

TEST_CASE("findBlocks keeps the blocks within rule 2's areas and rule 3's eccentricity", "[detect][eyes]") {
    cv::Mat binary = cv::Mat::zeros(40, 60, CV_8U);
    cv::ellipse(binary, {10, 10}, {4, 3}, 0, 0, 360, 255, cv::FILLED);  // an eye-like blob, area about 40
    binary(cv::Rect(30, 5, 20, 1)).setTo(255);                          // a line: eccentricity near 1
    binary.at<uchar>(35, 55) = 255;                                     // a speck
    cv::ellipse(binary, {20, 30}, {10, 6}, 0, 0, 360, 255, cv::FILLED); // a large blob
    const auto blocks = findBlocks(binary, 10, 100, 0.97, {100, 200});
    REQUIRE(blocks.size() == 1);
    CHECK(cv::norm(blocks[0].centre - cv::Point2f(110, 210)) < 0.25);  // its centre, offset
    CHECK(blocks[0].area == cv::countNonZero(binary(cv::Rect(0, 0, 20, 20))));
    CHECK(findBlocks(binary, 10, 1000, 0.97).size() == 2);   // and the large blob
    CHECK(findBlocks(binary, 10, 1000, 1.0).size() == 3);    // and the line
    CHECK(findBlocks(binary, 0, 1000, 1.0).size() == 4);     // and the speck
}

TEST_CASE("PairRules: similar areas, rule 4's distance band and the tilt bound", "[detect][eyes]") {
    EyeConfig config;
    config.maxTiltDegrees = 30.0;
    const PairRules rules(config, 100.0);  // eye distances 25 to 50 px
    const EyeBlock left{{10, 50}, 40.0};
    CHECK(rules.accept(left, {{45, 50}, 40.0}));
    CHECK(rules.accept(left, {{45, 50}, 10.0}));        // a quarter of the area: still similar
    CHECK_FALSE(rules.accept(left, {{45, 50}, 9.0}));
    CHECK_FALSE(rules.accept(left, {{30, 50}, 40.0}));  // 20 px: too close
    CHECK_FALSE(rules.accept(left, {{65, 50}, 40.0}));  // 55 px: too far
    CHECK(rules.accept(left, {{40, 67}, 40.0}));        // 29.5 degrees
    CHECK_FALSE(rules.accept(left, {{40, 68}, 40.0}));  // 31 degrees
    CHECK_FALSE(rules.accept(left, {{10, 85}, 40.0}));  // vertical
}

TEST_CASE("patchCorrelation (eq. 4.9) of mirror-image eyes", "[detect][eyes]") {
    cv::Mat grey(40, 80, CV_8U, cv::Scalar(180));
    cv::ellipse(grey, {18, 20}, {8, 4}, 20, 0, 360, 40, cv::FILLED);
    cv::ellipse(grey, {62, 20}, {8, 4}, -20, 0, 360, 40, cv::FILLED);  // the mirror image
    CHECK(patchCorrelation(grey, {18, 20}, {62, 20}, 10, true) > 0.95);  // equal up to rasterisation
    CHECK(patchCorrelation(grey, {18, 20}, {62, 20}, 10, false) < 0.9);
    CHECK(patchCorrelation(cv::Mat(40, 80, CV_8U, cv::Scalar(9)), {18, 20}, {62, 20}, 10, true) == 0.0);
}

TEST_CASE("findEyePair finds the two eyes of a synthetic face", "[detect][eyes]") {
    const test::SyntheticFace face = test::makeSyntheticFace();
    const cv::Rect box(90, 80, 121, 161);  // the skin ellipse's box
    cv::Mat grey, mask = cv::Mat::zeros(box.size(), CV_8U);
    cv::cvtColor(face.image(box), grey, cv::COLOR_BGR2GRAY);
    cv::ellipse(mask, {60, 80}, {60, 80}, 0, 0, 360, 255, cv::FILLED);
    const auto eyes = findEyePair(grey, mask, EyeConfig{});
    REQUIRE(eyes);
    const cv::Point2f offset(box.tl());
    CHECK(cv::norm(eyes->left + offset - face.leftEye) < 2.5);
    CHECK(cv::norm(eyes->right + offset - face.rightEye) < 2.5);
    CHECK(eyes->similarity > 0.9);
}

TEST_CASE("findEyePair finds nothing in a blank candidate", "[detect][eyes]") {
    const cv::Mat grey(100, 80, CV_8U, cv::Scalar(160)), mask(100, 80, CV_8U, cv::Scalar(255));
    CHECK_FALSE(findEyePair(grey, mask, EyeConfig{}));
    CHECK_FALSE(findEyePair(cv::Mat(), cv::Mat(), EyeConfig{}));
}

TEST_CASE("findEyePairs finds the eyes of a face inside a skin region much wider than the face", "[detect][eyes]") {
    // The synthetic face's crop, padded left and right with skin: the candidate is 3x the face's
    // width, so rule 4 measured against the candidate width rejects the true pair.
    const test::SyntheticFace face = test::makeSyntheticFace();
    const cv::Rect box(90, 80, 121, 161);
    cv::Mat crop;
    cv::copyMakeBorder(face.image(box), crop, 0, 0, 121, 121, cv::BORDER_CONSTANT, test::kSkinBgr);
    cv::Mat grey, mask(crop.size(), CV_8U, cv::Scalar(255));
    cv::cvtColor(crop, grey, cv::COLOR_BGR2GRAY);
    mask(cv::Rect(121, 0, 121, 161)).setTo(0);  // the filled skin region: ellipse plus padding
    cv::ellipse(mask, {121 + 60, 80}, {60, 80}, 0, 0, 360, 255, cv::FILLED);
    const cv::Point2f offset(box.x - 121.0f, static_cast<float>(box.y));
    CHECK_FALSE(findEyePair(grey, mask, EyeConfig{}));
    const auto pairs = findEyePairs(grey, mask, EyeConfig{}, FaceBoxConfig{});
    REQUIRE_FALSE(pairs.empty());
    // The true pair is among the pairs found. (The two halves of the symmetric mouth pass too, with
    // a higher mirrored correlation: a known weakness of the search, README.)
    const bool eyesFound = std::any_of(pairs.begin(), pairs.end(), [&](const EyePair& p) {
        return cv::norm(p.left + offset - face.leftEye) < 2.5 && cv::norm(p.right + offset - face.rightEye) < 2.5;
    });
    CHECK(eyesFound);
    CHECK(findEyePairs(cv::Mat(100, 240, CV_8U, cv::Scalar(160)), mask(cv::Rect(0, 0, 240, 100)), EyeConfig{}, FaceBoxConfig{}).empty());
}
