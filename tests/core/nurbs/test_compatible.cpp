#include "core/nurbs/compatible.h"
#include "tests/support/random_shapes.h"

#include <catch2/catch.hpp>

using namespace mf;

TEST_CASE("compatible curves share degree, domain and knots, shapes unchanged", "[nurbs][compatible]") {
    std::mt19937 rng(41);
    std::vector<Curve<double>> curves = {test::randomCurve(rng, 3, 7), test::randomCurve(rng, 2, 5, true, 2.0, 5.0),
                                         test::randomCurve(rng, 1, 4, false, -1.0, 0.0)};
    const std::vector<Curve<double>> original = curves;
    REQUIRE(makeCompatible<double>(curves).ok());
    for (size_t i = 0; i < curves.size(); ++i) {
        CHECK(curves[i].degree == 3);
        CHECK(curves[i].knots == curves[0].knots);
        CHECK(curves[i].numControlPoints() == curves[0].numControlPoints());
        CHECK(validateCurve(curves[i]).ok());
        const double a = original[i].domainStart(), b = original[i].domainEnd();
        double worst = 0;
        for (int k = 0; k <= 200; ++k) {
            const double s = k / 200.0;
            worst = std::max(worst, glm::length(curvePoint(original[i], a + (b - a) * s) - curvePoint(curves[i], s)));
        }
        CHECK(worst < 1e-12);
    }
}

TEST_CASE("making an invalid curve compatible names it", "[nurbs][compatible]") {
    std::mt19937 rng(42);
    std::vector<Curve<double>> curves = {test::randomCurve(rng, 3, 5), test::randomCurve(rng, 3, 6)};
    curves[1].controlPoints[2].w = -1;
    const Status s = makeCompatible<double>(curves);
    CHECK(s.message().find("curve 1: control point 2 has weight -1") == 0);
}

TEST_CASE("only clamped curves are made compatible", "[nurbs][compatible]") {
    std::mt19937 rng(43);
    std::vector<Curve<double>> curves = {test::randomCurve(rng, 3, 5), test::randomCurve(rng, 3, 6)};
    curves[1].knots = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};  // uniform, unclamped
    CHECK(makeCompatible<double>(curves).message().find("curve 1: compatible curves must be clamped") == 0);
}
