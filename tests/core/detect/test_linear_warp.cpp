#include "core/detect/linear_warp.h"

#include <catch2/catch.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

using namespace mf::detect;

namespace {

cv::Mat expectedWarp(const cv::Mat& src, const cv::Matx23d& toSource, cv::Size size) {
    cv::Mat expected;
    cv::warpAffine(src, expected, cv::Mat(toSource), size, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                   cv::BORDER_REPLICATE);
    return expected;
}

bool sameBytes(const cv::Mat& a, const cv::Mat& b) {
    return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0.0;
}

// A source of w x h: uniform noise (every tap differs), smooth (the detector's photos) or a 0/255
// checkerboard (the largest differences between taps), as a view into a larger image half the time.
cv::Mat sourceImage(cv::RNG& rng, int w, int h, int kind) {
    const bool view = rng.uniform(0, 2) == 1;
    cv::Mat whole(h + (view ? 7 : 0), w + (view ? 9 : 0), CV_8U);
    rng.fill(whole, cv::RNG::UNIFORM, 0, 256);
    if (kind == 1) cv::GaussianBlur(whole, whole, {0, 0}, 1.5);
    if (kind == 2)
        for (int y = 0; y < whole.rows; ++y)
            for (int x = 0; x < whole.cols; ++x) whole.at<uchar>(y, x) = (x + y) % 2 ? 255 : 0;
    return view ? whole(cv::Rect(rng.uniform(0, 10), rng.uniform(0, 8), w, h)) : whole;
}

// Output pixel (x, y) samples the source around a centre c, rotated by `angle`, `scale` source
// pixels per output pixel (sx across, sy down), the output's centre mapped onto c.
cv::Matx23d aroundCentre(cv::Point2d c, double angle, double sx, double sy, cv::Size size) {
    const cv::Point2d e(sx * std::cos(angle), sx * std::sin(angle)), n(-sy * std::sin(angle), sy * std::cos(angle));
    const cv::Point2d h(0.5 * size.width, 0.5 * size.height);
    return {e.x, n.x, c.x - h.x * e.x - h.y * n.x, e.y, n.y, c.y - h.x * e.y - h.y * n.y};
}

// Whether the output's corners all map into the source (else the output reaches over its edge).
bool cornersInside(const cv::Matx23d& m, cv::Size size, cv::Size source) {
    for (const cv::Point2d p : {cv::Point2d(0, 0), cv::Point2d(size.width - 1, 0), cv::Point2d(0, size.height - 1),
                                cv::Point2d(size.width - 1, size.height - 1)}) {
        const double x = m(0, 0) * p.x + m(0, 1) * p.y + m(0, 2), y = m(1, 0) * p.x + m(1, 1) * p.y + m(1, 2);
        if (x < 0 || y < 0 || x > source.width - 1 || y > source.height - 1) return false;
    }
    return true;
}

}  // namespace

TEST_CASE("warpLinear gives cv::warpAffine's bytes for rotations, scales and shifts of any source", "[detect][warp]") {
    cv::RNG rng(17);
    int compared = 0, partlyOutside = 0;
    for (int i = 0; i < 3000; ++i) {
        const int w = i % 10 == 0 ? rng.uniform(1, 3) : rng.uniform(1, 120);  // width or height 1-2 now and then
        const int h = i % 10 == 1 ? rng.uniform(1, 3) : rng.uniform(1, 120);
        const cv::Mat src = sourceImage(rng, w, h, i % 3);
        const cv::Size size(rng.uniform(1, 101), rng.uniform(1, 101));
        // Centres from well inside to beyond the image (outputs partly or wholly outside).
        const cv::Point2d c(rng.uniform(-1.5, 2.5) * w, rng.uniform(-1.5, 2.5) * h);
        const double scale = std::exp(rng.uniform(std::log(0.3), std::log(4.0)));
        const double angle = i % 4 == 0 ? 0.0 : rng.uniform(-CV_PI, CV_PI);
        cv::Matx23d m = aroundCentre(c, angle, scale * std::exp(rng.uniform(-0.3, 0.3)), scale, size);
        if (i % 7 == 0) {  // near-singular: the two columns almost parallel
            m(0, 1) = m(0, 0) * (1.0 + 1e-7);
            m(1, 1) = m(1, 0) * (1.0 + 1e-7);
        }
        if (i % 11 == 0) m(0, 1) = -m(0, 1);  // a mirror
        const cv::Mat expected = expectedWarp(src, m, size);
        cv::Mat ours;
        warpLinear(src, ours, m, size);
        INFO("case " << i << " source " << src.size() << " output " << size << " matrix " << cv::Mat(m));
        REQUIRE(sameBytes(ours, expected));
        ++compared;
        partlyOutside += !cornersInside(m, size, src.size());
    }
    CHECK(compared == 3000);
    CHECK(partlyOutside > 1000);  // and many wholly inside
}

