#include "core/detect/window_cascade.h"

#include "synthetic_face.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include <algorithm>
#include <iterator>
#include <cmath>
#include <tuple>

using namespace mf::detect;

namespace {

// Smoothed noise: textured enough that some 20 x 20 windows pass the whole eye cascade.
cv::Mat texture() {
    cv::Mat image(160, 200, CV_8U);
    cv::RNG rng(6);
    rng.fill(image, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(image, image, {0, 0}, 1.5);
    cv::normalize(image, image, 0, 255, cv::NORM_MINMAX);
    return image;
}

// The texture with the synthetic face pasted in at four sizes (eye distances 9-12 px), which Haar's
// frontal-face cascade accepts; `eyeMidpoints`: between the pasted eyes.
cv::Mat faceTexture(std::vector<cv::Point2f>* eyeMidpoints = nullptr) {
    cv::Mat image = texture(), face;
    cv::cvtColor(test::makeSyntheticFace().image, face, cv::COLOR_BGR2GRAY);
    const cv::Point at[] = {{5, 5}, {95, 10}, {20, 85}, {110, 80}};
    const double scales[] = {0.18, 0.2, 0.22, 0.24};
    for (int i = 0; i < 4; ++i) {
        cv::Mat small;
        cv::resize(face, small, {}, scales[i], scales[i], cv::INTER_AREA);
        small.copyTo(image(cv::Rect(at[i], small.size())));
        if (eyeMidpoints) eyeMidpoints->push_back(cv::Point2f(at[i]) + cv::Point2f(150, 140) * static_cast<float>(scales[i]));
    }
    return image;
}

bool before(const cv::Rect& a, const cv::Rect& b) {
    return std::tie(a.y, a.x) < std::tie(b.y, b.x);
}

}  // namespace

TEST_CASE("WindowCascade accepts the windows OpenCV's cascade accepts", "[detect][cascade]") {
    for (const auto& [name, side, image] : {std::tuple(kEyeCascade, 20, texture()), std::tuple(kFaceCascade, 24, faceTexture())}) {
        INFO(name);
        auto cascade = WindowCascade::load({}, name);
        REQUIRE(cascade.ok());
        REQUIRE(cascade->windowSize() == cv::Size(side, side));
        cv::Mat sums, squares;
        cv::integral(image, sums, squares, CV_32S, CV_64F);
        std::vector<cv::Rect> ours;
        for (int y = 0; y + side <= image.rows; y += 2)  // OpenCV's grid at the base scale
            for (int x = 0; x + side <= image.cols; x += 2)
                if (cascade->acceptsWindow(sums, squares, {x, y})) ours.push_back({x, y, side, side});
        cv::CascadeClassifier reference(debianCascade(name));
        REQUIRE_FALSE(reference.empty());
        std::vector<cv::Rect> theirs;
        reference.detectMultiScale(image, theirs, 1.1, 0, 0, {side, side}, {side, side});  // raw windows, one scale
        std::sort(ours.begin(), ours.end(), before);
        std::sort(theirs.begin(), theirs.end(), before);
        std::vector<cv::Rect> common, differing;
        std::set_intersection(ours.begin(), ours.end(), theirs.begin(), theirs.end(), std::back_inserter(common), before);
        std::set_symmetric_difference(ours.begin(), ours.end(), theirs.begin(), theirs.end(),
                                      std::back_inserter(differing), before);
        INFO(ours.size() << " windows here, " << theirs.size() << " by OpenCV");
        // The same classifier; another OpenCV version may round a window's sums near a stage threshold
        // otherwise, so the sets may differ by a window or so.
        CHECK(common.size() >= 3);
        CHECK(differing.size() <= std::max<size_t>(1, (common.size() + differing.size()) / 20));
    }
}

TEST_CASE("WindowCascade finds no eye in a flat image and stops counting at enough", "[detect][cascade]") {
    auto classifier = WindowCascade::load({}, kEyeCascade);
    REQUIRE(classifier.ok());
    const CascadeWindows config;
    CHECK(classifier->windowsAt(cv::Mat(100, 100, CV_8U, cv::Scalar(128)), {50, 50}, {1, 0}, 40, config) == 0);
    // The texture has accepted windows; near one of them, counting stops at `enough`.
    const cv::Mat image = texture();
    cv::Point2f eye;
    int most = 0;
    for (float y = 30; y < 130; y += 10)
        for (float x = 30; x < 170; x += 10) {
            const int n = classifier->windowsAt(image, {x, y}, {1, 0}, 40, config);
            if (n > most) most = n, eye = {x, y};
        }
    REQUIRE(most >= 2);
    CHECK(classifier->windowsAt(image, eye, {1, 0}, 40, config, 1) == 1);
}

TEST_CASE("a missing or malformed cascade is an error that names the file", "[detect][cascade]") {
    const auto missing = WindowCascade::load("/nonexistent/eye.xml", kEyeCascade);
    REQUIRE_FALSE(missing.ok());
    CHECK_THAT(missing.error().message, Catch::Contains("/nonexistent/eye.xml"));
    const auto thread = threadCascade("/nonexistent/face.xml", kFaceCascade);
    REQUIRE_FALSE(thread.ok());
    CHECK_THAT(thread.error().message, Catch::Contains("/nonexistent/face.xml"));
    const auto uninstalled = WindowCascade::load({}, "haarcascade_none.xml");
    REQUIRE_FALSE(uninstalled.ok());
    CHECK_THAT(uninstalled.error().message, Catch::Contains("haarcascade_none.xml") && Catch::Contains("opencv-data"));
}

TEST_CASE("WindowCascade's count goes on where it stopped, as a fresh count would end", "[detect][cascade]") {
    auto classifier = WindowCascade::load({}, kEyeCascade);
    REQUIRE(classifier.ok());
    const CascadeWindows config;
    const cv::Mat image = texture();
    int resumedSome = 0;
    for (float y = 30; y < 130; y += 10)
        for (float x = 30; x < 170; x += 10) {
            const cv::Point2f eye(x, y), along(0.8f, 0.6f);
            WindowCascade::WindowCount count;
            for (int enough : {1, 2, 4, 1 << 30}) {
                const int resumed = classifier->windowsAt(image, eye, along, 37, config, enough, count);
                CHECK(resumed == classifier->windowsAt(image, eye, along, 37, config, enough));
                resumedSome += enough > 1 && count.evaluated > 0 && resumed > 1;
            }
            CHECK(count.finished);
        }
    CHECK(resumedSome > 0);
}

namespace {

// windowsAt's count done window by window with acceptsWindow on OpenCV's integral images of the same
// crops (the reference for its batches): the same sizes, crops, grid and order.
int countWindowByWindow(WindowCascade& classifier, const cv::Mat& grey, cv::Point2f eye, cv::Point2f along,
                        double eyeDistance, const CascadeWindows& config) {
    const cv::Size window = classifier.windowSize();
    const int reach = static_cast<int>(std::floor(config.centreTolerance * window.width));
    const cv::Size side(window.width + 2 * reach, window.height + 2 * reach);
    int accepted = 0;
    for (double size = config.windowMin; size <= config.windowMax + 1e-9; size *= std::max(1.05, config.scaleFactor)) {
        const double pixel = size * eyeDistance / window.width;
        const cv::Point2d e = cv::Point2d(along) * pixel, n(-e.y, e.x), c(0.5 * side.width, 0.5 * side.height);
        const cv::Matx23d toImage(e.x, n.x, eye.x - c.x * e.x - c.y * n.x, e.y, n.y, eye.y - c.x * e.y - c.y * n.y);
        cv::Mat crop, sums, squares;
        cv::warpAffine(grey, crop, cv::Mat(toImage), side, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                       cv::BORDER_REPLICATE);
        cv::integral(crop, sums, squares, CV_32S, CV_64F);
        for (int y = 0; y <= 2 * reach; y += 2)
            for (int x = 0; x <= 2 * reach; x += 2)
                if ((x - reach) * (x - reach) + (y - reach) * (y - reach) <= reach * reach &&
                    classifier.acceptsWindow(sums, squares, {x, y}))
                    ++accepted;
    }
    return accepted;
}

}  // namespace

TEST_CASE("WindowCascade's batched windows count as window-by-window evaluation does", "[detect][cascade]") {
    CascadeWindows odd;  // an odd reach: rows of the circle that are not symmetric on the grid
    odd.centreTolerance = 0.45;
    CascadeWindows face = FaceCascadeConfig{}.windows, wideFace = face;  // 24 px windows, reach 2 and 4
    wideFace.centreTolerance = 0.2;
    struct Case {
        const std::string& cascade;
        cv::Mat image;
        std::vector<cv::Point2f> points;
        std::vector<CascadeWindows> grids;
        std::vector<double> distances;
    };
    std::vector<cv::Point2f> grid, nearFaces, eyeMidpoints;
    for (float y = 35; y < 130; y += 15)
        for (float x = 35; x < 170; x += 15) grid.push_back({x, y});
    const cv::Mat faces = faceTexture(&eyeMidpoints);
    for (cv::Point2f m : eyeMidpoints)  // about where the face cascade's windows centre on the pasted faces
        for (float dy : {2.f, 4.f, 6.f})
            for (float dx : {-2.f, 0.f, 2.f}) nearFaces.push_back(m + cv::Point2f(dx, dy));
    for (const Case& c : {Case{kEyeCascade, texture(), grid, {CascadeWindows{}, odd}, {30.0, 41.0, 55.0}},
                          Case{kFaceCascade, faces, nearFaces, {face, wideFace}, {9.0, 10.0, 12.0}}}) {
        INFO(c.cascade);
        auto classifier = WindowCascade::load({}, c.cascade);
        REQUIRE(classifier.ok());
        int accepting = 0;
        for (const CascadeWindows& config : c.grids)
            for (const cv::Point2f along : {cv::Point2f(1, 0), cv::Point2f(0.8f, 0.6f), cv::Point2f(0.6f, -0.8f)})
                for (double distance : c.distances)
                    for (cv::Point2f point : c.points) {
                        const int all = countWindowByWindow(*classifier, c.image, point, along, distance, config);
                        REQUIRE(classifier->windowsAt(c.image, point, along, distance, config) == all);
                        accepting += all > 0;
                        WindowCascade::WindowCount count;
                        for (int enough : {1, 2, 3, 5, 8, 1 << 30}) {
                            const int expected = std::min(all, enough);  // the count stops at enough
                            CHECK(classifier->windowsAt(c.image, point, along, distance, config, enough) == expected);
                            CHECK(classifier->windowsAt(c.image, point, along, distance, config, enough, count) ==
                                  expected);
                        }
                        CHECK(count.finished);
                    }
        INFO(accepting << " points with accepted windows");
        CHECK(accepting > 20);
    }
}
