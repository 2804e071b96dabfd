#include "core/model/scan_region.h"

#include "core/model/coons_patch.h"
#include "core/model/scan_cavities.h"

#include "tests/support/fit_helpers.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <cmath>

using namespace mf;

namespace {

// A flat square patch [0, 4] x [0, 2] in the plane z = 0, u along x, v along y.
Surface<double> flatPatch() {
    std::vector<glm::dvec3> b, t, l, r;
    for (int k = 0; k <= 4; ++k) {
        const double s = k / 4.0;
        b.push_back({4 * s, 0, 0}), t.push_back({4 * s, 2, 0}), l.push_back({0, 2 * s, 0}), r.push_back({4, 2 * s, 0});
    }
    auto patch =
        coonsPatch(test::curveThrough(b), test::curveThrough(r), test::curveThrough(t), test::curveThrough(l), 1e-12);
    REQUIRE(patch.ok());
    return *patch;
}

}  // namespace

TEST_CASE("scan region: mean value parameters reproduce a linear parameterisation", "[model][scan-region]") {
    // The loop is a rectangle whose (u, v) are linear in (x, y): mean value coordinates have
    // linear precision, so every inside point gets exactly (x / 4, y / 2).
    const Surface<double> patch = flatPatch();
    std::vector<glm::dvec3> points, normals;
    for (int i = 1; i < 20; ++i)
        for (int j = 1; j < 10; ++j)
            points.push_back({0.2 * i, 0.2 * j, 0.01 * std::sin(i + j)}), normals.push_back({0, 0, 1});
    const ScanRegion region = scanRegion(patch, points, normals);
    REQUIRE(region.samples.size() == points.size());
    double worst = 0;
    for (size_t k = 0; k < region.samples.size(); ++k) {
        const glm::dvec3& q = points[static_cast<size_t>(region.vertices[k])];
        worst = std::max({worst, std::abs(region.samples[k].u - q.x / 4), std::abs(region.samples[k].v - q.y / 2)});
    }
    CHECK(worst < 1e-6);  // up to the curves' own parameterisation of the straight sides
}

TEST_CASE("scan region: points outside the loop, facing away or far off are left out", "[model][scan-region]") {
    const Surface<double> patch = flatPatch();
    const std::vector<glm::dvec3> points = {{2, 1, 0.1}, {5, 1, 0}, {2, 1, 0.2}, {2, 1, 3.0}, {1, 1, 0.1}};
    const std::vector<glm::dvec3> normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, -1}, {0, 0, 1}, {1, 0, 0.2}};
    const ScanRegion region = scanRegion(patch, points, normals);
    REQUIRE(region.vertices == std::vector<int>{0});  // outside, facing away, 3 cm off, normal at 79 degrees
    CHECK(region.samples[0].u == Approx(0.5).margin(1e-9));
    CHECK(region.samples[0].v == Approx(0.5).margin(1e-9));
}

TEST_CASE("scan cavities: the floor of a pit is a cavity, the plain around it is not", "[model][scan-cavities]") {
    // A 20 x 20 grid of 0.5 cm cells over z = 0 with a 1.5 cm deep, 1 cm wide square pit in the middle.
    ObjMesh mesh;
    const int n = 20;
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n; ++j) {
            const bool pit = i >= 9 && i <= 11 && j >= 9 && j <= 11;
            mesh.vertices.push_back({0.5 * i, 0.5 * j, pit ? -1.5 : 0.0});
        }
    auto at = [&](int i, int j) { return i * (n + 1) + j; };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    const std::vector<glm::dvec3> normals = vertexNormals(mesh);
    const std::vector<char> cavity = cavityVertices(mesh, normals, 2.0);
    CHECK(cavity[static_cast<size_t>(at(10, 10))]);  // the pit's floor: its walls are all round
    CHECK(!cavity[static_cast<size_t>(at(3, 3))]);   // the open plain
    CHECK(!cavity[static_cast<size_t>(at(6, 10))]);  // the plain 1.5 cm from the pit's rim
    int marked = 0;
    for (char c : cavity) marked += c;
    CHECK(marked <= 9 + 16);  // the floor and at most the rim
}
