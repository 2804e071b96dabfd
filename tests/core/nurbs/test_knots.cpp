#include "core/nurbs/knots.h"

#include <catch2/catch.hpp>

#include <limits>

using namespace mf;

namespace {
// The NURBS Book Example 2.3 / Figure 2.6: degree 2, 8 control points.
const std::vector<double> kExample23 = {0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5};

bool mentions(const Status& s, const std::string& text) {
    return !s.ok() && s.message().find(text) != std::string::npos;
}
}  // namespace

TEST_CASE("valid knot vectors pass", "[nurbs][knots]") {
    CHECK(validateKnots<double>(kExample23, 2, 8).ok());
    CHECK(validateKnots<double>(clampedUniformKnots<double>(8, 3), 3, 8).ok());
    // Unclamped uniform knots are valid too.
    CHECK(validateKnots<double>(std::vector<double>{0, 1, 2, 3, 4, 5, 6, 7}, 3, 4).ok());
}

TEST_CASE("each broken rule is named", "[nurbs][knots]") {
    CHECK(mentions(validateKnots<double>(kExample23, 0, 8), "degree 0 is not supported"));
    CHECK(mentions(validateKnots<double>(kExample23, 9, 8), "degree 9 is not supported"));
    CHECK(mentions(validateKnots<double>(std::vector<double>{0, 0, 1, 1}, 2, 2), "too few for degree 2"));
    CHECK(
        mentions(validateKnots<double>(kExample23, 2, 7), "11 knots given, but 7 control points of degree 2 need 10"));

    auto nan = kExample23;
    nan[4] = std::numeric_limits<double>::quiet_NaN();
    CHECK(mentions(validateKnots<double>(nan, 2, 8), "knot 4 is not finite"));
    auto inf = kExample23;
    inf[10] = std::numeric_limits<double>::infinity();
    CHECK(mentions(validateKnots<double>(inf, 2, 8), "knot 10 is not finite"));

    auto decreasing = kExample23;
    decreasing[5] = 1.5;
    CHECK(mentions(validateKnots<double>(decreasing, 2, 8), "knot 5 (1.5) is less than knot 4 (2)"));

    CHECK(mentions(validateKnots<double>(std::vector<double>{1, 1, 1, 1, 1, 1}, 2, 3), "is empty"));

    // Interior multiplicity 3 > degree 2 would break the curve.
    CHECK(mentions(validateKnots<double>(std::vector<double>{0, 0, 0, 2, 2, 2, 5, 5, 5}, 2, 6),
                   "knot value 2 (knots 3 to 5) has multiplicity 3, more than 2 (the degree) inside the domain"));
    // End multiplicity degree + 2.
    CHECK(
        mentions(validateKnots<double>(std::vector<double>{0, 0, 0, 0, 1, 2, 2, 2}, 2, 5), "more than 3 (degree + 1)"));
}

TEST_CASE("span search matches The NURBS Book and is exact at both ends", "[nurbs][knots]") {
    const std::span<const double> u(kExample23);
    CHECK(findSpan(u, 2, 2.5) == 4);  // Example 2.3
    CHECK(findSpan(u, 2, 0.0) == 2);  // start of the domain
    CHECK(findSpan(u, 2, 0.5) == 2);
    CHECK(findSpan(u, 2, 1.0) == 3);  // at a knot: the span it starts
    CHECK(findSpan(u, 2, 4.0) == 7);  // double knot 4: the span after it
    CHECK(findSpan(u, 2, 4.999) == 7);
    CHECK(findSpan(u, 2, 5.0) == 7);   // u equal to the last knot: the last non-empty span
    CHECK(findSpan(u, 2, 7.0) == 7);   // beyond the end clamps
    CHECK(findSpan(u, 2, -1.0) == 2);  // before the start clamps
    const int nanSpan = findSpan(u, 2, std::numeric_limits<double>::quiet_NaN());
    CHECK((nanSpan >= 2 && nanSpan <= 7));  // NaN never indexes outside the vector

    // Every span of a knot vector with a repeated interior knot at its end value.
    const std::vector<double> k = {0, 0, 0, 0, 0.5, 0.5, 1, 1, 1, 1};
    CHECK(findSpan<double>(k, 3, 0.5) == 5);
    CHECK(findSpan<double>(k, 3, 0.49) == 3);
    CHECK(findSpan<double>(k, 3, 1.0) == 5);
}

TEST_CASE("clamped uniform knots", "[nurbs][knots]") {
    const auto k = clampedUniformKnots<double>(8, 3);
    const std::vector<double> expected = {0, 0, 0, 0, 0.2, 0.4, 0.6, 0.8, 1, 1, 1, 1};
    REQUIRE(k.size() == expected.size());
    for (size_t i = 0; i < k.size(); ++i) CHECK(k[i] == Approx(expected[i]).margin(1e-15));
    CHECK(knotMultiplicity<double>(k, 0.0) == 4);
    CHECK(knotMultiplicity<double>(k, 0.4) == 1);
    CHECK(knotMultiplicity<double>(k, 0.3) == 0);
}

TEST_CASE("the forward span scan from a known interval agrees with the search", "[nurbs][knots]") {
    const std::vector<double> k = {0, 0, 0, 0, 0.2, 0.5, 0.5, 0.7, 1, 1, 1, 1};  // cubic, 8 control points
    for (int start = 3; start <= 7; ++start) {
        if (!(k[static_cast<size_t>(start)] < k[static_cast<size_t>(start + 1)])) continue;  // empty interval
        const double a = k[static_cast<size_t>(start)], b = k[static_cast<size_t>(start + 1)];
        for (double u : {a, 0.5 * (a + b), b}) CHECK(findSpanFrom<double>(k, 3, start, u) == findSpan<double>(k, 3, u));
    }
}