TEST_CASE("warpLinear gives cv::warpAffine's bytes at each of the 32 x 32 sub-pixel fractions", "[detect][warp]") {
    // Translations by k / 32 pixel, and just beside the rounding points between two fractions, on
    // sources whose neighbouring taps differ most: every entry of OpenCV's weight table, inside and
    // at all four edges.
    cv::RNG rng(5);
    for (int kind : {0, 2}) {
        const cv::Mat src = sourceImage(rng, 23, 19, kind);
        for (int fy = 0; fy < 32; ++fy)
            for (int fx = 0; fx < 32; ++fx)
                for (const double nudge : {0.0, 1.0 / 64 - 1e-9, 1.0 / 64 + 1e-9}) {
                    const cv::Matx23d m(1, 0, -2.0 + (fx + nudge) / 32, 0, 1, -2.0 + (fy + nudge) / 32);
                    const cv::Size size(27, 23);  // one pixel and more beyond every edge
                    cv::Mat ours;
                    warpLinear(src, ours, m, size);
                    INFO("kind " << kind << " fraction " << fx << ", " << fy << " nudge " << nudge);
                    REQUIRE(sameBytes(ours, expectedWarp(src, m, size)));
                }
    }
}

TEST_CASE("warpLinear gives cv::warpAffine's bytes for the detector's eye crops and faces", "[detect][warp]") {
    cv::RNG rng(23);
    const cv::Mat photo = sourceImage(rng, 466, 640, 1);
    for (int i = 0; i < 500; ++i) {
        // Eye crops (40 x 40) and normalised faces (55 x 55) anywhere in a working-size photo, some
        // over its edge; the crops' pixel from half to 2.5 image pixels, the faces' tilted at most 30°.
        const cv::Size size = i % 2 ? cv::Size(40, 40) : cv::Size(55, 55);
        const cv::Point2d c(rng.uniform(-20.0, 486.0), rng.uniform(-20.0, 660.0));
        const double scale = rng.uniform(0.5, 2.5);
        const cv::Matx23d m = aroundCentre(c, rng.uniform(-0.52, 0.52), scale, scale, size);
        cv::Mat ours;
        warpLinear(photo, ours, m, size);
        INFO("case " << i << " matrix " << cv::Mat(m));
        REQUIRE(sameBytes(ours, expectedWarp(photo, m, size)));
    }
}

TEST_CASE("warpLinear matches cv::warpAffine for positions far outside the source", "[detect][warp]") {
    // Translations past the 16-bit coordinates of OpenCV's maps and past its 32-bit sums of the
    // position's terms (which wrap): every pixel is an edge pixel of the source, or a wrapped one.
    cv::RNG rng(31);
    const cv::Mat src = sourceImage(rng, 37, 29, 0);
    for (const double shift : {-4.0e4, 4.0e4, -3.0e6, 3.0e6, 1.0e12})
        for (const double slope : {0.0, 0.7, -1.3e5}) {
            const cv::Matx23d m(1.0, slope, shift, slope, 1.0, -0.5 * shift);
            cv::Mat ours;
            warpLinear(src, ours, m, {45, 33});
            INFO("shift " << shift << " slope " << slope);
            REQUIRE(sameBytes(ours, expectedWarp(src, m, {45, 33})));
        }
}

TEST_CASE("warpLinear reuses dst of the right size and warps in place as cv::warpAffine", "[detect][warp]") {
    cv::RNG rng(2);
    const cv::Mat src = sourceImage(rng, 60, 50, 1);
    const cv::Matx23d m = aroundCentre({30, 25}, 0.3, 0.8, 0.8, {60, 50});
    cv::Mat dst(40, 40, CV_8U);
    const uchar* const buffer = dst.data;
    warpLinear(src, dst, m, {40, 40});
    CHECK(dst.data == buffer);
    CHECK(sameBytes(dst, expectedWarp(src, m, {40, 40})));

    cv::Mat inPlace = src.clone();
    warpLinear(inPlace, inPlace, m, src.size());
    CHECK(sameBytes(inPlace, expectedWarp(src, m, src.size())));
    cv::Mat sourceSized;  // an empty size means the source's, as for cv::warpAffine
    warpLinear(src, sourceSized, m, {});
    CHECK(sameBytes(sourceSized, expectedWarp(src, m, {})));
}
