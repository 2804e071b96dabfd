#include "core/nurbs/interpolate.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace mf;

namespace {

std::vector<glm::dvec3> helixPoints(int count, std::mt19937& rng) {
    std::uniform_real_distribution<double> step(0.2, 1.0);
    std::vector<glm::dvec3> points;
    double a = 0;
    for (int k = 0; k < count; ++k, a += step(rng)) points.emplace_back(3 * std::cos(a), 2 * std::sin(a), 0.5 * a);
    return points;
}

const Parameterisation kParams[] = {Parameterisation::Uniform, Parameterisation::ChordLength,
                                    Parameterisation::Centripetal};
const EndCondition kEnds[] = {EndCondition::Thesis, EndCondition::Bessel, EndCondition::Natural,
                              EndCondition::Tangents};

}  // namespace

TEST_CASE("the curve passes through every data point, for every option", "[nurbs][interpolate]") {
    std::mt19937 rng(71);
    for (int count : {2, 3, 4, 5, 13, 40})
        for (Parameterisation param : kParams)
            for (EndCondition end : kEnds) {
                const auto points = helixPoints(count, rng);
                CurveFitOptions options{param, end, {1, 2, 3}, {-1, 0, 2}};
                auto fit = interpolateCurve(points, options);
                REQUIRE(fit.ok());
                const Curve<double>& c = fit->curve;
                CHECK(c.degree == 3);
                CHECK(c.numControlPoints() == count + 2);
                CHECK(c.knots.size() == static_cast<size_t>(count + 6));
                CHECK(validateCurve(c).ok());
                CHECK(fit->maxResidual < 1e-9);
                for (size_t k = 0; k < points.size(); ++k)
                    CHECK(glm::length(curvePoint(c, fit->parameters[k]) - points[k]) < 1e-9);
                // Knots: 4 zeros, the interior parameters, 4 ones.
                for (int k = 1; k < count - 1; ++k)
                    CHECK(c.knots[static_cast<size_t>(k + 3)] == fit->parameters[static_cast<size_t>(k)]);
                CHECK(c.knots[3] == 0.0);
                CHECK(c.knots[c.knots.size() - 4] == 1.0);
            }
}

TEST_CASE("parameterisations follow eqs. 5.2-5.4", "[nurbs][interpolate]") {
    const std::vector<glm::dvec3> points = {{0, 0, 0}, {1, 0, 0}, {1, 4, 0}, {1, 4, 9}};  // segments 1, 4, 9
    auto uniform = parameterise(points, Parameterisation::Uniform);
    auto chord = parameterise(points, Parameterisation::ChordLength);
    auto centripetal = parameterise(points, Parameterisation::Centripetal);
    const double u[] = {0, 1.0 / 3, 2.0 / 3, 1}, c[] = {0, 1.0 / 14, 5.0 / 14, 1}, s[] = {0, 1.0 / 6, 3.0 / 6, 1};
    for (int k = 0; k < 4; ++k) {
        CHECK((*uniform)[k] == Approx(u[k]).margin(1e-15));
        CHECK((*chord)[k] == Approx(c[k]).margin(1e-15));
        CHECK((*centripetal)[k] == Approx(s[k]).margin(1e-15));
    }
}

