#include "core/detect/eye_scan.h"

#include "core/detect/eyes.h"
#include "synthetic_face.h"
#include "tests/support/scratch_dir.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <fstream>
#include <string>

using namespace mf::detect;

TEST_CASE("closeWithDisk equals the closing with the document's disk", "[detect][scan]") {
    cv::Mat image(64, 80, CV_8U);
    cv::randu(image, 0, 256);
    for (int radius : {1, 2, 3, 5, 7}) {
        cv::Mat reference;
        cv::morphologyEx(image, reference, cv::MORPH_CLOSE, disk(radius));
        CHECK(cv::norm(closeWithDisk(image, radius), reference, cv::NORM_INF) == 0.0);
    }
}

TEST_CASE("closeWithDisk into views of larger buffers equals the allocating closing", "[detect][scan]") {
    cv::Mat image(40, 50, CV_8U);
    cv::randu(image, 0, 256);
    cv::Mat big[2];
    for (cv::Mat& b : big) b = cv::Mat(64, 80, CV_8U, cv::Scalar(7));
    const cv::Rect view(0, 0, image.cols, image.rows);
    for (int radius : {0, 1, 2, 5}) {
        cv::Mat closed = big[0](view), scratch = big[1](view);
        closeWithDisk(image, radius, closed, scratch);
        CHECK(closed.data == big[0].data);  // written in place, not reallocated
        CHECK(cv::norm(closed, closeWithDisk(image, radius), cv::NORM_INF) == 0.0);
    }
}

namespace {

// A dim face: eyes only 14 % darker than the skin (grey 129 on 150), the mouth 17 % (125), so that
// the 18 % rule (ScanConfig::relativeValley) finds no block at all.
cv::Mat dimFace(cv::Mat& skin) {
    cv::Mat grey(300, 300, CV_8U, cv::Scalar(100));
    skin = cv::Mat::zeros(grey.size(), CV_8U);
    cv::ellipse(grey, {150, 160}, {60, 80}, 0, 0, 360, 150, cv::FILLED);
    cv::ellipse(skin, {150, 160}, {60, 80}, 0, 0, 360, 255, cv::FILLED);
    for (int x : {125, 175}) cv::ellipse(grey, {x, 140}, {10, 8}, 0, 0, 360, 129, cv::FILLED);
    cv::ellipse(grey, {150, 200}, {18, 5}, 0, 0, 360, 125, cv::FILLED);
    return grey;
}

// Eyes (grey 60) under brows that touch them and are 23 % darker than the skin (116 on 150): at the 18 %
// rule each eye and its brow are one block, centred 3-6 px above the eye; at 25 % the brow drops out.
cv::Mat browFace(cv::Mat& skin) {
    cv::Mat grey(300, 300, CV_8U, cv::Scalar(100));
    skin = cv::Mat::zeros(grey.size(), CV_8U);
    cv::ellipse(grey, {150, 160}, {60, 80}, 0, 0, 360, 150, cv::FILLED);
    cv::ellipse(skin, {150, 160}, {60, 80}, 0, 0, 360, 255, cv::FILLED);
    for (int x : {125, 175}) {
        cv::ellipse(grey, {x, 128}, {16, 5}, 0, 0, 360, 116, cv::FILLED);
        cv::ellipse(grey, {x, 140}, {10, 7}, 0, 0, 360, 60, cv::FILLED);
    }
    cv::ellipse(grey, {150, 200}, {18, 5}, 0, 0, 360, 110, cv::FILLED);
    return grey;
}

// The synthetic face's grey image and its skin mask: the drawn ellipse.
void greyAndSkin(const test::SyntheticFace& face, cv::Mat& grey, cv::Mat& skin) {
    cv::cvtColor(face.image, grey, cv::COLOR_BGR2GRAY);
    skin = cv::Mat::zeros(face.image.size(), CV_8U);
    cv::ellipse(skin, {150, 160}, {60, 80}, 0, 0, 360, 255, cv::FILLED);
}

bool onTheEyes(const Face& f, cv::Point2f left, cv::Point2f right) {
    return cv::norm(f.leftEye - left) < 3.0 && cv::norm(f.rightEye - right) < 3.0;
}

}  // namespace

TEST_CASE("scanFaces: the strict binarisation separates eyes from their brows, and its pairs need both eyes confirmed",
          "[detect][scan]") {
    cv::Mat skin;
    const cv::Mat grey = browFace(skin);
    const cv::Point2f left(125, 140), right(175, 140);
    const auto classifier = threadCascade({}, kEyeCascade);
    REQUIRE(classifier.ok());
    DetectorConfig config;
    config.scan.localValley = 0.0;  // the relative rules alone (the local rule also separates these brows)
    const auto testedOnTheEyes = [&](const ScanDebug& debug) {
        std::vector<size_t> found;
        for (size_t i = 0; i < debug.tested.size(); ++i)
            if (onTheEyes(debug.tested[i], left, right)) found.push_back(i);
        return found;
    };
    config.scan.strictRelativeValley = 0.0;
    ScanDebug without;
    scanFaces(grey, skin, config, &without, {*classifier});
    CHECK(testedOnTheEyes(without).empty());

    config.scan.strictRelativeValley = DetectorConfig{}.scan.strictRelativeValley;
    ScanDebug noClassifier;
    scanFaces(grey, skin, config, &noClassifier);  // the strict blocks need the eye check: not searched
    CHECK(testedOnTheEyes(noClassifier).empty());

    ScanDebug with;
    const std::vector<Face> faces = scanFaces(grey, skin, config, &with, {*classifier});
    const std::vector<size_t> found = testedOnTheEyes(with);
    REQUIRE_FALSE(found.empty());
    // The pair passes the face check, but drawn blobs are no eyes to the cascade: rejected.
    for (size_t i : found) CHECK(acceptFace(with.evidence[i], config.scan));
    for (const Face& f : faces) CHECK_FALSE(onTheEyes(f, left, right));
}

