#include "core/nurbs/knot_ops.h"
#include "tests/support/random_shapes.h"

#include <catch2/catch.hpp>

using namespace mf;

namespace {

double maxDistance(const Curve<double>& a, const Curve<double>& b, double start, double end) {
    double worst = 0;
    for (double u : test::sampleParameters(b.knots, start, end, 257))
        worst = std::max(worst, glm::length(curvePoint(a, u) - curvePoint(b, u)));
    return worst;
}

}  // namespace

TEST_CASE("single and repeated knot insertion leave the curve unchanged", "[nurbs][knot-ops]") {
    std::mt19937 rng(21);
    for (int degree = 1; degree <= 5; ++degree)
        for (int trial = 0; trial < 5; ++trial) {
            const Curve<double> c = test::randomCurve(rng, degree, degree + 4);
            std::uniform_real_distribution<double> inside(0.01, 0.99);
            const double u = inside(rng);
            const int existing = knotMultiplicity<double>(c.knots, u);
            for (int times = 1; times + existing <= degree; ++times) {
                auto inserted = insertKnot(c, u, times);
                REQUIRE(inserted.ok());
                CHECK(inserted->numControlPoints() == c.numControlPoints() + times);
                CHECK(knotMultiplicity<double>(inserted->knots, u) == existing + times);
                CHECK(validateCurve(*inserted).ok());
                CHECK(maxDistance(c, *inserted, 0, 1) < 1e-12);
            }
        }
}

TEST_CASE("inserting an existing knot and The NURBS Book Example 5.1 count", "[nurbs][knot-ops]") {
    // Cubic, U = {0,0,0,0,1,2,3,4,5,5,5,5}, insert u = 5/2 (Example 5.1): 8 -> 9 control points,
    // only P_3..P_5 change, into Q_3..Q_6 (The NURBS Book Figure 5.3).
    std::mt19937 rng(4);
    Curve<double> c;
    c.degree = 3;
    c.knots = {0, 0, 0, 0, 1, 2, 3, 4, 5, 5, 5, 5};
    for (int i = 0; i < 8; ++i) c.controlPoints.push_back(test::randomControlPoint(rng, true));
    auto q = insertKnot(c, 2.5);
    REQUIRE(q.ok());
    REQUIRE(q->numControlPoints() == 9);
    for (int i = 0; i <= 2; ++i)
        CHECK(q->controlPoints[static_cast<size_t>(i)] == c.controlPoints[static_cast<size_t>(i)]);
    for (int i = 7; i <= 8; ++i)
        CHECK(q->controlPoints[static_cast<size_t>(i)] == c.controlPoints[static_cast<size_t>(i - 1)]);
    // alpha_4 = (5/2 - 1) / 3 = 1/2: Q_4 = (P_3 + P_4) / 2 (eq. 5.15).
    CHECK(glm::length(q->controlPoints[4] - (c.controlPoints[3] + c.controlPoints[4]) * 0.5) < 1e-15);
    CHECK(maxDistance(c, *q, 0, 5) < 1e-12);
    // Inserting the existing knot 2 once more is fine; three times in all is the degree.
    CHECK(insertKnot(c, 2.0, 2).ok());
    CHECK(insertKnot(c, 2.0, 3).error().message.find("multiplicity 4, more than the degree 3") != std::string::npos);
}

TEST_CASE("knot refinement inserts many knots at once without moving the curve", "[nurbs][knot-ops]") {
    std::mt19937 rng(22);
    for (int degree = 1; degree <= 4; ++degree) {
        const Curve<double> c = test::randomCurve(rng, degree, degree + 6, true, -2.0, 3.0);
        std::vector<double> x;
        std::uniform_real_distribution<double> inside(-1.99, 2.99);
        for (int i = 0; i < 12; ++i) x.push_back(inside(rng));
        std::sort(x.begin(), x.end());
        auto refined = refineKnots<double>(c, x);
        REQUIRE(refined.ok());
        CHECK(refined->numControlPoints() == c.numControlPoints() + 12);
        CHECK(validateCurve(*refined).ok());
        CHECK(maxDistance(c, *refined, -2, 3) < 1e-12);
        // Refinement equals repeated single insertion.
        Curve<double> oneByOne = c;
        for (double u : x) oneByOne = *insertKnot(oneByOne, u);
        for (size_t i = 0; i < refined->controlPoints.size(); ++i)
            CHECK(glm::length(refined->controlPoints[i] - oneByOne.controlPoints[i]) < 1e-12);
    }
}

TEST_CASE("knot operations refuse invalid curves instead of reading past them", "[nurbs][knot-ops]") {
    std::mt19937 rng(27);
    Curve<double> c = test::randomCurve(rng, 3, 6);
    c.knots.resize(3);
    const std::vector<double> x = {0.5};
    CHECK(refineKnots<double>(c, x).error().message.find("3 knots given") == 0);
    CHECK(insertKnot(c, 0.5).error().message.find("3 knots given") == 0);
    CHECK(splitCurve(c, 0.5).error().message.find("3 knots given") == 0);
    Surface<double> s = test::randomSurface(rng, 3, 3, 5, 5);
    s.controlPoints.pop_back();
    CHECK(refineSurfaceKnots<double>(s, Direction::U, x).error().message.find("the control net holds 24") == 0);
}

