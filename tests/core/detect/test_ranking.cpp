#include "core/detect/ranking.h"

#include <catch2/catch.hpp>

using namespace mf::detect;

namespace {

// A face with eyes at (x, y) and (x + d, y), upright.
Face face(float x, float y, float d, double score) {
    return faceFromEyes({x, y}, {x + d, y}, FaceBoxConfig{}, score);
}

}  // namespace

TEST_CASE("isUnderFace: parts and bodies under a face, not neighbours or a second head", "[detect][ranking]") {
    const ScanConfig scan;
    const FaceBoxConfig box;
    const Face upper = face(100, 100, 24, 1.0);
    CHECK(isUnderFace(face(106, 126, 12, 2.0), upper, scan, box));        // mouth corners, 1.1 d down
    CHECK(isUnderFace(face(100, 170, 26, 2.0), upper, scan, box));        // collar, 2.9 d down, same scale
    CHECK_FALSE(isUnderFace(face(106, 100, 12, 2.0), upper, scan, box));  // on the eye line (inner corners)
    CHECK_FALSE(isUnderFace(face(100, 190, 24, 2.0), upper, scan, box));  // 3.75 d down: room for a head
    CHECK_FALSE(isUnderFace(face(100, 150, 40, 2.0), upper, scan, box));  // much larger: not a part
    CHECK_FALSE(isUnderFace(face(170, 126, 12, 2.0), upper, scan, box));  // beside the face's box
    CHECK_FALSE(isUnderFace(upper, face(106, 126, 12, 2.0), scan, box));  // the face is above its mouth
    // Tilt: "under" follows the face's own axis (eye line turned 30 degrees clockwise on screen).
    const Face tilted = faceFromEyes({100, 100}, {120.8f, 112}, box, 1.0);  // d = 24
    CHECK(isUnderFace(face(82, 128, 10, 2.0), tilted, scan, box));
    CHECK_FALSE(isUnderFace(face(118, 100, 10, 2.0), tilted, scan, box));  // above its eye line
}

TEST_CASE("rankFaces keeps the face, not a better-scoring pair under it", "[detect][ranking]") {
    DetectorConfig config;
    const std::vector<Face> faces = {face(100, 100, 24, 1.0), face(106, 128, 12, 2.0), face(300, 100, 24, 0.5)};
    const std::vector<Face> kept = rankFaces(faces, config);
    REQUIRE(kept.size() == 2);
    CHECK(kept[0].leftEye == cv::Point2f(100, 100));  // sorted by score; the mouth pair is gone
    CHECK(kept[1].leftEye == cv::Point2f(300, 100));  // a neighbour at the same height stays
    // The document's search alone (scan off) only drops overlaps by IoU: the small box stays.
    config.scan.enabled = false;
    CHECK(rankFaces(faces, config).size() == 3);
}

TEST_CASE("rankFaces: of overlapping boxes the better score wins", "[detect][ranking]") {
    const DetectorConfig config;
    const std::vector<Face> kept = rankFaces({face(100, 100, 24, 0.5), face(102, 93, 24, 0.9)}, config);  // eyes, brows
    REQUIRE(kept.size() == 1);
    CHECK(kept[0].score == 0.9);
}

TEST_CASE("rankFaces drops a pair inside a larger face even when it scores higher", "[detect][ranking]") {
    DetectorConfig config;
    const Face whole = face(100, 100, 24, 0.5);
    const Face rims = face(108, 101, 10, 1.5);  // a pair between spectacle rims, on the eye line
    const Face level = face(99, 99, 26, 0.7);   // the same pair at the next pyramid level
    CHECK(isPartOf(rims, whole, config.scan));
    CHECK_FALSE(isPartOf(whole, rims, config.scan));
    CHECK_FALSE(isPartOf(level, whole, config.scan));  // 26 / 24 < 1.25: resolved by score below
    const std::vector<Face> kept = rankFaces({whole, rims, level}, config);
    REQUIRE(kept.size() == 1);
    CHECK(kept[0].score == 0.7);
    config.scan.partScale = 0.0;  // off: the better-scoring part wins the overlap
    const std::vector<Face> byScore = rankFaces({whole, rims}, config);
    REQUIRE(byScore.size() == 1);
    CHECK(byScore[0].score == 1.5);
}

TEST_CASE("rankFaces: of overlapping boxes the better eye support wins before the better score", "[detect][ranking]") {
    const DetectorConfig config;
    Face eyes = face(100, 100, 24, 0.5), brows = face(102, 93, 24, 0.9);
    eyes.eyeSupport = 3;
    brows.eyeSupport = 1;
    const std::vector<Face> kept = rankFaces({brows, eyes}, config);
    REQUIRE(kept.size() == 1);
    CHECK(kept[0].score == 0.5);
    // Unmeasured support (-1, the document's search) counts as none: the score decides.
    eyes.eyeSupport = -1;
    brows.eyeSupport = 0;
    const std::vector<Face> byScore = rankFaces({eyes, brows}, config);
    REQUIRE(byScore.size() == 1);
    CHECK(byScore[0].score == 0.9);
}

TEST_CASE("rankFaces keeps a pair inside a wider one when the eye cascade supports it better", "[detect][ranking]") {
    const DetectorConfig config;
    Face wide = face(90, 100, 34, 1.2);  // an eye and an ear of the same face
    Face eyes = face(100, 101, 22, 0.8);
    CHECK(isPartOf(eyes, wide, config.scan));  // no support measured: the parts rule alone
    eyes.eyeSupport = 2;
    wide.eyeSupport = 0;
    CHECK_FALSE(isPartOf(eyes, wide, config.scan));
    wide.eyeSupport = 2;
    CHECK(isPartOf(eyes, wide, config.scan));  // equal support: a face contains no smaller face
    wide.eyeSupport = 0;
    const std::vector<Face> kept = rankFaces({wide, eyes}, config);
    REQUIRE(kept.size() == 1);
    CHECK(kept[0].leftEye == cv::Point2f(100, 101));
}
