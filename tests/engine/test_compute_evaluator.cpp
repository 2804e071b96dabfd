#include "engine/compute_evaluator.h"
#include "tests/engine/gpu_test_context.h"
#include "tests/support/random_shapes.h"

#include <catch2/catch.hpp>

#include <glm/trigonometric.hpp>

using namespace mf;

namespace {

// Sheets like face patches: a wavy height field over a grid, random weights in [0.5, 2],
// non-uniform knots with repeated interior knots, degrees 1 to 3, several placements.
std::vector<Surface<double>> testModel() {
    std::mt19937 rng(81);
    std::uniform_real_distribution<double> weight(0.5, 2.0), bump(-0.15, 0.15);
    std::vector<Surface<double>> surfaces;
    const int degrees[][2] = {{3, 3}, {3, 3}, {2, 3}, {3, 1}, {3, 3}, {2, 2}};
    for (int k = 0; k < 6; ++k) {
        Surface<double> s;
        s.degreeU = degrees[k][0];
        s.degreeV = degrees[k][1];
        s.rows = s.degreeU + 3 + k % 3;
        s.cols = s.degreeV + 4;
        s.knotsU = test::randomClampedKnots(rng, s.rows, s.degreeU);
        s.knotsV = test::randomClampedKnots(rng, s.cols, s.degreeV, 2.0, 5.0);
        for (int i = 0; i < s.rows; ++i)
            for (int j = 0; j < s.cols; ++j) {
                const Vec3<double> p(3.0 * k + i, j * 1.3, 0.4 * std::sin(i + k) * std::cos(j) + bump(rng));
                s.controlPoints.push_back(homogeneous(p, weight(rng)));
            }
        surfaces.push_back(s);
    }
    return surfaces;
}

double parameter(double start, double end, int i, int count) {
    return i == count - 1 ? end : start + (end - start) * i / (count - 1);
}

struct Parity {
    double maxPositionError = 0;  // relative to the bounding-box diagonal
    double maxNormalDegrees = 0;
};

Parity compare(const std::vector<Surface<double>>& surfaces, const ComputeEvaluator& gpu, int grid) {
    const auto vertices = gpu.readVertices();
    Vec3<double> lo(1e300), hi(-1e300);
    std::vector<Vec3<double>> points, normals;
    for (const auto& s : surfaces)
        for (int i = 0; i < grid; ++i)
            for (int j = 0; j < grid; ++j) {
                const double u = parameter(s.uStart(), s.uEnd(), i, grid), v = parameter(s.vStart(), s.vEnd(), j, grid);
                points.push_back(surfacePoint(s, u, v));
                normals.push_back(surfaceNormal(s, u, v));
                lo = glm::min(lo, points.back());
                hi = glm::max(hi, points.back());
            }
    REQUIRE(vertices.size() == points.size());
    const double diagonal = glm::length(hi - lo);
    Parity parity;
    for (size_t k = 0; k < points.size(); ++k) {
        const Vec3<double> p(vertices[k].position), n(vertices[k].normal);
        parity.maxPositionError = std::max(parity.maxPositionError, glm::length(p - points[k]) / diagonal);
        const double cosine = std::clamp(glm::dot(glm::normalize(n), normals[k]), -1.0, 1.0);
        parity.maxNormalDegrees = std::max(parity.maxNormalDegrees, glm::degrees(std::acos(cosine)));
        CHECK(vertices[k].position.w == 1.0f);
    }
    return parity;
}

}  // namespace

TEST_CASE("compute evaluation matches the CPU double reference on a 65 x 65 grid", "[engine][compute-evaluator]") {
    auto context = test::gpuTestContext();
    const auto surfaces = testModel();
    auto model = GpuModel::create(*context, surfaces);
    REQUIRE(model.ok());
    auto gpu = ComputeEvaluator::create(*context, **model, 65, 65);
    REQUIRE(gpu.ok());
    CHECK((*gpu)->vertexCount() == 6 * 65 * 65);
    CHECK((*gpu)->vertexOffset(2) == 2 * 65 * 65);
    (*gpu)->evaluate();
    const Parity parity = compare(surfaces, **gpu, 65);
    INFO("max position error " << parity.maxPositionError << " x diagonal, max normal angle "
                               << parity.maxNormalDegrees);
    CHECK(parity.maxPositionError <= 2e-6);
    CHECK(parity.maxNormalDegrees <= 0.01);
    test::requireNoValidationErrors(*context);
}

