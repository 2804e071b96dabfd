#include "core/model/surface_fit.h"

#include "core/model/coons_patch.h"
#include "core/nurbs/interpolate.h"

#include "tests/support/fit_helpers.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <cmath>

using namespace mf;

namespace {

// A bump over the unit square that vanishes on its boundary.
double bump(double x, double y) { return 0.3 * std::sin(M_PI * x) * std::sin(M_PI * y); }

Surface<double> flatSquare() {
    std::vector<glm::dvec3> b, t, l, r;
    for (int k = 0; k <= 4; ++k) {
        const double s = k / 4.0;
        b.push_back({s, 0, 0}), t.push_back({s, 1, 0}), l.push_back({0, s, 0}), r.push_back({1, s, 0});
    }
    auto patch = coonsPatch(test::curveThrough(b), test::curveThrough(r), test::curveThrough(t), test::curveThrough(l), 1e-12);
    REQUIRE(patch.ok());
    return *patch;
}

}  // namespace

TEST_CASE("interior fit: a flat patch takes the shape of scattered points, boundary untouched", "[model][surface-fit]") {
    const Surface<double> flat = flatSquare();
    std::vector<glm::dvec3> points, normals;
    for (int i = 1; i < 30; ++i)
        for (int j = 1; j < 30; ++j) {
            const double x = i / 30.0, y = j / 30.0;
            points.push_back({x, y, bump(x, y)});
            normals.push_back({0, 0, 1});
        }
    points.push_back({0.5, 0.5, -5.0});  // too far: not part of the region
    normals.push_back({0, 0, 1});
    points.push_back({0.4, 0.4, 0.1});  // facing away: not part of the region
    normals.push_back({0, 0, -1});
    auto fit = fitSurfaceInterior(flat, points, normals);
    REQUIRE(fit.ok());
    CHECK(fit->fitted);
    CHECK(fit->pointsUsed == 29 * 29);
    CHECK(fit->rmsBefore > 0.1);
    CHECK(fit->rmsAfter < 0.01);
    CHECK(std::abs(surfacePoint(fit->surface, 0.5, 0.5).z - 0.3) < 0.02);
    for (int i = 0; i < flat.rows; ++i) {
        CHECK(fit->surface.at(i, 0) == flat.at(i, 0));
        CHECK(fit->surface.at(i, flat.cols - 1) == flat.at(i, flat.cols - 1));
    }
    for (int j = 0; j < flat.cols; ++j) {
        CHECK(fit->surface.at(0, j) == flat.at(0, j));
        CHECK(fit->surface.at(flat.rows - 1, j) == flat.at(flat.rows - 1, j));
    }
}

TEST_CASE("interior fit: too few points leave the surface as it is", "[model][surface-fit]") {
    const Surface<double> flat = flatSquare();
    const std::vector<glm::dvec3> points = {{0.5, 0.5, 0.2}}, normals = {{0, 0, 1}};
    auto fit = fitSurfaceInterior(flat, points, normals);
    REQUIRE(fit.ok());
    CHECK(!fit->fitted);
    CHECK(fit->pointsUsed == 1);
    CHECK(fit->surface.controlPoints == flat.controlPoints);
    CHECK(!fitSurfaceInterior(flat, points, std::vector<glm::dvec3>{}).ok());
}
