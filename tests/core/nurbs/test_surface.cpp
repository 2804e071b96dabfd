#include "core/nurbs/surface.h"
#include "tests/support/random_shapes.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mf;

namespace {

// Bilinear patch through four corners: S(u,v) = (1-u)(1-v) P00 + (1-u) v P01 + u (1-v) P10 + u v P11.
Surface<double> bilinear(const Vec3<double> (&p)[2][2]) {
    Surface<double> s;
    s.degreeU = s.degreeV = 1;
    s.rows = s.cols = 2;
    s.knotsU = s.knotsV = {0, 0, 1, 1};
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) s.controlPoints.push_back(homogeneous(p[i][j], 1.0));
    return s;
}

// A quarter of the unit cylinder: u runs counter-clockwise from (1,0) to (0,1) (rational quadratic
// arc, middle weight sqrt(2)/2), v along +z from 0 to height.
Surface<double> cylinderQuarter(double height) {
    Surface<double> s;
    s.degreeU = 2;
    s.degreeV = 1;
    s.rows = 3;
    s.cols = 2;
    s.knotsU = {0, 0, 0, 1, 1, 1};
    s.knotsV = {0, 0, 1, 1};
    const Vec3<double> arc[3] = {{1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    const double w[3] = {1, std::sqrt(0.5), 1};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 2; ++j)
            s.controlPoints.push_back(homogeneous(arc[i] + Vec3<double>(0, 0, height * j), w[i]));
    return s;
}

}  // namespace

TEST_CASE("bilinear patch: points, derivatives and normals in closed form", "[nurbs][surface]") {
    const Vec3<double> p[2][2] = {{{0, 0, 0}, {0, 2, 1}}, {{3, 0, -1}, {2, 3, 2}}};
    const Surface<double> s = bilinear(p);
    REQUIRE(validateSurface(s).ok());
    for (double u : {0.0, 0.25, 0.6, 1.0})
        for (double v : {0.0, 0.3, 0.5, 1.0}) {
            const Vec3<double> expected =
                (1 - u) * (1 - v) * p[0][0] + (1 - u) * v * p[0][1] + u * (1 - v) * p[1][0] + u * v * p[1][1];
            const Vec3<double> su = (1 - v) * (p[1][0] - p[0][0]) + v * (p[1][1] - p[0][1]);
            const Vec3<double> sv = (1 - u) * (p[0][1] - p[0][0]) + u * (p[1][1] - p[1][0]);
            const Vec3<double> suv = p[1][1] - p[1][0] - p[0][1] + p[0][0];
            const auto d = surfaceDerivatives(s, u, v, 2);
            CHECK(glm::length(d[0][0] - expected) < 1e-14);
            CHECK(glm::length(d[1][0] - su) < 1e-14);
            CHECK(glm::length(d[0][1] - sv) < 1e-14);
            CHECK(glm::length(d[1][1] - suv) < 1e-14);
            CHECK(glm::length(d[2][0]) < 1e-14);
            CHECK(glm::length(d[0][2]) < 1e-14);
            CHECK(glm::length(surfaceNormal(s, u, v) - glm::normalize(glm::cross(su, sv))) < 1e-14);
        }
}

TEST_CASE("tangent-plane convention: N = dS/du x dS/dv, +z for S = (u, v, 0)", "[nurbs][surface]") {
    const Vec3<double> p[2][2] = {{{0, 0, 0}, {0, 1, 0}}, {{1, 0, 0}, {1, 1, 0}}};
    const Surface<double> s = bilinear(p);
    CHECK(glm::length(surfaceNormal(s, 0.3, 0.7) - Vec3<double>(0, 0, 1)) < 1e-15);
}

