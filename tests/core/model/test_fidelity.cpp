#include "core/io/zsm.h"
#include "core/model/fidelity.h"
#include "core/model/scan_cavities.h"
#include "tests/core/model/generic_face_inputs.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>

using namespace mf;

namespace {

// A planar patch origin + u du + v dv on [0, 1]^2 of the given degrees (Bezier: evenly spaced
// control points reproduce the affine map exactly, and the edge rows are exact multiples).
Surface<double> planarPatch(glm::dvec3 origin, glm::dvec3 du, glm::dvec3 dv, int degree = 3) {
    Surface<double> s;
    s.degreeU = s.degreeV = degree;
    s.rows = s.cols = degree + 1;
    s.knotsU.assign(static_cast<size_t>(degree + 1), 0.0);
    s.knotsU.resize(static_cast<size_t>(2 * degree + 2), 1.0);
    s.knotsV = s.knotsU;
    for (int i = 0; i <= degree; ++i)
        for (int j = 0; j <= degree; ++j) {
            const glm::dvec3 p =
                origin + du * (static_cast<double>(i) / degree) + dv * (static_cast<double>(j) / degree);
            s.controlPoints.emplace_back(p, 1.0);
        }
    return s;
}

// The same surface with u and v swapped: the same points, the normal reversed.
Surface<double> transposed(const Surface<double>& s) {
    Surface<double> t = s;
    std::swap(t.degreeU, t.degreeV), std::swap(t.knotsU, t.knotsV), std::swap(t.rows, t.cols);
    for (int i = 0; i < t.rows; ++i)
        for (int j = 0; j < t.cols; ++j) t.at(i, j) = s.at(j, i);
    return t;
}

SurfaceModel modelOf(std::vector<Surface<double>> surfaces) {
    SurfaceModel m;
    for (auto& s : surfaces)
        m.features.push_back({static_cast<SurfaceFeatureID>(m.features.size()),
                              "patch " + std::to_string(m.features.size()), std::move(s)});
    return m;
}

// The unit sheet z = 0 (normal +z) and, along its edge x = 1, a second sheet turned up by the
// dihedral angle: the normal jumps by exactly that angle across the edge.
SurfaceModel foldedSheet(double degrees, bool flipSecond, int degree) {
    const double a = degrees * std::numbers::pi / 180;
    Surface<double> first = planarPatch({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, degree);
    Surface<double> second = planarPatch({1, 0, 0}, {std::cos(a), 0, std::sin(a)}, {0, 1, 0}, degree);
    return modelOf({first, flipSecond ? transposed(second) : second});
}

}  // namespace

TEST_CASE("fidelity: a folded sheet shares its edge exactly, G1 is the dihedral angle, in either orientation",
          "[model][fidelity]") {
    const double degrees = GENERATE(30.0, 90.0, 135.0);
    const bool flip = GENERATE(false, true);
    const int degree = GENERATE(1, 3);
    CAPTURE(degrees, flip, degree);
    const BoundaryContinuity c = measureBoundaryContinuity(foldedSheet(degrees, flip, degree));
    REQUIRE(c.pairs.size() == 1);
    CHECK(c.pairs[0].oppositeOrientation == flip);
    CHECK(c.sharedSamples == 2 * 64);  // the edge, sampled from both sides
    CHECK(c.samples == 8 * 64);
    CHECK(c.g0Max <= 1e-14);
    CHECK(c.g1MaxDeg == Approx(degrees).margin(1e-9));
    CHECK(c.g1MedianDeg == Approx(degrees).margin(1e-9));
}

TEST_CASE("fidelity: a gap of 1e-3 cm is G0; one wider than the touching distance is no shared boundary",
          "[model][fidelity]") {
    const SurfaceModel model =
        modelOf({planarPatch({0, 0, 0}, {1, 0, 0}, {0, 1, 0}), planarPatch({1.001, 0, 0}, {1, 0, 0}, {0, 1, 0})});
    const BoundaryContinuity c = measureBoundaryContinuity(model);
    REQUIRE(c.pairs.size() == 1);
    CHECK(c.g0Max == Approx(1e-3).margin(1e-12));
    CHECK(c.g1MaxDeg <= 1e-9);

    BoundaryContinuityOptions tight;
    tight.touchingDistance = 5e-4;
    const BoundaryContinuity apart = measureBoundaryContinuity(model, tight);
    CHECK(apart.pairs.empty());
    CHECK(apart.sharedSamples == 0);
    CHECK(apart.g0Max == 0);
}

TEST_CASE("fidelity: a side shared with two half-length neighbours (a T-junction) is found along its length",
          "[model][fidelity]") {
    // The left sheet's edge x = 1 runs y = 0..2; the two right sheets meet it on y = 0..1 and 1..2
    // and each other on y = 1. A slight fold of 20 degrees tells the real pairs apart.
    const double a = 20 * std::numbers::pi / 180;
    const glm::dvec3 up{std::cos(a), 0, std::sin(a)};
    const SurfaceModel model = modelOf({planarPatch({0, 0, 0}, {1, 0, 0}, {0, 2, 0}),
                                        planarPatch({1, 0, 0}, up, {0, 1, 0}), planarPatch({1, 1, 0}, up, {0, 1, 0})});
    const BoundaryContinuity c = measureBoundaryContinuity(model);
    REQUIRE(c.pairs.size() == 3);
    CHECK(c.g0Max <= 1e-14);
    CHECK(c.pairs[0].samples == 32 + 64);  // (0, 1): half of the long side's samples, all of the short one's
    CHECK(c.pairs[1].samples == 32 + 64);  // (0, 2)
    CHECK(c.pairs[0].maxAngleDeg == Approx(20).margin(1e-9));
    CHECK(c.pairs[2].maxAngleDeg <= 1e-9);  // (1, 2): coplanar
}

TEST_CASE("fidelity: points offset from sheets by known distances, and each reason for leaving a point out",
          "[model][fidelity]") {
    const SurfaceModel model =
        modelOf({planarPatch({0, 0, 0}, {1, 0, 0}, {0, 1, 0}), planarPatch({2, 0, 0}, {1, 0, 0}, {0, 1, 0})});
    std::vector<glm::dvec3> points, normals;
    auto add = [&](glm::dvec3 p, glm::dvec3 n) { points.push_back(p), normals.push_back(n); };
    for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j) {
            const double x = 0.05 + 0.1 * i, y = 0.05 + 0.1 * j;
            add({x, y, 0.25}, {0, 0, 1});
            add({2 + x, y, -0.1}, {0, 0, 1});  // below the second sheet: the distance is unsigned
        }
    for (int k = 0; k < 5; ++k) add({0.5, 0.1 + 0.2 * k, 0.1}, {0, 0, -1});  // normal opposite
    for (int k = 0; k < 3; ++k) add({1.5, 0.2 + 0.3 * k, 0.1}, {0, 0, 1});   // between the sheets: beyond both
    for (int k = 0; k < 2; ++k) add({0.5, 0.5, 3.0 + k}, {0, 0, 1});         // over the sheet, beyond the 2 cm cap
    add({0.5, 0.5, 0.1}, {0, 0, 0});                                         // no normal