TEST_CASE("bad knots to insert are refused", "[nurbs][knot-ops]") {
    std::mt19937 rng(23);
    const Curve<double> c = test::randomCurve(rng, 3, 6);
    CHECK(insertKnot(c, 1.0).error().message == "knot to insert 1 is not inside the domain (0, 1)");
    CHECK(insertKnot(c, -0.5).error().message == "knot to insert -0.5 is not inside the domain (0, 1)");
    CHECK(insertKnot(c, std::nan("")).error().message == "knot to insert 0 is not finite");
    CHECK(insertKnot(c, 0.5, 0).error().message.find("at least once") != std::string::npos);
    CHECK(insertKnot(c, 0.5, 4).error().message.find("exceeds the degree 3") != std::string::npos);
    const std::vector<double> unsorted = {0.6, 0.3};
    CHECK(refineKnots<double>(c, unsorted).error().message == "knots to insert must be sorted in non-decreasing order");
}

TEST_CASE("splitting a curve gives two pieces that trace it", "[nurbs][knot-ops]") {
    std::mt19937 rng(24);
    for (int degree = 1; degree <= 4; ++degree) {
        const Curve<double> c = test::randomCurve(rng, degree, degree + 5);
        for (double at : {0.3, c.knots[static_cast<size_t>(degree + 1)]}) {
            auto pieces = splitCurve(c, at);
            REQUIRE(pieces.ok());
            const auto& [left, right] = *pieces;
            CHECK(validateCurve(left).ok());
            CHECK(validateCurve(right).ok());
            CHECK(left.domainEnd() == at);
            CHECK(right.domainStart() == at);
            CHECK(maxDistance(c, left, 0, at) < 1e-12);
            CHECK(maxDistance(c, right, at, 1) < 1e-12);
            CHECK(glm::length(cartesian(left.controlPoints.back()) - curvePoint(c, at)) < 1e-12);
            CHECK(left.controlPoints.back() == right.controlPoints.front());
        }
    }
    const Curve<double> c = test::randomCurve(rng, 3, 5);
    CHECK(!splitCurve(c, 0.0).ok());
    CHECK(!splitCurve(c, 1.0).ok());
}

TEST_CASE("merging knot vectors keeps the larger multiplicity", "[nurbs][knot-ops]") {
    const std::vector<double> a = {0, 0, 0, 0, 0.3, 0.5, 0.5, 1, 1, 1, 1};
    const std::vector<double> b = {0, 0, 0, 0, 0.5, 0.7, 1, 1, 1, 1};
    const std::vector<double> expected = {0, 0, 0, 0, 0.3, 0.5, 0.5, 0.7, 1, 1, 1, 1};
    CHECK(mergeKnotVectors<double>(a, b) == expected);
    CHECK(missingKnots<double>(a, expected) == std::vector<double>{0.7});
    CHECK(missingKnots<double>(b, expected) == std::vector<double>{0.3, 0.5});
    // Values within the tolerance are one knot.
    const std::vector<double> c = {0, 0.3 + 1e-15, 1};
    CHECK(mergeKnotVectors<double>(std::vector<double>{0, 0.3, 1}, c, 1e-12).size() == 3);
}

TEST_CASE("reparameterisation maps the domain and keeps the shape", "[nurbs][knot-ops]") {
    std::mt19937 rng(25);
    const Curve<double> c = test::randomCurve(rng, 3, 7);
    const Curve<double> r = *reparameterise(c, 10.0, 14.0);
    CHECK(reparameterise(c, 1.0, 1.0).error().message == "cannot map a curve onto [1, 1]");
    CHECK(r.domainStart() == 10.0);
    CHECK(r.domainEnd() == 14.0);
    for (double u : {0.0, 0.2, 0.5, 0.9, 1.0}) CHECK(glm::length(curvePoint(c, u) - curvePoint(r, 10 + 4 * u)) < 1e-12);
}

TEST_CASE("surface knot refinement in u and in v keeps the surface", "[nurbs][knot-ops]") {
    std::mt19937 rng(26);
    const Surface<double> s = test::randomSurface(rng, 3, 2, 6, 5);
    const std::vector<double> xu = {0.1, 0.45, 0.45, 0.8}, xv = {-0.5, 0.0, 1.5};
    auto su = refineSurfaceKnots<double>(s, Direction::U, xu);
    REQUIRE(su.ok());
    auto suv = refineSurfaceKnots<double>(*su, Direction::V, xv);
    REQUIRE(suv.ok());
    CHECK(suv->rows == s.rows + 4);
    CHECK(suv->cols == s.cols + 3);
    CHECK(validateSurface(*suv).ok());
    double worst = 0;
    for (int i = 0; i <= 30; ++i)
        for (int j = 0; j <= 30; ++j) {
            const double u = i / 30.0, v = -1 + 3 * j / 30.0;
            worst = std::max(worst, glm::length(surfacePoint(s, u, v) - surfacePoint(*suv, u, v)));
        }
    CHECK(worst < 1e-12);
    const std::vector<double> outside = {1.5};
    CHECK(refineSurfaceKnots<double>(s, Direction::U, outside).error().message.find("u knot to insert 1.5") == 0);
}
