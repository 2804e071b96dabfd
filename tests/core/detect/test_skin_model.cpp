#include "core/detect/skin_model.h"

#include "core/detect/colour.h"
#include "synthetic_face.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

using namespace mf::detect;

namespace {

// Warm wood: inside eq. 3.25's CbCr box and R > G > B, but redder and less blue than the test skin
// (Cb 97.9, Cr 161.2 against Cb 104.6, Cr 155.4): 4.4 floor spreads away.
const cv::Scalar kWoodBgr(80, 120, 180);

Face upright(float x, float y, float d, int support) {
    Face f = faceFromEyes({x, y}, {x + d, y}, FaceBoxConfig{}, 1.0);
    f.eyeSupport = support;
    return f;
}

// The cheek area of an upright face with eyes at (x, y), (x + d, y): between the pupils, 0.35 to
// 1.3 eye distances down.
void paintCheeks(cv::Mat& image, float x, float y, float d, const cv::Scalar& bgr) {
    cv::rectangle(image, cv::Rect2f(x - 2, y + 0.3f * d, d + 4, 1.05f * d), bgr, cv::FILLED);
}

}  // namespace

TEST_CASE("cheekColours samples the cheek area in eq. 3.2's CbCr, inside the image only", "[detect][skin_model]") {
    cv::Mat image(200, 200, CV_8UC3, test::kBackgroundBgr);
    paintCheeks(image, 50, 50, 40, test::kSkinBgr);
    const YCbCr skin = rgbToYCbCr(200, 150, 120);
    const std::vector<cv::Vec2d> colours = cheekColours(image, upright(50, 50, 40, 0));
    REQUIRE(colours.size() == 256);
    for (const cv::Vec2d& c : colours) {
        CHECK(c[0] == Approx(skin.cb));
        CHECK(c[1] == Approx(skin.cr));
    }
    // A face at the bottom edge: the samples under the image are left out.
    const std::vector<cv::Vec2d> cut = cheekColours(image, upright(50, 180, 40, 0));
    CHECK(cut.size() < 256);
    CHECK_FALSE(cut.empty());
}

TEST_CASE("cheekColours follows the tilt of the eye line", "[detect][skin_model]") {
    cv::Mat image(200, 200, CV_8UC3, test::kBackgroundBgr);
    // Eyes at (60, 60) and (88.3, 88.3): d = 40 along the diagonal; the cheek area lies down-left of it.
    const cv::Point2f l(60, 60), r(88.28f, 88.28f);
    const cv::Point2f e = (r - l), n(-e.y, e.x);
    std::vector<cv::Point> area;
    for (auto [u, v] : {std::pair{-0.1f, 0.3f}, {1.1f, 0.3f}, {1.1f, 1.35f}, {-0.1f, 1.35f}})
        area.push_back(l + u * e + v * n);
    cv::fillConvexPoly(image, area, test::kSkinBgr);
    Face f = faceFromEyes(l, r, FaceBoxConfig{}, 1.0);
    const YCbCr skin = rgbToYCbCr(200, 150, 120);
    for (const cv::Vec2d& c : cheekColours(image, f)) CHECK(c[0] == Approx(skin.cb));
}

TEST_CASE("fitSkinModel fits the vouched faces' cheeks only", "[detect][skin_model]") {
    cv::Mat image(200, 300, CV_8UC3, test::kBackgroundBgr);
    paintCheeks(image, 30, 50, 40, test::kSkinBgr);
    paintCheeks(image, 180, 50, 40, kWoodBgr);
    const AdaptiveSkinConfig config;
    CHECK_FALSE(fitSkinModel(image, {upright(30, 50, 40, 3), upright(180, 50, 40, -1)}, config));  // none vouched
    const auto model = fitSkinModel(image, {upright(30, 50, 40, 4), upright(180, 50, 40, 1)}, config);
    REQUIRE(model);
    const YCbCr skin = rgbToYCbCr(200, 150, 120), wood = rgbToYCbCr(180, 120, 80);
    CHECK(model->mean[0] == Approx(skin.cb));
    CHECK(model->mean[1] == Approx(skin.cr));
    CHECK(skinDistance2(*model, {skin.cb, skin.cr}) == Approx(0.0).margin(1e-9));
    // Uniform cheeks: the spread is the floor (2 levels), so one level off is a quarter.
    CHECK(skinDistance2(*model, {skin.cb + 1.0, skin.cr}) == Approx(0.25));
    CHECK(skinDistance2(*model, {wood.cb, wood.cr}) > config.maxDistance * config.maxDistance);
}

TEST_CASE("keepSkinConsistent drops the unvouched faces whose cheeks differ from the vouched ones", "[detect][skin_model]") {
    cv::Mat image(200, 400, CV_8UC3, test::kBackgroundBgr);
    paintCheeks(image, 30, 50, 40, test::kSkinBgr);
    paintCheeks(image, 130, 50, 40, test::kSkinBgr);
    paintCheeks(image, 230, 50, 40, kWoodBgr);
    const AdaptiveSkinConfig config;
    const Face vouched = upright(30, 50, 40, 4), sameSkin = upright(130, 50, 40, 0), wood = upright(230, 50, 40, 1);
    const std::vector<Face> kept = keepSkinConsistent({vouched, sameSkin, wood}, image, config);
    REQUIRE(kept.size() == 2);
    CHECK(kept[0].leftEye == vouched.leftEye);
    CHECK(kept[1].leftEye == sameSkin.leftEye);
    // A vouched face stays whatever its colour, and without a vouched face nothing is dropped.
    Face vouchedWood = wood;
    vouchedWood.eyeSupport = 4;
    CHECK(keepSkinConsistent({vouched, vouchedWood}, image, config).size() == 2);
    CHECK(keepSkinConsistent({sameSkin, wood}, image, config).size() == 2);
}