TEST_CASE("end conditions hold", "[nurbs][interpolate]") {
    std::mt19937 rng(72);
    const auto points = helixPoints(9, rng);
    SECTION("thesis: first and last control points duplicated, zero end derivatives") {
        auto fit = interpolateCurve(points, {Parameterisation::ChordLength, EndCondition::Thesis});
        const auto& p = fit->curve.controlPoints;
        CHECK(glm::length(p[1] - p[0]) < 1e-12);
        CHECK(glm::length(p[p.size() - 2] - p.back()) < 1e-12);
        CHECK(glm::length(curveDerivatives(fit->curve, 0.0, 1)[1]) < 1e-10);
        CHECK(glm::length(curveDerivatives(fit->curve, 1.0, 1)[1]) < 1e-10);
    }
    SECTION("tangents: the given end derivatives are reproduced") {
        const glm::dvec3 t0(4, -2, 1), t1(0, 3, 7);
        auto fit = interpolateCurve(points, {Parameterisation::Centripetal, EndCondition::Tangents, t0, t1});
        CHECK(glm::length(curveDerivatives(fit->curve, 0.0, 1)[1] - t0) < 1e-10);
        CHECK(glm::length(curveDerivatives(fit->curve, 1.0, 1)[1] - t1) < 1e-10);
    }
    SECTION("natural: zero second derivatives at the ends") {
        auto fit = interpolateCurve(points, {Parameterisation::ChordLength, EndCondition::Natural});
        CHECK(glm::length(curveDerivatives(fit->curve, 0.0, 2)[2]) < 1e-8);
        CHECK(glm::length(curveDerivatives(fit->curve, 1.0, 2)[2]) < 1e-8);
    }
    SECTION("bessel: end derivatives of the parabola through the end points") {
        auto fit = interpolateCurve(points, {Parameterisation::ChordLength, EndCondition::Bessel});
        const auto& t = fit->parameters;
        // Parabola through (t0, q0), (t1, q1), (t2, q2), differentiated at t0.
        const double a = t[0], b = t[1], c = t[2];
        const glm::dvec3 expected = points[0] * ((2 * a - b - c) / ((a - b) * (a - c))) +
                                    points[1] * ((a - c) / ((b - a) * (b - c))) +
                                    points[2] * ((a - b) / ((c - a) * (c - b)));
        CHECK(glm::length(curveDerivatives(fit->curve, 0.0, 1)[1] - expected) < 1e-9);
        // Unlike thesis, the end is not flat.
        CHECK(glm::length(curveDerivatives(fit->curve, 0.0, 1)[1]) > 1);
    }
}

TEST_CASE("a curve sampled from a known cubic is reproduced", "[nurbs][interpolate]") {
    // C(t) = a + b t + c t^2 + d t^3, sampled at t = k/8 (uniform parameters), exact end derivatives.
    const glm::dvec3 a(1, -2, 0.5), b(3, 1, -4), c(-2, 5, 1), d(0.7, -3, 2);
    auto cubic = [&](double t) { return a + t * (b + t * (c + t * d)); };
    auto cubicDerivative = [&](double t) { return b + t * (2.0 * c + 3 * t * d); };
    std::vector<glm::dvec3> points;
    for (int k = 0; k <= 8; ++k) points.push_back(cubic(k / 8.0));
    auto fit = interpolateCurve(
        points, {Parameterisation::Uniform, EndCondition::Tangents, cubicDerivative(0), cubicDerivative(1)});
    REQUIRE(fit.ok());
    for (int i = 0; i <= 100; ++i) CHECK(glm::length(curvePoint(fit->curve, i / 100.0) - cubic(i / 100.0)) < 1e-12);
}

TEST_CASE("a very short segment is still interpolated (rows are equilibrated)", "[nurbs][interpolate]") {
    for (double e : {1e-5, 1e-8, 1e-11})
        for (EndCondition end : {EndCondition::Thesis, EndCondition::Bessel, EndCondition::Natural}) {
            const std::vector<glm::dvec3> points = {{0, 0, 0}, {e, 0, 0}, {1, e, 0}, {2, 0, 0}};
            auto fit = interpolateCurve(points, {Parameterisation::ChordLength, end});
            REQUIRE(fit.ok());
            CHECK(fit->maxResidual < 1e-12);
        }
}