TEST_CASE("rational cylinder patch: exact radius, radial outward normals", "[nurbs][surface]") {
    const Surface<double> s = cylinderQuarter(2.0);
    REQUIRE(validateSurface(s).ok());
    for (int i = 0; i <= 20; ++i)
        for (int j = 0; j <= 4; ++j) {
            const double u = i / 20.0, v = j / 4.0;
            const Vec3<double> point = surfacePoint(s, u, v);
            CHECK(std::hypot(point.x, point.y) == Approx(1.0).epsilon(1e-12));
            CHECK(point.z == Approx(2.0 * v).margin(1e-15));
            const Vec3<double> n = surfaceNormal(s, u, v);
            CHECK(glm::length(n - Vec3<double>(point.x, point.y, 0)) < 1e-12);
            // Second derivative in u: curvature 1 of the circle.
            const auto d = surfaceDerivatives(s, u, v, 2);
            const double speed = glm::length(d[1][0]);
            CHECK(glm::length(glm::cross(d[1][0], d[2][0])) / (speed * speed * speed) == Approx(1.0).epsilon(1e-10));
        }
}

TEST_CASE("surface derivatives match finite differences", "[nurbs][surface]") {
    std::mt19937 rng(5);
    const Surface<double> s = test::randomSurface(rng, 3, 2, 6, 5);
    REQUIRE(validateSurface(s).ok());
    const double h = 1e-5;
    for (double u : {0.17, 0.52, 0.83})
        for (double v : {-0.6, 0.4, 1.7}) {
            const auto d = surfaceDerivatives(s, u, v, 2);
            const auto du0 = surfaceDerivatives(s, u - h, v, 1), du1 = surfaceDerivatives(s, u + h, v, 1);
            const auto dv0 = surfaceDerivatives(s, u, v - h, 1), dv1 = surfaceDerivatives(s, u, v + h, 1);
            const Vec3<double> fdU = (du1[0][0] - du0[0][0]) / (2 * h), fdV = (dv1[0][0] - dv0[0][0]) / (2 * h);
            const Vec3<double> fdUU = (du1[1][0] - du0[1][0]) / (2 * h), fdUV = (du1[0][1] - du0[0][1]) / (2 * h);
            const Vec3<double> fdVV = (dv1[0][1] - dv0[0][1]) / (2 * h);
            const double scale = 1 + glm::length(d[1][0]) + glm::length(d[0][1]);
            CHECK(glm::length(d[1][0] - fdU) < 1e-5 * scale);
            CHECK(glm::length(d[0][1] - fdV) < 1e-5 * scale);
            CHECK(glm::length(d[2][0] - fdUU) < 1e-3 * (scale + glm::length(d[2][0])));
            CHECK(glm::length(d[1][1] - fdUV) < 1e-3 * (scale + glm::length(d[1][1])));
            CHECK(glm::length(d[0][2] - fdVV) < 1e-3 * (scale + glm::length(d[0][2])));
        }
}

TEST_CASE("a collapsed edge still has a unit normal, its limit", "[nurbs][surface]") {
    // A flat triangle in z = 0: row u = 0 collapses to one point, so dS/dv vanishes there.
    const Vec3<double> p[2][2] = {{{0, 0, 0}, {0, 0, 0}}, {{1, -1, 0}, {1, 1, 0}}};
    const Surface<double> s = bilinear(p);
    for (double v : {0.0, 0.5, 1.0}) CHECK(glm::length(surfaceNormal(s, 0.0, v) - Vec3<double>(0, 0, 1)) < 1e-12);
}

TEST_CASE("invalid surfaces are rejected with the reason", "[nurbs][surface]") {
    Surface<double> s = cylinderQuarter(1.0);
    s.at(1, 1).w = -0.5;
    CHECK(validateSurface(s).message() == "control point (1,1) has weight -0.5: weights must be finite and > 0");
    s = cylinderQuarter(1.0);
    s.controlPoints.pop_back();
    CHECK(validateSurface(s).message() == "the control net holds 5 points, not rows x cols = 3 x 2");
    s = cylinderQuarter(1.0);
    s.knotsV = {0, 1, 0, 1};
    CHECK(validateSurface(s).message().find("v knots: knot 2 (0) is less than knot 1 (1)") == 0);
}