TEST_CASE("an edit uploads its range and the next evaluation reflects it", "[engine][compute-evaluator]") {
    auto context = test::gpuTestContext();
    auto surfaces = testModel();
    auto model = GpuModel::create(*context, surfaces);
    auto gpu = ComputeEvaluator::create(*context, **model, 17, 17);
    (*gpu)->evaluate();
    // Move one row of surface 4's net and change a weight.
    Surface<double>& s = surfaces[4];
    std::vector<Vec4<double>> row;
    for (int j = 0; j < s.cols; ++j) {
        s.at(2, j) = homogeneous(cartesian(s.at(2, j)) + Vec3<double>(0, 0, 0.5), j == 3 ? 1.7 : s.at(2, j).w);
        row.push_back(s.at(2, j));
    }
    REQUIRE((*model)->updateControlPoints(4, 2 * s.cols, row).ok());
    (*gpu)->evaluate();
    const Parity parity = compare(surfaces, **gpu, 17);
    CHECK(parity.maxPositionError <= 2e-6);
    CHECK(parity.maxNormalDegrees <= 0.01);
    test::requireNoValidationErrors(*context);
}

TEST_CASE("the GPU model refuses what it cannot hold", "[engine][gpu-model]") {
    auto context = test::gpuTestContext();
    auto surfaces = testModel();
    CHECK(GpuModel::create(*context, {}).error().message == "no surfaces to put on the GPU");
    surfaces[1].at(0, 0).w = 0;
    CHECK(GpuModel::create(*context, surfaces).error().message.find("surface 1: control point (0,0) has weight 0") == 0);
    surfaces[1].at(0, 0).w = 1;
    auto model = GpuModel::create(*context, surfaces);
    REQUIRE(model.ok());
    CHECK(ComputeEvaluator::create(*context, **model, 1, 9).error().message.find("outside 2..4096") != std::string::npos);
    const std::vector<Vec4<double>> two(2, Vec4<double>(0, 0, 0, 1));
    CHECK((*model)->updateControlPoints(9, 0, two).message() == "surface 9 does not exist");
    CHECK((*model)->updateControlPoints(0, surfaces[0].rows * surfaces[0].cols - 1, two).message().find("outside the") !=
          std::string::npos);
    const std::vector<Vec4<double>> bad(1, Vec4<double>(0, 0, 0, -1));
    CHECK((*model)->updateControlPoints(0, 0, bad).message().find("weight > 0") != std::string::npos);
    test::requireNoValidationErrors(*context);
}

TEST_CASE("the patch table has one patch per non-empty knot span", "[engine][gpu-model]") {
    auto context = test::gpuTestContext();
    Surface<double> s = testModel()[0];  // bicubic
    s.knotsU = {0, 0, 0, 0, 0.3, 0.3, 0.6, 1, 1, 1, 1};  // 7 rows: spans [0,.3), [.3,.6), [.6,1)
    s.rows = 7;
    s.knotsV = clampedUniformKnots<double>(s.cols, 3);  // every v-span non-empty
    s.controlPoints.resize(static_cast<size_t>(s.rows * s.cols), Vec4<double>(0, 0, 0, 1));
    auto model = GpuModel::create(*context, std::vector{s});
    REQUIRE(model.ok());
    const auto& g = (*model)->surface(0);
    CHECK(g.patchesU == 3);
    CHECK(g.patchesV == s.cols - 3);
    CHECK((*model)->patchCount() == 3 * (s.cols - 3));
    CHECK((*model)->patches()[0].spanU == 3);
    CHECK((*model)->patches()[static_cast<size_t>(g.patchesV)].spanU == 5);  // span 4 is empty
    test::requireNoValidationErrors(*context);
}
