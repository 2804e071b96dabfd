#include "core/nurbs/grid_eval.h"
#include "tests/support/random_shapes.h"

#include <catch2/catch.hpp>

using namespace mf;

namespace {

std::vector<double> gridParams(double start, double end, int count) {
    std::vector<double> t;
    for (int i = 0; i < count; ++i) t.push_back(start + (end - start) * i / (count - 1));
    return t;
}

double boxDiagonal(const std::vector<Vec3<double>>& points) {
    Vec3<double> lo = points[0], hi = points[0];
    for (const auto& p : points) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return glm::length(hi - lo);
}

}  // namespace

TEST_CASE("grid evaluation equals point-by-point evaluation", "[nurbs][grid-eval]") {
    std::mt19937 rng(51);
    for (int pu = 1; pu <= 3; ++pu)
        for (int pv = 1; pv <= 3; ++pv) {
            const Surface<double> s = test::randomSurface(rng, pu, pv, pu + 4, pv + 3);
            const auto us = gridParams(0, 1, 23), vs = gridParams(-1, 2, 17);
            auto e = SurfaceGridEvaluator<double>::create(s, us, vs);
            REQUIRE(e.ok());
            std::vector<Vec3<double>> positions(e->numPoints()), normals(e->numPoints()), positionsOnly(e->numPoints());
            REQUIRE(e->positionsNormals(positions, normals).ok());
            REQUIRE(e->positions(positionsOnly).ok());
            for (size_t i = 0; i < us.size(); ++i)
                for (size_t j = 0; j < vs.size(); ++j) {
                    const size_t k = i * vs.size() + j;
                    const Vec3<double> p = surfacePoint(s, us[i], vs[j]);
                    CHECK(glm::length(positions[k] - p) < 1e-13);
                    CHECK(glm::length(positionsOnly[k] - p) < 1e-13);
                    CHECK(glm::length(normals[k] - surfaceNormal(s, us[i], vs[j])) < 1e-11);
                }
        }
}

TEST_CASE("float grid evaluation is within 1e-5 of double, relative to the size", "[nurbs][grid-eval]") {
    std::mt19937 rng(52);
    const Surface<double> s = test::randomSurface(rng, 3, 3, 8, 8);
    const auto us = gridParams(0, 1, 64), vs = gridParams(-1, 2, 64);
    const std::vector<float> usf(us.begin(), us.end()), vsf(vs.begin(), vs.end());
    auto ed = SurfaceGridEvaluator<double>::create(s, us, vs);
    auto ef = SurfaceGridEvaluator<float>::create(castSurface<float>(s), usf, vsf);
    REQUIRE(ed.ok());
    REQUIRE(ef.ok());
    std::vector<Vec3<double>> pd(ed->numPoints()), nd(ed->numPoints());
    std::vector<Vec3<float>> pf(ef->numPoints()), nf(ef->numPoints());
    REQUIRE(ed->positionsNormals(pd, nd).ok());
    REQUIRE(ef->positionsNormals(pf, nf).ok());
    const double diagonal = boxDiagonal(pd);
    double worstPosition = 0, worstNormal = 0;
    for (size_t k = 0; k < pd.size(); ++k) {
        worstPosition = std::max(worstPosition, glm::length(Vec3<double>(pf[k]) - pd[k]) / diagonal);
        worstNormal = std::max(worstNormal, glm::length(Vec3<double>(nf[k]) - nd[k]));
    }
    CHECK(worstPosition < 1e-5);
    CHECK(worstNormal < 1e-4);
}

TEST_CASE("threads split the work without changing the result", "[nurbs][grid-eval]") {
    std::mt19937 rng(53);
    const Surface<double> s = test::randomSurface(rng, 3, 3, 7, 9);
    const auto us = gridParams(0, 1, 37), vs = gridParams(-1, 2, 29);
    auto e = SurfaceGridEvaluator<double>::create(s, us, vs);
    std::vector<Vec3<double>> p1(e->numPoints()), n1(e->numPoints()), p3(e->numPoints()), n3(e->numPoints());
    REQUIRE(e->positionsNormals(p1, n1, 1).ok());
    REQUIRE(e->positionsNormals(p3, n3, 3).ok());
    CHECK(p1 == p3);
    CHECK(n1 == n3);
}

