#include "core/model/coons_patch.h"

#include "core/nurbs/interpolate.h"

#include "tests/support/fit_helpers.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

using namespace mf;

namespace {

double maxDistance(const Curve<double>& a, double a0, double a1, const Curve<double>& b, double b0, double b1) {
    double worst = 0;
    for (int k = 0; k <= 50; ++k) {
        const double s = k / 50.0;
        worst = std::max(worst, glm::distance(curvePoint(a, a0 + (a1 - a0) * s), curvePoint(b, b0 + (b1 - b0) * s)));
    }
    return worst;
}

}  // namespace

TEST_CASE("curve pieces: cut by knot insertion, forwards and backwards, shape kept", "[model][coons]") {
    const Curve<double> c = test::curveThrough({{0, 0, 0}, {1, 1, 0}, {2, 0, 1}, {3, 1, 1}, {4, 0, 0}});
    auto forward = curvePiece(c, 0.2, 0.7);
    REQUIRE(forward.ok());
    CHECK(forward->domainStart() == 0.2);
    CHECK(forward->domainEnd() == 0.7);
    CHECK(maxDistance(*forward, 0.2, 0.7, c, 0.2, 0.7) < 1e-14);
    auto backward = curvePiece(c, 0.7, 0.2);
    REQUIRE(backward.ok());
    CHECK(maxDistance(*backward, 0.2, 0.7, c, 0.7, 0.2) < 1e-14);
    auto whole = curvePiece(c, 1.0, 0.0);
    REQUIRE(whole.ok());
    CHECK(maxDistance(*whole, 0, 1, c, 1, 0) < 1e-14);
    CHECK(!curvePiece(c, 0.5, 0.5).ok());
    CHECK(!curvePiece(c, -0.1, 0.5).ok());
}

TEST_CASE("joined curves: C0 chain over [0, 1], shares by length, gaps refused", "[model][coons]") {
    const Curve<double> a = test::curveThrough({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});   // length 2
    const Curve<double> b = test::curveThrough({{2, 0, 0}, {2, 1, 0}, {2, 2, 0}, {2, 3, 0}});  // length 3
    const std::vector<Curve<double>> pieces = {a, b};
    auto joined = joinCurves(pieces, 1e-12);
    REQUIRE(joined.ok());
    REQUIRE(joined->breaks.size() == 3);
    CHECK(joined->breaks[1] == Approx(0.4).epsilon(1e-9));
    CHECK(joined->curve.domainStart() == 0.0);
    CHECK(joined->curve.domainEnd() == 1.0);
    CHECK(maxDistance(joined->curve, 0, joined->breaks[1], a, 0, 1) < 1e-14);
    CHECK(maxDistance(joined->curve, joined->breaks[1], 1, b, 0, 1) < 1e-14);
    const std::vector<Curve<double>> apart = {a, test::curveThrough({{2, 0, 1e-6}, {2, 1, 0}, {2, 2, 0}})};
    CHECK(!joinCurves(apart, 1e-9).ok());
}

TEST_CASE("Coons patch: boundary is exactly the sides; a planar frame gives a planar patch", "[model][coons]") {
    // A bumpy square frame in the plane z = 0: every interior point must stay in the plane.
    const Curve<double> bottom = test::curveThrough({{0, 0, 0}, {0.5, -0.1, 0}, {1, 0, 0}});
    const Curve<double> top = test::curveThrough({{0, 1, 0}, {0.3, 1.1, 0}, {0.7, 0.9, 0}, {1, 1, 0}});
    const Curve<double> left = test::curveThrough({{0, 0, 0}, {-0.1, 0.5, 0}, {0, 1, 0}});
    const Curve<double> right = test::curveThrough({{1, 0, 0}, {1.2, 0.3, 0}, {1, 1, 0}});
    auto patch = coonsPatch(bottom, right, top, left, 1e-12);
    REQUIRE(patch.ok());
    double boundary = 0, offPlane = 0;
    for (int k = 0; k <= 40; ++k) {
        const double t = k / 40.0;
        boundary = std::max({boundary, glm::distance(surfacePoint(*patch, t, 0.0), curvePoint(bottom, t)),
                             glm::distance(surfacePoint(*patch, t, 1.0), curvePoint(top, t)),
                             glm::distance(surfacePoint(*patch, 0.0, t), curvePoint(left, t)),
                             glm::distance(surfacePoint(*patch, 1.0, t), curvePoint(right, t))});
        for (int l = 0; l <= 40; ++l) offPlane = std::max(offPlane, std::abs(surfacePoint(*patch, t, l / 40.0).z));
    }
    CHECK(boundary < 1e-14);
    CHECK(offPlane < 1e-14);
    // The normal points along +z: u runs along +x, v along +y.
    CHECK(surfaceNormal(*patch, 0.5, 0.5).z == Approx(1.0));

    const Curve<double> shifted = test::curveThrough({{1, 0, 1e-6}, {1.2, 0.3, 0}, {1, 1, 0}});
    CHECK(!coonsPatch(bottom, shifted, top, left, 1e-9).ok());
}