    const ScanFidelity f = measureScanFidelity(model, points, normals);
    CHECK(f.verticesTotal == static_cast<int>(points.size()));
    CHECK(f.verticesUsed == 200);
    CHECK(f.excludedNormal == 5);
    CHECK(f.excludedBeyondBoundary == 3);
    CHECK(f.excludedFar == 2);
    CHECK(f.excludedNoNormal == 1);
    REQUIRE(f.surfaces.size() == 2);
    CHECK(f.surfaces[0].vertices == 100);
    CHECK(f.surfaces[0].rms == Approx(0.25).margin(1e-12));
    CHECK(f.surfaces[0].max == Approx(0.25).margin(1e-12));
    CHECK(f.surfaces[1].vertices == 100);
    CHECK(f.surfaces[1].rms == Approx(0.1).margin(1e-12));
    CHECK(f.max == Approx(0.25).margin(1e-12));
    CHECK(f.maxSurface == 0);
    CHECK(f.rms == Approx(std::sqrt((0.25 * 0.25 + 0.1 * 0.1) / 2)).margin(1e-12));
    CHECK(f.p95 == Approx(0.25).margin(1e-12));
}

TEST_CASE("fidelity: distances to a curved (rational) surface are closest-point distances, not nearest samples",
          "[model][fidelity]") {
    // A quarter cylinder of radius 5 (rational quadratic arc along u, linear along z): points at
    // radius 5.3 are 0.3 away, wherever they lie between the search grid's samples.
    Surface<double> s;
    s.degreeU = 2, s.degreeV = 1, s.rows = 3, s.cols = 2;
    s.knotsU = {0, 0, 0, 1, 1, 1}, s.knotsV = {0, 0, 1, 1};
    const double w = std::sqrt(0.5);
    const glm::dvec3 arc[3] = {{5, 0, 0}, {5, 5, 0}, {0, 5, 0}};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 2; ++j) {
            const double weight = i == 1 ? w : 1.0;
            s.controlPoints.emplace_back((arc[i] + glm::dvec3(0, 0, 2.0 * j)) * weight, weight);
        }
    std::vector<glm::dvec3> points, normals;
    for (int k = 0; k < 37; ++k) {
        const double angle = (0.013 + 0.0253 * k) * std::numbers::pi / 2 * 0.97;
        const glm::dvec3 radial{std::cos(angle), std::sin(angle), 0};
        points.push_back(5.3 * radial + glm::dvec3(0, 0, 0.1 + 0.05 * k)), normals.push_back(radial);
    }
    const ScanFidelity f = measureScanFidelity(modelOf({s}), points, normals);
    CHECK(f.verticesUsed == 37);
    CHECK(f.rms == Approx(0.3).margin(1e-9));
    CHECK(f.max == Approx(0.3).margin(1e-9));
}