TEST_CASE("editing control points re-evaluates with the same tables", "[nurbs][grid-eval]") {
    std::mt19937 rng(54);
    Surface<double> s = test::randomSurface(rng, 3, 3, 5, 5);
    const auto us = gridParams(0, 1, 9), vs = gridParams(-1, 2, 9);
    auto e = SurfaceGridEvaluator<double>::create(s, us, vs);
    s.at(2, 3) = homogeneous(Vec3<double>(5, 5, 5), 2.0);
    REQUIRE(e->setControlPoints(s.controlPoints).ok());
    std::vector<Vec3<double>> p(e->numPoints());
    REQUIRE(e->positions(p).ok());
    for (size_t i = 0; i < us.size(); ++i)
        for (size_t j = 0; j < vs.size(); ++j)
            CHECK(glm::length(p[i * vs.size() + j] - surfacePoint(s, us[i], vs[j])) < 1e-13);
    s.at(0, 0).w = 0;
    CHECK(e->setControlPoints(s.controlPoints).message().find("control point (0,0) has weight 0") == 0);
    s.controlPoints.pop_back();
    CHECK(!e->setControlPoints(s.controlPoints).ok());
}

TEST_CASE("degenerate normals on the grid follow the reference rule", "[nurbs][grid-eval]") {
    // A cubic patch whose first control row collapses to one point (a triangular patch).
    std::mt19937 rng(55);
    Surface<double> s = test::randomSurface(rng, 3, 3, 5, 5, false);
    for (int j = 0; j < s.cols; ++j) s.at(0, j) = s.at(0, 0);
    const auto us = gridParams(0, 1, 5), vs = gridParams(-1, 2, 7);
    auto e = SurfaceGridEvaluator<double>::create(s, us, vs);
    std::vector<Vec3<double>> p(e->numPoints()), n(e->numPoints());
    REQUIRE(e->positionsNormals(p, n).ok());
    for (size_t j = 0; j < vs.size(); ++j) {
        CHECK(glm::length(n[j]) == Approx(1.0).epsilon(1e-12));
        CHECK(glm::length(n[j] - surfaceNormal(s, 0.0, vs[j])) < 1e-12);
    }
}

TEST_CASE("unsorted, out-of-domain and single-line grids, more threads than rows", "[nurbs][grid-eval]") {
    std::mt19937 rng(57);
    const Surface<double> s = test::randomSurface(rng, 3, 3, 6, 6);
    const std::vector<double> us = {0.7, -0.5, 0.2, 1.0, 3.0}, vs = {1.9, -1.0, 5.0, 0.3, 0.31};
    for (auto [u, v] : {std::pair{us, vs}, {std::vector<double>{0.4}, vs}, {us, std::vector<double>{0.4}}}) {
        auto e = SurfaceGridEvaluator<double>::create(s, u, v);
        REQUIRE(e.ok());
        std::vector<Vec3<double>> p(e->numPoints()), n(e->numPoints());
        REQUIRE(e->positionsNormals(p, n, 8).ok());
        for (size_t i = 0; i < u.size(); ++i)
            for (size_t j = 0; j < v.size(); ++j) {
                // Outside the domain both clamp: S(3, 5) = S(1, 2).
                CHECK(glm::length(p[i * v.size() + j] - surfacePoint(s, u[i], v[j])) < 1e-13);
                CHECK(glm::length(n[i * v.size() + j] - surfaceNormal(s, u[i], v[j])) < 1e-11);
            }
    }
    CHECK(glm::length(surfacePoint(s, 3.0, 5.0) - surfacePoint(s, 1.0, 2.0)) == 0.0);
}

TEST_CASE("the grid evaluator refuses what it cannot evaluate", "[nurbs][grid-eval]") {
    std::mt19937 rng(56);
    const Surface<double> quartic = test::randomSurface(rng, 4, 3, 6, 5);
    const std::vector<double> t = {0, 0.5, 1};
    CHECK(SurfaceGridEvaluator<double>::create(quartic, t, t).error().message.find("degrees 1 to 3") !=
          std::string::npos);
    const Surface<double> s = test::randomSurface(rng, 3, 3, 5, 5);
    const std::vector<double> bad = {0, std::nan(""), 1};
    CHECK(SurfaceGridEvaluator<double>::create(s, bad, t).error().message == "a u grid parameter is not finite");
    Surface<double> broken = s;
    broken.knotsU[5] = -3;
    CHECK(!SurfaceGridEvaluator<double>::create(broken, t, t).ok());
    auto e = SurfaceGridEvaluator<double>::create(s, t, t);
    std::vector<Vec3<double>> small(8), enough(9);
    CHECK(e->positions(small).message() == "output holds 8 points, the grid has 9");
    CHECK(e->positionsNormals(enough, small).message() == "output holds 8 points, the grid has 9");
}
