#include "core/nurbs/basis.h"
#include "core/nurbs/knots.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace mf;

TEST_CASE("basis values and derivatives of The NURBS Book Example 2.3", "[nurbs][basis]") {
    const std::vector<double> u = {0, 0, 0, 1, 2, 3, 4, 4, 5, 5, 5};
    const int span = findSpan<double>(u, 2, 2.5);
    REQUIRE(span == 4);
    BasisDerivs<double> d;
    basisDerivatives<double>(u, span, 2.5, 2, 2, d);
    // N_{2,2}(5/2) = 1/8, N_{3,2} = 6/8, N_{4,2} = 1/8 (eq. 2.6 and Figure 2.6).
    CHECK(d[0][0] == Approx(1.0 / 8).epsilon(1e-15));
    CHECK(d[0][1] == Approx(6.0 / 8).epsilon(1e-15));
    CHECK(d[0][2] == Approx(1.0 / 8).epsilon(1e-15));
    // On [2, 3]: N_2 = (3-u)^2/2, N_3 = -11/2 + 5u - u^2, N_4 = (u-2)^2/2.
    CHECK(d[1][0] == Approx(-0.5).epsilon(1e-15));
    CHECK(d[1][1] == Approx(0.0).margin(1e-15));
    CHECK(d[1][2] == Approx(0.5).epsilon(1e-15));
    CHECK(d[2][0] == Approx(1.0).epsilon(1e-15));
    CHECK(d[2][1] == Approx(-2.0).epsilon(1e-15));
    CHECK(d[2][2] == Approx(1.0).epsilon(1e-15));
}

TEST_CASE("on a Bezier knot vector the basis is Bernstein", "[nurbs][basis]") {
    const std::vector<double> u = {0, 0, 0, 0, 1, 1, 1, 1};
    for (double t : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0}) {
        BasisDerivs<double> d;
        basisDerivatives<double>(u, findSpan<double>(u, 3, t), t, 3, 2, d);
        const double s = 1 - t;
        const double b[4] = {s * s * s, 3 * t * s * s, 3 * t * t * s, t * t * t};
        const double db[4] = {-3 * s * s, 3 * s * s - 6 * t * s, 6 * t * s - 3 * t * t, 3 * t * t};
        const double ddb[4] = {6 * s, -12 * s + 6 * t, 6 * s - 12 * t, 6 * t};
        for (int j = 0; j < 4; ++j) {
            CHECK(d[0][j] == Approx(b[j]).margin(1e-15));
            CHECK(d[1][j] == Approx(db[j]).margin(1e-14));
            CHECK(d[2][j] == Approx(ddb[j]).margin(1e-13));
        }
    }
}

TEST_CASE("partition of unity, zero-sum derivatives, finite differences", "[nurbs][basis]") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int p = 1; p <= kMaxDegree; ++p) {
        std::vector<double> knots(static_cast<size_t>(p + 1), 0.0);
        double last = 0;
        for (int i = 0; i < 6; ++i) knots.push_back(last += 0.1 + unit(rng));
        knots.insert(knots.end(), static_cast<size_t>(p + 1), last += 0.1 + unit(rng));
        for (int trial = 0; trial < 50; ++trial) {
            const double t = last * unit(rng);
            const int span = findSpan<double>(knots, p, t);
            BasisDerivs<double> d;
            basisDerivatives<double>(knots, span, t, p, std::min(2, p), d);
            double sum = 0, dsum = 0;
            for (int j = 0; j <= p; ++j) {
                CHECK(d[0][j] >= -1e-15);
                sum += d[0][j];
                dsum += d[1][j];
            }
            CHECK(sum == Approx(1.0).epsilon(1e-14));
            CHECK(dsum == Approx(0.0).margin(1e-11));
            // Central difference of the values within the same span.
            const double h = 1e-6;
            if (t - h > knots[static_cast<size_t>(span)] && t + h < knots[static_cast<size_t>(span + 1)]) {
                BasisDerivs<double> lo, hi;
                basisDerivatives<double>(knots, span, t - h, p, 0, lo);
                basisDerivatives<double>(knots, span, t + h, p, 0, hi);
                for (int j = 0; j <= p; ++j) CHECK(d[1][j] == Approx((hi[0][j] - lo[0][j]) / (2 * h)).margin(1e-6));
            }
        }
    }
}

TEST_CASE("the cubic entry point shaders use equals the general basis", "[nurbs][basis]") {
    const std::vector<double> u = {0, 0, 0, 0, 0.2, 0.4, 0.4, 0.8, 1, 1, 1, 1};
    for (double t : {0.0, 0.1, 0.4, 0.55, 1.0}) {
        const int span = findSpan<double>(u, 3, t);
        double values[4], derivs[4];
        mfCubicBasis(span, t, u.data(), values, derivs);
        BasisDerivs<double> d;
        basisDerivatives<double>(u, span, t, 3, 1, d);
        for (int j = 0; j < 4; ++j) {
            CHECK(values[j] == d[0][j]);
            CHECK(derivs[j] == d[1][j]);
        }
    }
}