TEST_CASE("scanFaces: the local valley rule finds the eyes of a dim face that the 18 % rule misses", "[detect][scan]") {
    cv::Mat skin;
    const cv::Mat grey = dimFace(skin);
    DetectorConfig config;
    config.scan.localValley = 0.0;
    CHECK(scanFaces(grey, skin, config).empty());
    config.scan.localValley = DetectorConfig{}.scan.localValley;
    const std::vector<Face> faces = scanFaces(grey, skin, config);
    REQUIRE(faces.size() == 1);
    // Within 8 % of the 50 px eye distance: the level that finds it puts the left block's centre 3.3 px
    // off.
    CHECK(cv::norm(faces[0].leftEye - cv::Point2f(125, 140)) < 4.0);
    CHECK(cv::norm(faces[0].rightEye - cv::Point2f(175, 140)) < 4.0);
}

TEST_CASE("scanFaces finds the synthetic face at several sizes", "[detect][scan]") {
    const test::SyntheticFace face = test::makeSyntheticFace();
    for (double scale : {0.5, 1.0, 2.0}) {
        cv::Mat bgr, grey, skin(face.image.size(), CV_8U, cv::Scalar(0));
        cv::ellipse(skin, {150, 160}, {60, 80}, 0, 0, 360, 255, cv::FILLED);
        cv::resize(face.image, bgr, {}, scale, scale, cv::INTER_AREA);
        cv::resize(skin, skin, bgr.size(), 0, 0, cv::INTER_NEAREST);
        cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
        ScanDebug debug;
        const std::vector<Face> faces = scanFaces(grey, skin, DetectorConfig{}, &debug);
        INFO("scale " << scale);
        REQUIRE_FALSE(faces.empty());
        CHECK(debug.tested.size() == debug.evidence.size());
        const Face& best = *std::max_element(faces.begin(), faces.end(),
                                             [](const Face& a, const Face& b) { return a.score < b.score; });
        const float s = static_cast<float>(scale);
        CHECK(cv::norm(best.leftEye - face.leftEye * s) < 3.0 * scale);
        CHECK(cv::norm(best.rightEye - face.rightEye * s) < 3.0 * scale);
    }
}

TEST_CASE("scanFaces finds nothing without skin", "[detect][scan]") {
    const test::SyntheticFace face = test::makeSyntheticFace();
    cv::Mat grey;
    cv::cvtColor(face.image, grey, cv::COLOR_BGR2GRAY);
    CHECK(scanFaces(grey, cv::Mat::zeros(grey.size(), CV_8U), DetectorConfig{}).empty());
}

TEST_CASE("scanFaces measures the eye support of accepted pairs when it has the eye classifier", "[detect][scan]") {
    const test::SyntheticFace face = test::makeSyntheticFace();
    cv::Mat grey, skin;
    greyAndSkin(face, grey, skin);
    DetectorConfig config;
    const std::vector<Face> unchecked = scanFaces(grey, skin, config);
    REQUIRE_FALSE(unchecked.empty());
    for (const Face& f : unchecked) CHECK(f.eyeSupport == -1);  // no classifier: not measured
    const auto classifier = threadCascade(config.eyeCheck.cascadePath, kEyeCascade);
    REQUIRE(classifier.ok());
    config.eyeCheck.vetoWindows = 0;  // drawn blobs are no eyes to the cascade: keep the pairs to measure them
    const std::vector<Face> checked = scanFaces(grey, skin, config, nullptr, {*classifier});
    REQUIRE(checked.size() == unchecked.size());
    for (const Face& f : checked) {
        CHECK(f.eyeSupport >= 0);
        CHECK(f.eyeSupport <= config.eyeCheck.supportWindows);
    }
}

namespace {

// A stump cascade in OpenCV's format that accepts every window that is not flat (`accept`) or none:
// one stage, one stump whose leaves both exceed the stage threshold or both fall short of it.
void writeCascade(const std::string& path, bool accept = true) {
    const std::string leaf = accept ? "1." : "-1.";
    std::ofstream(path) << R"(<?xml version="1.0"?>
<opencv_storage><cascade>
  <stageType>BOOST</stageType><featureType>HAAR</featureType><height>20</height><width>20</width>
  <stages><_><maxWeakCount>1</maxWeakCount><stageThreshold>0.</stageThreshold><weakClassifiers>
    <_><internalNodes>0 -1 0 0.</internalNodes><leafValues>)" << leaf << " " << leaf << R"(</leafValues></_></weakClassifiers></_></stages>
  <features><_><rects><_>0 0 20 20 -1.</_><_>0 0 10 20 2.</_></rects><tilted>0</tilted></_></features>
</cascade></opencv_storage>
)";
}

}  // namespace

