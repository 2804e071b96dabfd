#include "core/detect/face_check.h"

#include "synthetic_face.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

using namespace mf::detect;

namespace {

cv::Point2f apply(const cv::Matx23d& m, cv::Point2f p) {
    return {static_cast<float>(m(0, 0) * p.x + m(0, 1) * p.y + m(0, 2)),
            static_cast<float>(m(1, 0) * p.x + m(1, 1) * p.y + m(1, 2))};
}

// The synthetic face's grey image and a skin mask: an ellipse over its face.
struct FaceImages {
    cv::Mat grey, skin;
};
FaceImages greyAndSkin(const test::SyntheticFace& face) {
    FaceImages out{cv::Mat(), cv::Mat(face.image.size(), CV_8U, cv::Scalar(0))};
    cv::cvtColor(face.image, out.grey, cv::COLOR_BGR2GRAY);
    cv::ellipse(out.skin, {150, 160}, {60, 80}, 0, 0, 360, 255, cv::FILLED);
    return out;
}

}  // namespace

TEST_CASE("the normalised face maps its canonical eyes onto the image's eyes", "[detect][facecheck]") {
    const ScanConfig scan;
    const FaceBoxConfig box;
    const cv::Point2f left(100, 120), right(140, 100);  // tilted eye line
    const cv::Matx23d m = normalisedFaceToImage(left, right, scan, box);
    CHECK(cv::norm(apply(m, normalisedEye(false, scan, box)) - left) < 1e-3);
    CHECK(cv::norm(apply(m, normalisedEye(true, scan, box)) - right) < 1e-3);
    // Down in the normalised face (towards the mouth) is perpendicular to the eye line, on the
    // image's lower side of it.
    const cv::Point2f below = apply(m, normalisedEye(false, scan, box) + cv::Point2f(0, 10)) - left;
    CHECK(below.dot(right - left) == Approx(0.0).margin(1e-3));
    CHECK(below.y > 0.0f);
}

TEST_CASE("measureFace: the synthetic face passes, a shifted pair does not", "[detect][facecheck]") {
    const test::SyntheticFace face = test::makeSyntheticFace();
    const auto [grey, skin] = greyAndSkin(face);
    const ScanConfig scan;
    const EyeConfig eyes;
    const FaceBoxConfig box;
    const FaceEvidence e = measureFace(grey, skin, face.leftEye, face.rightEye, scan, eyes, box);
    CHECK(e.inside);
    CHECK(e.cheekSkin > 0.95);
    CHECK(e.bridgeSkin > 0.95);
    CHECK(e.correlation > 0.9);
    CHECK(e.eyeBridgeRatio < 0.7);  // dark eye (grey 44) over skin (about 160), partly in the 0.3 d box
    CHECK(e.eyeCheekRatio < 0.7);
    CHECK(e.mouthRatio < 0.9);
    CHECK(acceptFace(e, scan));
    // The same "pair" 30 px lower (cheeks): nothing dark at the eyes, no face.
    const cv::Point2f down(0, 30);
    CHECK_FALSE(acceptFace(measureFace(grey, skin, face.leftEye + down, face.rightEye + down, scan, eyes, box), scan));
    // A pair whose face would leave the image is not measured.
    CHECK_FALSE(measureFace(grey, skin, {2, 290}, {40, 290}, scan, eyes, box).inside);
}

TEST_CASE("measureFace: an eye is its darkest iris-sized spot, so a bright lens does not hide it", "[detect][facecheck]") {
    // Eyes drawn as bright lenses (grey 235, wider than the 0.3 d box) with an iris-sized dark pupil
    // (40, 0.2 d wide) beside the block centre: the box mean is brighter than the cheeks, the pupil not.
    test::SyntheticFace face = test::makeSyntheticFace();
    for (cv::Point2f eye : {face.leftEye, face.rightEye}) {
        cv::circle(face.image, cv::Point(eye), 12, {235, 235, 235}, cv::FILLED);
        cv::circle(face.image, cv::Point(eye) + cv::Point(4, 0), 5, {40, 40, 40}, cv::FILLED);
    }
    const auto [grey, skin] = greyAndSkin(face);
    ScanConfig scan;
    const FaceEvidence spot = measureFace(grey, skin, face.leftEye, face.rightEye, scan, EyeConfig{}, FaceBoxConfig{});
    CHECK(spot.eyeCheekRatio < 0.7);
    CHECK(spot.eyeBridgeRatio < 0.7);
    scan.eyeSpotSize = 0.3;  // the mean of the 0.3 d box at the block instead of the darkest spot
    scan.eyeSpotReach = 0.0;
    const FaceEvidence mean = measureFace(grey, skin, face.leftEye, face.rightEye, scan, EyeConfig{}, FaceBoxConfig{});
    CHECK(mean.eyeCheekRatio > 0.9);
}