TEST_CASE("Coons patch reproduces a bilinear patch; collapsed sides allowed", "[model][coons]") {
    const glm::dvec3 p00{0, 0, 0}, p10{2, 0, 1}, p01{0, 1, 0}, p11{2, 1, -1};
    auto line = [](glm::dvec3 a, glm::dvec3 b) { return test::curveThrough({a, (a + b) * 0.5, b}); };
    auto patch = coonsPatch(line(p00, p10), line(p10, p11), line(p01, p11), line(p00, p01), 1e-12);
    REQUIRE(patch.ok());
    const double u = 0.3, v = 0.8;
    const glm::dvec3 bilinear = (1 - u) * (1 - v) * p00 + u * (1 - v) * p10 + (1 - u) * v * p01 + u * v * p11;
    CHECK(glm::distance(surfacePoint(*patch, u, v), bilinear) < 1e-14);

    // A lens: two curves between the same end points, collapsed left and right sides.
    const Curve<double> lower = test::curveThrough({{0, 0, 0}, {1, -0.5, 0}, {2, 0, 0}});
    const Curve<double> upper = test::curveThrough({{0, 0, 0}, {1, 0.5, 0.2}, {2, 0, 0}});
    auto lens = coonsPatch(lower, pointCurve({2, 0, 0}), upper, pointCurve({0, 0, 0}), 1e-12);
    REQUIRE(lens.ok());
    CHECK(glm::distance(surfacePoint(*lens, 0.0, 0.4), glm::dvec3(0, 0, 0)) < 1e-15);
}

TEST_CASE("surface split along v: halves share the split line, shape kept", "[model][coons]") {
    const Curve<double> bottom = test::curveThrough({{0, 0, 0}, {0.5, -0.1, 0.2}, {1, 0, 0}});
    const Curve<double> top = test::curveThrough({{0, 1, 0}, {0.5, 1.1, 0.3}, {1, 1, 0}});
    const Curve<double> left = test::curveThrough({{0, 0, 0}, {-0.1, 0.5, 0.1}, {0, 1, 0}});
    const Curve<double> right = test::curveThrough({{1, 0, 0}, {1.1, 0.5, 0}, {1, 1, 0}});
    auto patch = coonsPatch(bottom, right, top, left, 1e-12);
    REQUIRE(patch.ok());
    auto halves = splitSurfaceV(*patch, 0.5);
    REQUIRE(halves.ok());
    const auto& [lower, upper] = *halves;
    CHECK(lower.vEnd() == 0.5);
    CHECK(upper.vStart() == 0.5);
    for (int i = 0; i < lower.rows; ++i) CHECK(lower.at(i, lower.cols - 1) == upper.at(i, 0));  // identical, not close
    for (double u : {0.1, 0.5, 0.9}) {
        CHECK(glm::distance(surfacePoint(lower, u, 0.25), surfacePoint(*patch, u, 0.25)) < 1e-14);
        CHECK(glm::distance(surfacePoint(upper, u, 0.75), surfacePoint(*patch, u, 0.75)) < 1e-14);
    }
    CHECK(!splitSurfaceV(*patch, 1.0).ok());
}
