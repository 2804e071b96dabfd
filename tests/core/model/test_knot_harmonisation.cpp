#include "core/model/knot_harmonisation.h"

#include "core/model/coons_patch.h"
#include "core/nurbs/knot_ops.h"

#include "tests/support/fit_helpers.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <cmath>

using namespace mf;

namespace {

std::vector<glm::dvec3> line(glm::dvec3 a, glm::dvec3 b, std::vector<double> at) {
    std::vector<glm::dvec3> out;
    for (double t : at) out.push_back(a + t * (b - a) + glm::dvec3(0, 0, 0.1 * std::sin(M_PI * t)));
    return out;
}

// Three patches in a T: A below spans x in [0, 2]; B and C above it split at x = 0.8. The curve
// y = 0 (A's top, B's and C's bottoms) is one curve; each patch's other sides have knots of their
// own, so without harmonisation their rows along y = 0 differ.
struct TNetwork {
    Curve<double> seam;
    std::vector<Surface<double>> patches;
    std::vector<PatchBoundary> boundaries;
};

TNetwork tNetwork() {
    TNetwork n;
    n.seam = test::curveThrough(line({0, 0, 0}, {2, 0, 0}, {0, 0.15, 0.4, 0.7, 1.0}));
    auto piece = [&](double t0, double t1) {
        auto p = curvePiece(n.seam, t0, t1);
        REQUIRE(p.ok());
        auto joined = joinCurves(std::vector<Curve<double>>{*p}, 1e-12);
        REQUIRE(joined.ok());
        return joined->curve;
    };
    auto side = [](glm::dvec3 a, glm::dvec3 b, std::vector<double> at) {
        auto c = test::curveThrough(line(a, b, at));
        auto r = reparameterise(c, 0.0, 1.0);
        REQUIRE(r.ok());
        return *r;
    };
    const double split = 0.4;  // the seam's parameter at x = 0.8
    const glm::dvec3 mid = curvePoint(n.seam, split), end = curvePoint(n.seam, 1.0), start = curvePoint(n.seam, 0.0);
    auto a = coonsPatch(side(start + glm::dvec3(0, -1, 0), end + glm::dvec3(0, -1, 0), {0, 0.33, 0.61, 1}),
                        side(end + glm::dvec3(0, -1, 0), end, {0, 0.5, 1}), piece(0, 1),
                        side(start + glm::dvec3(0, -1, 0), start, {0, 0.5, 1}), 1e-9);
    // Corners must meet: build the other sides from the seam's points.
    auto b = coonsPatch(piece(0, split), side(mid, mid + glm::dvec3(0, 1, 0), {0, 0.3, 1}),
                        side(start + glm::dvec3(0, 1, 0), mid + glm::dvec3(0, 1, 0), {0, 0.2, 0.45, 0.8, 1}),
                        side(start, start + glm::dvec3(0, 1, 0), {0, 0.6, 1}), 1e-9);
    auto c = coonsPatch(piece(split, 1), side(end, end + glm::dvec3(0, 1, 0), {0, 0.5, 1}),
                        side(mid + glm::dvec3(0, 1, 0), end + glm::dvec3(0, 1, 0), {0, 0.7, 1}),
                        side(mid, mid + glm::dvec3(0, 1, 0), {0, 0.3, 1}), 1e-9);
    REQUIRE(a.ok());
    REQUIRE(b.ok());
    REQUIRE(c.ok());
    for (auto* s : {&a, &b, &c}) n.patches.push_back(**s);
    n.boundaries = {{0, kTop, 7, 0, 1, 0, 1}, {1, kBottom, 7, 0, split, 0, 1}, {2, kBottom, 7, split, 1, 0, 1}};
    return n;
}

// The control points of a patch's bottom (v = 0) or top row.
std::vector<Vec4<double>> row(const Surface<double>& s, bool top) {
    std::vector<Vec4<double>> out;
    for (int i = 0; i < s.rows; ++i) out.push_back(s.at(i, top ? s.cols - 1 : 0));
    return out;
}

}  // namespace

TEST_CASE("knot harmonisation: a T-junction's three patches end up with the same control points along their seam",
          "[model][knot-harmonisation]") {
    TNetwork n = tNetwork();
    const std::vector<Surface<double>> before = n.patches;
    REQUIRE(harmoniseKnots(n.patches, n.boundaries).ok());
    // Nothing moved (knot insertion only).
    for (size_t p = 0; p < 3; ++p)
        for (double u : {0.0, 0.13, 0.5, 0.77, 1.0})
            for (double v : {0.0, 0.4, 1.0})
                CHECK(glm::distance(surfacePoint(n.patches[p], u, v), surfacePoint(before[p], u, v)) < 1e-12);
    // A's top row is B's bottom row followed by C's (sharing the junction point), to rounding.
    std::vector<Vec4<double>> top = row(n.patches[0], true), joined = row(n.patches[1], false);
    const std::vector<Vec4<double>> c = row(n.patches[2], false);
    joined.insert(joined.end(), c.begin() + 1, c.end());
    REQUIRE(top.size() == joined.size());
    for (size_t k = 0; k < top.size(); ++k) CHECK(glm::distance(glm::dvec3(top[k]), glm::dvec3(joined[k])) < 1e-12);
    // The seam curve refined the same way holds the same points.
    auto curve = refineCurveToBoundaries(n.seam, 7, n.patches, n.boundaries);
    REQUIRE(curve.ok());
    REQUIRE(curve->controlPoints.size() == top.size());
    for (size_t k = 0; k < top.size(); ++k)
        CHECK(glm::distance(glm::dvec3(curve->controlPoints[k]), glm::dvec3(top[k])) < 1e-12);
}

TEST_CASE("knot harmonisation: bad records are refused", "[model][knot-harmonisation]") {
    TNetwork n = tNetwork();
    n.boundaries.push_back({5, kTop, 7, 0, 1, 0, 1});
    CHECK(harmoniseKnots(n.patches, n.boundaries).error().message ==
          "a boundary record names no patch or has an empty range");
}
