#include "core/model/surface_fit.h"

#include "core/model/coons_patch.h"
#include "core/nurbs/knot_ops.h"

#include "tests/support/fit_helpers.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <cmath>

using namespace mf;

namespace {

// A face-sized square (10 cm) and a bump over it that vanishes on its boundary.
constexpr double kSide = 10;
double bump(double x, double y) {
    return 1.5 * std::sin(M_PI * x / kSide) * std::sin(M_PI * y / kSide);
}

Surface<double> flatSquare() {
    std::vector<glm::dvec3> b, t, l, r;
    for (int k = 0; k <= 4; ++k) {
        const double s = k / 4.0;
        b.push_back({kSide * s, 0, 0}), t.push_back({kSide * s, kSide, 0}), l.push_back({0, kSide * s, 0}),
            r.push_back({kSide, kSide * s, 0});
    }
    auto patch =
        coonsPatch(test::curveThrough(b), test::curveThrough(r), test::curveThrough(t), test::curveThrough(l), 1e-12);
    REQUIRE(patch.ok());
    return *patch;
}

// Points of the bump, with first guesses off their true parameters by up to 0.02.
std::vector<FitSample> bumpSamples(int n) {
    std::vector<FitSample> samples;
    for (int i = 1; i < n; ++i)
        for (int j = 1; j < n; ++j) {
            const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n, x = kSide * u, y = kSide * v;
            samples.push_back({{x, y, bump(x, y)},
                               std::clamp(u + 0.02 * std::sin(7.0 * j), 0.0, 1.0),
                               std::clamp(v - 0.02 * std::cos(5.0 * i), 0.0, 1.0)});
        }
    return samples;
}

void checkBoundaryUntouched(const Surface<double>& fitted, const Surface<double>& given) {
    for (int i = 0; i < given.rows; ++i) {
        CHECK(fitted.at(i, 0) == given.at(i, 0));
        CHECK(fitted.at(i, given.cols - 1) == given.at(i, given.cols - 1));
    }
    for (int j = 0; j < given.cols; ++j) {
        CHECK(fitted.at(0, j) == given.at(0, j));
        CHECK(fitted.at(given.rows - 1, j) == given.at(given.rows - 1, j));
    }
}

}  // namespace

TEST_CASE("interior fit: a flat patch takes the shape of scattered points, boundary untouched",
          "[model][surface-fit]") {
    const Surface<double> flat = flatSquare();
    auto fit = fitSurfaceInterior(flat, bumpSamples(30));
    REQUIRE(fit.ok());
    CHECK(fit->fitted);
    CHECK(fit->pointsUsed == 29 * 29);
    CHECK(fit->rmsBefore > 0.5);
    CHECK(fit->rmsAfter < 0.01);
    CHECK(std::abs(surfacePoint(fit->surface, 0.5, 0.5).z - 1.5) < 0.02);
    checkBoundaryUntouched(fit->surface, flat);
}

TEST_CASE("interior fit: parameter correction reduces the error of poor first guesses", "[model][surface-fit]") {
    const Surface<double> flat = flatSquare();
    SurfaceFitOptions once;
    once.iterations = 1;
    auto first = fitSurfaceInterior(flat, bumpSamples(30), once);
    auto corrected = fitSurfaceInterior(flat, bumpSamples(30));
    REQUIRE(first.ok());
    REQUIRE(corrected.ok());
    CHECK(corrected->rmsAfter < first->rmsAfter);
}

TEST_CASE("interior fit: a knot of full multiplicity does not let the fit crease the patch", "[model][surface-fit]") {
    // Knots inserted for a neighbour's corner make the patch C0 along u = 0.37; fitted to a
    // smooth bump it must come out C1 there (equal u-derivatives on both sides).
    auto refined = refineSurfaceKnots<double>(flatSquare(), Direction::U, std::vector<double>{0.37, 0.37, 0.37});
    REQUIRE(refined.ok());
    auto fit = fitSurfaceInterior(*refined, bumpSamples(30));
    REQUIRE(fit.ok());
    double worst = 0;
    for (double v : {0.2, 0.5, 0.8}) {
        const auto below = surfaceDerivatives(fit->surface, 0.37 - 1e-9, v, 1),
                   above = surfaceDerivatives(fit->surface, 0.37 + 1e-9, v, 1);
        worst = std::max(worst, glm::length(below[1][0] - above[1][0]) / glm::length(above[1][0]));
    }
    CHECK(worst < 1e-3);
}

TEST_CASE("interior fit: too few points leave the surface as it is; bad parameters are refused",
          "[model][surface-fit]") {
    const Surface<double> flat = flatSquare();
    const std::vector<FitSample> one = {{{5, 5, 0.2}, 0.5, 0.5}};
    auto fit = fitSurfaceInterior(flat, one);
    REQUIRE(fit.ok());
    CHECK(!fit->fitted);
    CHECK(fit->pointsUsed == 1);
    CHECK(fit->surface.controlPoints == flat.controlPoints);
    const std::vector<FitSample> outside = {{{5, 5, 0.2}, 1.5, 0.5}};
    CHECK(fitSurfaceInterior(flat, outside).error().message == "a point's parameters lie outside the surface's domain");
}
