#include "core/nurbs/curve.h"
#include "tests/support/random_shapes.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace mf;

namespace {

// The NURBS Book Example 7.1 style full circle: 9 control points on the unit square, rational
// quadratic, weights 1 and sqrt(2)/2.
Curve<double> unitCircle() {
    Curve<double> c;
    c.degree = 2;
    c.knots = {0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1};
    const double corners[9][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}, {1, 0}};
    for (int i = 0; i < 9; ++i)
        c.controlPoints.push_back(
            homogeneous(Vec3<double>(corners[i][0], corners[i][1], 0), i % 2 ? std::sqrt(0.5) : 1.0));
    return c;
}

}  // namespace

TEST_CASE("a rational quadratic circle has radius exactly 1 and curvature 1", "[nurbs][curve]") {
    const Curve<double> circle = unitCircle();
    REQUIRE(validateCurve(circle).ok());
    for (int i = 0; i <= 1000; ++i) {
        const double u = i / 1000.0;
        const auto d = curveDerivatives(circle, u, 2);
        CHECK(glm::length(d[0]) == Approx(1.0).epsilon(1e-12));
        CHECK(d[0].z == 0.0);
        CHECK(glm::dot(d[0], d[1]) == Approx(0.0).margin(1e-10));  // tangent is perpendicular to radius
        const double speed = glm::length(d[1]);
        const double curvature = glm::length(glm::cross(d[1], d[2])) / (speed * speed * speed);
        CHECK(curvature == Approx(1.0).epsilon(1e-10));
    }
    CHECK(glm::length(curvePoint(circle, 0.0) - Vec3<double>(1, 0, 0)) < 1e-15);
    CHECK(glm::length(curvePoint(circle, 0.25) - Vec3<double>(0, 1, 0)) < 1e-15);
    CHECK(glm::length(curvePoint(circle, 1.0) - Vec3<double>(1, 0, 0)) < 1e-15);  // exact at the last knot
}

TEST_CASE("curve derivatives match finite differences", "[nurbs][curve]") {
    std::mt19937 rng(11);
    for (int degree = 1; degree <= 4; ++degree) {
        const Curve<double> c = test::randomCurve(rng, degree, degree + 5);
        REQUIRE(validateCurve(c).ok());
        for (double u : {0.013, 0.21, 0.5, 0.77, 0.96}) {
            const double h = 1e-5;
            const auto d = curveDerivatives(c, u, 2);
            const auto lo = curveDerivatives(c, u - h, 1), hi = curveDerivatives(c, u + h, 1);
            // Skip parameters whose difference stencil straddles a knot (derivatives jump there).
            const int span = findSpan<double>(c.knots, degree, u);
            if (findSpan<double>(c.knots, degree, u - h) != span || findSpan<double>(c.knots, degree, u + h) != span)
                continue;
            for (int k = 0; k < 3; ++k) {
                CHECK(d[1][k] == Approx((hi[0][k] - lo[0][k]) / (2 * h)).margin(1e-5 * (1 + std::abs(d[1][k]))));
                if (degree >= 2)
                    CHECK(d[2][k] == Approx((hi[1][k] - lo[1][k]) / (2 * h)).margin(1e-4 * (1 + std::abs(d[2][k]))));
            }
        }
    }
}

TEST_CASE("a curve ends at its end control points when clamped", "[nurbs][curve]") {
    std::mt19937 rng(3);
    const Curve<double> c = test::randomCurve(rng, 3, 9);
    CHECK(glm::length(curvePoint(c, 0.0) - cartesian(c.controlPoints.front())) < 1e-15);
    CHECK(glm::length(curvePoint(c, 1.0) - cartesian(c.controlPoints.back())) < 1e-15);
}

TEST_CASE("invalid curves are rejected with the reason", "[nurbs][curve]") {
    Curve<double> c = unitCircle();
    c.controlPoints[3].w = 0;
    CHECK(validateCurve(c).message() == "control point 3 has weight 0: weights must be finite and > 0");
    c.controlPoints[3].w = -1;
    CHECK(validateCurve(c).message().find("control point 3 has weight -1") == 0);
    c = unitCircle();
    c.controlPoints[5].y = std::numeric_limits<double>::quiet_NaN();
    CHECK(validateCurve(c).message() == "control point 5 has a non-finite coordinate");
    c = unitCircle();
    c.controlPoints.pop_back();
    CHECK(validateCurve(c).message().find("12 knots given, but 8 control points") == 0);
}