TEST_CASE("bad data points give errors, not crashes", "[nurbs][interpolate]") {
    const std::vector<glm::dvec3> one = {{1, 2, 3}};
    CHECK(interpolateCurve(one).error().message == "at least 2 points are needed, got 1");
    CHECK(interpolateCurve(std::vector<glm::dvec3>{}).error().message == "at least 2 points are needed, got 0");
    const std::vector<glm::dvec3> repeated = {{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {2, 0, 0}};
    CHECK(interpolateCurve(repeated).error().message == "point 1 and point 2 coincide: consecutive points must differ");
    const std::vector<glm::dvec3> allSame = {{1, 1, 1}, {1, 1, 1}};
    CHECK(!interpolateCurve(allSame).ok());
    const std::vector<glm::dvec3> nan = {{0, 0, 0}, {std::nan(""), 0, 0}, {2, 0, 0}};
    CHECK(interpolateCurve(nan).error().message == "point 1 is not finite");
    const std::vector<glm::dvec3> ok = {{0, 0, 0}, {1, 0, 0}};
    CurveFitOptions badTangent{Parameterisation::ChordLength, EndCondition::Tangents, {INFINITY, 0, 0}, {1, 0, 0}};
    CHECK(interpolateCurve(ok, badTangent).error().message == "end derivative 0 is not finite");
}

TEST_CASE("the surface passes through every grid point", "[nurbs][interpolate]") {
    std::vector<std::vector<glm::dvec3>> grid;
    for (int i = 0; i < 6; ++i) {
        std::vector<glm::dvec3> row;
        for (int j = 0; j < 9; ++j) {
            const double x = j * (1 + 0.1 * i), y = i + 0.05 * j * j;
            row.emplace_back(x, y, std::sin(x) * std::cos(y));
        }
        grid.push_back(row);
    }
    for (EndCondition end : {EndCondition::Thesis, EndCondition::Bessel, EndCondition::Natural}) {
        auto fit = interpolateSurface(grid, {Parameterisation::ChordLength, end});
        REQUIRE(fit.ok());
        const Surface<double>& s = fit->surface;
        CHECK(s.rows == 8);
        CHECK(s.cols == 11);
        CHECK(validateSurface(s).ok());
        CHECK(fit->maxResidual < 1e-9);
        for (size_t i = 0; i < grid.size(); ++i)
            for (size_t j = 0; j < grid[i].size(); ++j)
                CHECK(glm::length(surfacePoint(s, fit->parametersU[i], fit->parametersV[j]) - grid[i][j]) < 1e-9);
    }
}

TEST_CASE("planar data give a planar surface; a collapsed row is allowed", "[nurbs][interpolate]") {
    std::vector<std::vector<glm::dvec3>> grid;
    for (int i = 0; i < 5; ++i) {
        std::vector<glm::dvec3> row;
        for (int j = 0; j < 5; ++j) row.emplace_back(i * (j - 2.0), 2.0 * i, 0);  // row 0 collapses to the origin
        grid.push_back(row);
    }
    auto fit = interpolateSurface(grid);
    REQUIRE(fit.ok());
    for (int i = 0; i <= 20; ++i)
        for (int j = 0; j <= 20; ++j) CHECK(std::abs(surfacePoint(fit->surface, i / 20.0, j / 20.0).z) < 1e-14);
    CHECK(fit->maxResidual < 1e-9);
}

TEST_CASE("bad grids give errors", "[nurbs][interpolate]") {
    std::vector<std::vector<glm::dvec3>> grid = {{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{0, 1, 0}, {1, 1, 0}}};
    CHECK(interpolateSurface(grid).error().message == "grid row 1 has 2 points, row 0 has 3");
    grid[1].push_back({2, 1, NAN});
    CHECK(interpolateSurface(grid).error().message == "grid row 1 point 2 is not finite");
    grid[1][2].z = 0;
    CHECK(interpolateSurface(grid, {Parameterisation::ChordLength, EndCondition::Tangents})
              .error()
              .message.find("not tangents") != std::string::npos);
    CHECK(interpolateSurface(std::vector<std::vector<glm::dvec3>>{grid[0]}).error().message ==
          "a surface needs at least 2 rows of points, got 1");
    std::vector<std::vector<glm::dvec3>> columnsCoincide = {{{0, 0, 0}, {0, 0, 0}, {1, 0, 0}},
                                                            {{0, 1, 0}, {0, 1, 0}, {1, 1, 0}}};
    CHECK(interpolateSurface(columnsCoincide).error().message.find("grid columns 0 and 1 get the same parameter") == 0);
}

TEST_CASE("option names parse", "[nurbs][interpolate]") {
    CHECK(*parseParameterisation("centripetal") == Parameterisation::Centripetal);
    CHECK(*parseEndCondition("thesis") == EndCondition::Thesis);
    CHECK(parseEndCondition("flat").error().message.find("unknown end condition 'flat'") == 0);
}