TEST_CASE("fidelity: the generic face meets the issue's targets (G0 <= 1e-9 cm, RMS <= 0.05 cm, max <= 0.3 cm)",
          "[model][fidelity][generic-face][assets]") {
    auto model = readZsm(test::kAssetsDir + "/generic_face.zsm");
    if (!model) FAIL(model.error().message);
    const BoundaryContinuity c = measureBoundaryContinuity(*model);
    CHECK(c.g0Max <= 1e-9);  // neighbours share bit-identical boundaries
    CHECK(c.pairs.size() >= 40);
    CHECK(c.g1MedianDeg <= 10);  // measured 5.4 degrees; the largest jumps are the eyes' rims (a later issue)

    const ObjMesh& scan = test::genericFaceInputs().scan;
    const std::vector<glm::dvec3> normals = vertexNormals(scan);
    const ScanFidelity f = measureScanFidelity(*model, scan.vertices, normals, {}, cavityVertices(scan, normals));
    // Measured 0.041 cm RMS and 0.274 cm max over 4,737 vertices (nostrils and the lips' slit,
    // 1,322 vertices, are cavities the face spans).
    INFO("RMS " << f.rms << " cm, max " << f.max << " cm over " << f.verticesUsed << " vertices");
    CHECK(f.verticesUsed >= 4600);
    CHECK(f.rms <= 0.05);
    CHECK(f.max <= 0.3);
    CHECK(f.verticesUsed + f.excludedNoNormal + f.excludedCavity + f.excludedNormal + f.excludedFar +
              f.excludedBeyondBoundary ==
          f.verticesTotal);
}
