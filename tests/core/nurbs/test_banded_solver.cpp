#include "core/nurbs/banded_solver.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <random>

using namespace mf;

// Random banded matrices can be badly conditioned (random triangular ones notoriously so), so the
// test asserts what a stable solver guarantees: a tiny residual |A x - b|. Forward errors are
// checked on diagonally dominant matrices, whose condition number is small.
TEST_CASE("banded LU solves random banded systems", "[nurbs][banded-solver]") {
    std::mt19937 rng(61);
    std::uniform_real_distribution<double> value(-1.0, 1.0);
    for (int kl = 0; kl <= 3; ++kl)
        for (int ku = 0; ku <= 3; ++ku)
            for (bool dominant : {false, true}) {
                const int n = 40;
                BandedMatrix<double> a(n, kl, ku);
                std::vector<std::vector<double>> dense(n, std::vector<double>(n, 0.0));
                for (int i = 0; i < n; ++i)
                    for (int j = std::max(0, i - kl); j <= std::min(n - 1, i + ku); ++j)
                        dense[i][j] = a.at(i, j) = value(rng) + (dominant && i == j ? 8.0 : 0.0);
                std::vector<glm::dvec3> x(n), b(n, glm::dvec3(0.0));
                for (auto& xi : x) xi = glm::dvec3(value(rng), value(rng), value(rng));
                for (int i = 0; i < n; ++i)
                    for (int j = 0; j < n; ++j) b[i] += dense[i][j] * x[j];
                const std::vector<glm::dvec3> rhs = b;
                REQUIRE(a.factorise().ok());
                a.solve(std::span<glm::dvec3>(b));
                for (int i = 0; i < n; ++i) {
                    glm::dvec3 residual = -rhs[i];
                    for (int j = 0; j < n; ++j) residual += dense[i][j] * b[j];
                    CHECK(glm::length(residual) < 1e-12 * (1 + glm::length(rhs[i])));
                    if (dominant) CHECK(glm::length(b[i] - x[i]) < 1e-13);
                }
            }
}

TEST_CASE("partial pivoting handles a zero on the diagonal", "[nurbs][banded-solver]") {
    // [0 1; 1 0] x = [2; 3] -> x = [3; 2]
    BandedMatrix<double> a(2, 1, 1);
    a.at(0, 1) = 1;
    a.at(1, 0) = 1;
    REQUIRE(a.factorise().ok());
    std::vector<double> b = {2, 3};
    a.solve(std::span<double>(b));
    CHECK(b[0] == 3.0);
    CHECK(b[1] == 2.0);
}

TEST_CASE("a singular banded system is reported, not solved", "[nurbs][banded-solver]") {
    BandedMatrix<double> a(3, 1, 1);
    a.at(0, 0) = 1;
    a.at(0, 1) = 2;
    a.at(1, 0) = 2;
    a.at(1, 1) = 4;  // row 1 = 2 * row 0
    a.at(2, 2) = 1;
    const Status s = a.factorise();
    CHECK(s.message() == "the linear system is singular (no pivot in column 1)");
}
