#include "core/nurbs/degree_elevation.h"
#include "tests/support/random_shapes.h"

#include <catch2/catch.hpp>

using namespace mf;

TEST_CASE("degree elevation to cubic keeps the shape", "[nurbs][degree-elevation]") {
    std::mt19937 rng(31);
    for (int degree = 1; degree <= 3; ++degree)
        for (int trial = 0; trial < 5; ++trial) {
            const Curve<double> c = test::randomCurve(rng, degree, degree + 1 + trial * 2);
            auto cubic = elevateDegree(c, 3);
            REQUIRE(cubic.ok());
            CHECK(cubic->degree == 3);
            CHECK(validateCurve(*cubic).ok());
            double worst = 0;
            for (double u : test::sampleParameters(c.knots, 0, 1, 301))
                worst = std::max(worst, glm::length(curvePoint(c, u) - curvePoint(*cubic, u)));
            CHECK(worst < 1e-12);
            // Every distinct knot gains 3 - degree in multiplicity.
            for (double k : c.knots)
                CHECK(knotMultiplicity<double>(cubic->knots, k) == knotMultiplicity<double>(c.knots, k) + 3 - degree);
        }
}

TEST_CASE("a line becomes a cubic with evenly spaced control points", "[nurbs][degree-elevation]") {
    Curve<double> line;
    line.degree = 1;
    line.knots = {0, 0, 1, 1};
    line.controlPoints = {homogeneous(Vec3<double>(0, 0, 0), 1.0), homogeneous(Vec3<double>(3, 6, 9), 1.0)};
    auto cubic = elevateDegree(line, 3);
    REQUIRE(cubic.ok());
    REQUIRE(cubic->numControlPoints() == 4);
    for (int i = 0; i < 4; ++i)
        CHECK(glm::length(cartesian(cubic->controlPoints[static_cast<size_t>(i)]) - Vec3<double>(i, 2 * i, 3 * i)) <
              1e-13);
}

TEST_CASE("an elevated rational circle stays on the unit circle", "[nurbs][degree-elevation]") {
    Curve<double> arc;  // quarter circle, rational quadratic
    arc.degree = 2;
    arc.knots = {0, 0, 0, 1, 1, 1};
    arc.controlPoints = {homogeneous(Vec3<double>(1, 0, 0), 1.0), homogeneous(Vec3<double>(1, 1, 0), std::sqrt(0.5)),
                         homogeneous(Vec3<double>(0, 1, 0), 1.0)};
    auto cubic = elevateDegree(arc, 3);
    REQUIRE(cubic.ok());
    for (int i = 0; i <= 100; ++i) CHECK(glm::length(curvePoint(*cubic, i / 100.0)) == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("degree elevation refuses what it cannot do", "[nurbs][degree-elevation]") {
    std::mt19937 rng(32);
    const Curve<double> c = test::randomCurve(rng, 3, 5);
    CHECK(elevateDegree(c, 2).error().message.find("cannot elevate degree 3 to 2") == 0);
    CHECK(elevateDegree(c, 3).ok());
    Curve<double> unclamped = c;
    unclamped.knots = {0, 1, 2, 3, 4, 5, 6, 7, 8};
    CHECK(elevateDegree(unclamped, 4).error().message == "degree elevation needs a clamped knot vector");
    Curve<double> broken = c;
    broken.controlPoints[1].w = 0;
    CHECK(!elevateDegree(broken, 4).ok());
}