TEST_CASE("scanFaces: the face-cascade route accepts pairs the checks reject, with some cheek skin and near contrasts",
          "[detect][scan]") {
    const test::SyntheticFace face = test::makeSyntheticFace();
    cv::Mat grey, skin;
    greyAndSkin(face, grey, skin);
    // Every third column of the face is skin: a third of its cheeks and bridge, short of the face check's 0.6.
    cv::Mat sparse = cv::Mat::zeros(skin.size(), CV_8U);
    for (int x = 0; x < skin.cols; x += 3) skin.col(x).copyTo(sparse.col(x));
    const auto onEyes = [&](const Face& f) { return onTheEyes(f, face.leftEye, face.rightEye); };

    const mf::test::ScratchDir dir("mimicface-detect-scan");
    const std::string acceptingPath = dir.file("accepting.xml");
    writeCascade(acceptingPath);
    const auto accepting = threadCascade(acceptingPath, kEyeCascade);
    const auto haarEyes = threadCascade({}, kEyeCascade), haarFaces = threadCascade({}, kFaceCascade);
    REQUIRE((accepting.ok() && haarEyes.ok() && haarFaces.ok()));
    const DetectorConfig config;

    // Too little skin for the checks: accepted by the face windows, with the eye support measured.
    REQUIRE(scanFaces(grey, sparse, config, nullptr, {*accepting}).empty());
    const std::vector<Face> offSkin = scanFaces(grey, sparse, config, nullptr, {*accepting, *accepting});
    CHECK(std::any_of(offSkin.begin(), offSkin.end(), onEyes));
    for (const Face& f : offSkin) CHECK(f.eyeSupport == config.eyeCheck.supportWindows);
    // Skin enough, but the eye cascade vetoes the drawn blobs (as it does closed eyes): the face windows
    // accept the pair, with no eye support.
    REQUIRE(scanFaces(grey, skin, config, nullptr, {*haarEyes}).empty());
    const std::vector<Face> vetoed = scanFaces(grey, skin, config, nullptr, {*haarEyes, *accepting});
    CHECK(std::any_of(vetoed.begin(), vetoed.end(), onEyes));
    for (const Face& f : vetoed) CHECK(f.eyeSupport == 0);

    DetectorConfig off = config, floor = config, contrasts = config;
    off.faceCascade.minWindows = 0;
    floor.faceCascade.skinFloor = 0.5;  // more cheek skin than the sparse mask has
    contrasts.faceCascade.slack = -1.0;  // no ratio is that far below its bound
    for (const DetectorConfig& c : {off, floor, contrasts})
        CHECK(scanFaces(grey, sparse, c, nullptr, {*accepting, *accepting}).empty());
    // Haar's frontal-face cascade takes the drawing for a face too.
    const std::vector<Face> haar = scanFaces(grey, sparse, config, nullptr, {*haarEyes, *haarFaces});
    CHECK(std::any_of(haar.begin(), haar.end(), onEyes));
}

TEST_CASE("scanFaces: the face cascade's veto drops pairs with too little eye support and no face window",
          "[detect][scan]") {
    const test::SyntheticFace face = test::makeSyntheticFace();
    cv::Mat grey, skin;
    greyAndSkin(face, grey, skin);
    const mf::test::ScratchDir dir("mimicface-detect-veto");
    writeCascade(dir.file("accepting.xml"));
    writeCascade(dir.file("rejecting.xml"), false);
    const auto accepting = threadCascade(dir.file("accepting.xml"), kEyeCascade);
    const auto rejecting = threadCascade(dir.file("rejecting.xml"), kFaceCascade);
    REQUIRE((accepting.ok() && rejecting.ok()));
    const auto onEyes = [&](const std::vector<Face>& faces) {
        return std::any_of(faces.begin(), faces.end(), [&](const Face& f) { return onTheEyes(f, face.leftEye, face.rightEye); });
    };

    // Both eyes confirmed (support 4, the default veto's 1 and more): the face windows are not asked.
    DetectorConfig config;
    CHECK(onEyes(scanFaces(grey, skin, config, nullptr, {*accepting, *rejecting})));
    // A veto above any support asks every pair for a face window: none, no face; some, the face.
    config.faceCascade.vetoSupport = config.eyeCheck.supportWindows + 1;
    CHECK(scanFaces(grey, skin, config, nullptr, {*accepting, *rejecting}).empty());
    CHECK(onEyes(scanFaces(grey, skin, config, nullptr, {*accepting, *accepting})));
    config.faceCascade.vetoSupport = 0;  // off
    CHECK(onEyes(scanFaces(grey, skin, config, nullptr, {*accepting, *rejecting})));
}