TEST_CASE("measureFace with a skin floor: the same evidence on skin, only the skin part below it",
          "[detect][facecheck]") {
    const test::SyntheticFace face = test::makeSyntheticFace();
    const auto [grey, skin] = greyAndSkin(face);
    const ScanConfig scan;
    const EyeConfig eyes;
    const FaceBoxConfig box;
    const auto same = [](const FaceEvidence& a, const FaceEvidence& b) {
        return a.inside == b.inside && a.cheekSkin == b.cheekSkin && a.bridgeSkin == b.bridgeSkin &&
               a.correlation == b.correlation && a.eyeBridgeRatio == b.eyeBridgeRatio &&
               a.eyeCheekRatio == b.eyeCheekRatio && a.mouthRatio == b.mouthRatio;
    };
    const FaceEvidence full = measureFace(grey, skin, face.leftEye, face.rightEye, scan, eyes, box);
    CHECK(same(measureFace(grey, skin, face.leftEye, face.rightEye, scan, eyes, box, 0.6), full));
    // Without skin the pair is below any floor: the grey measurements keep their defaults.
    const cv::Mat noSkin = cv::Mat::zeros(skin.size(), CV_8U);
    const FaceEvidence offSkin = measureFace(grey, noSkin, face.leftEye, face.rightEye, scan, eyes, box, 0.1);
    CHECK_FALSE(fitsSkin(offSkin, scan));
    CHECK(same(offSkin, FaceEvidence{.cheekSkin = 0.0, .bridgeSkin = 0.0, .inside = true}));
    CHECK(measureFace(grey, noSkin, face.leftEye, face.rightEye, scan, eyes, box).correlation > 0.9);
    // Half the skin: below the face check's 0.6, above a floor of 0.1, so it is measured in full.
    cv::Mat halfSkin = skin.clone();
    for (int x = 0; x < halfSkin.cols; x += 2) halfSkin.col(x).setTo(0);
    const FaceEvidence half = measureFace(grey, halfSkin, face.leftEye, face.rightEye, scan, eyes, box, 0.1);
    CHECK_FALSE(fitsSkin(half, scan));
    CHECK(half.cheekSkin > 0.3);
    CHECK(half.correlation == full.correlation);
}

TEST_CASE("sampledMean: the mean of the nearest-neighbour warp over the box", "[detect][facecheck]") {
    // A skin-like mask (blobs of 0 and 255): where a box pixel maps close to the middle between two image
    // pixels, cv::warpAffine's fixed-point positions may pick the other one, so the means agree to a few
    // pixels of the box, not exactly.
    cv::Mat mask(120, 160, CV_8U);
    cv::RNG rng(9);
    rng.fill(mask, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(mask, mask, {0, 0}, 4.0);
    mask = mask > 128;
    const cv::Size size(67, 55);
    int equal = 0;
    for (int t = 0; t < 400; ++t) {
        // Scaled, rotated, shifted (partly off the image, where the mask counts as 0).
        const double a = rng.uniform(0.2, 2.5), angle = rng.uniform(-0.6, 0.6);
        const cv::Matx23d m(a * std::cos(angle), -a * std::sin(angle), rng.uniform(-40.0, 170.0), a * std::sin(angle),
                            a * std::cos(angle), rng.uniform(-40.0, 130.0));
        cv::Mat warped;
        cv::warpAffine(mask, warped, cv::Mat(m), size, cv::INTER_NEAREST | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT, 0);
        const cv::Rect box = cv::Rect(rng.uniform(0, 50), rng.uniform(0, 40), rng.uniform(1, 30), rng.uniform(1, 30)) &
                             cv::Rect({0, 0}, size);
        const double expected = cv::mean(warped(box))[0];
        INFO("trial " << t);
        const double difference = std::abs(sampledMean(mask, m, box) - expected);
        CHECK(difference <= 255.0 * std::max(2.0, 0.02 * box.area()) / box.area());
        equal += difference == 0.0;
    }
    CHECK(equal > 300);  // mostly the very same pixels
    CHECK(sampledMean(mask, cv::Matx23d(1, 0, 0, 0, 1, 0), {}) == 0.0);
    const cv::Matx23d shift(1, 0, 5, 0, 1, 7);  // whole pixels: exactly the image's own mean
    CHECK(sampledMean(mask, shift, {0, 0, 30, 20}) == cv::mean(mask(cv::Rect(5, 7, 30, 20)))[0]);
}
