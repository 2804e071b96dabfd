// The generic face's 100 identity units (assets/identities.zid) against the ICT Face Model's
// identity modes they were fitted to (assets/third_party/ict-face/identities_displacements.txt),
// and the identity space built on them: landmarks, projection, random faces.

#include "core/io/identity_file.h"
#include "core/io/proportions_file.h"
#include "core/io/surface_landmarks_file.h"
#include "core/io/zsm.h"
#include "core/mesh/scan_displacements.h"
#include "core/model/fidelity.h"
#include "core/model/generic_identities.h"
#include "core/model/identity_space.h"
#include "core/model/scan_cavities.h"
#include "core/util/atomic_file.h"
#include "tests/core/model/generic_face_inputs.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

using namespace mf;

namespace {

const std::string& kAssets = test::kAssetsDir;

struct Fixture {
    SurfaceModel model;
    GenericSurfaces built;
    ScanDisplacements modes;
    GenericExpressions fitted;  // from the committed modes, as build-identities fits them
    ExpressionSet committed;    // assets/identities.zid
};

const Fixture& fixture() {
    static const Fixture f = [] {
        const test::GenericFaceInputs& in = test::genericFaceInputs();
        auto model = readZsm(kAssets + "/generic_face.zsm");
        if (!model) FAIL(model.error().message);
        auto curves = buildGenericCurves(in.scan, in.segmentation);
        if (!curves) FAIL(curves.error().message);
        auto topology = readFaceTopology(kAssets + "/generic_face_surfaces.txt", in.landmarks, in.segmentation);
        if (!topology) FAIL(topology.error().message);
        auto built = buildGenericSurfaces(*curves, *topology);
        if (!built) FAIL(built.error().message);
        auto modes = readScanDisplacements(kAssets + "/third_party/ict-face/identities_displacements.txt");
        if (!modes) FAIL(modes.error().message);
        auto fitted = fitGenericIdentities(*model, *built, in.scan, *modes);
        if (!fitted) FAIL(fitted.error().message);
        auto committed = readIdentities(kAssets + "/identities.zid", *model);
        if (!committed) FAIL(committed.error().message);
        return Fixture{std::move(*model), std::move(*built), std::move(*modes), std::move(*fitted),
                       std::move(*committed)};
    }();
    return f;
}

const IdentitySpace& space() {
    static const IdentitySpace s = [] {
        auto landmarks = readSurfaceLandmarks(kAssets + "/generic_face_landmarks.txt", fixture().model);
        if (!landmarks) FAIL(landmarks.error().message);
        auto created = IdentitySpace::create(fixture().model, fixture().committed, landmarks->points);
        if (!created) FAIL(created.error().message);
        return std::move(*created);
    }();
    return s;
}

// The ICT mesh of identity weights w: neutral + sum_i w_i (identity_i - neutral), over the committed
// modes' covered vertices (the face region and a margin).
std::vector<glm::dvec3> ictMesh(std::span<const double> w) {
    std::vector<glm::dvec3> mesh = test::genericFaceInputs().scan.vertices;
    for (size_t i = 0; i < w.size(); ++i) {
        if (w[i] == 0) continue;
        const std::vector<glm::dvec3> d = fixture().modes.displacements(i);
        for (size_t k = 0; k < mesh.size(); ++k) mesh[k] += w[i] * d[k];
    }
    return mesh;
}

// fidelity's measure of `face` against the mesh: closest-point distances over the modelled region,
// cavities left out (as mimicface fidelity MODEL --scan MESH), and the vertices the committed modes
// do not cover (they stay where the neutral scan has them, so they are no reference for a shaped face).
ScanFidelity fidelity(const SurfaceModel& face, const std::vector<glm::dvec3>& vertices) {
    ObjMesh mesh = test::genericFaceInputs().scan;
    mesh.vertices = vertices;
    std::vector<glm::dvec3> normals = vertexNormals(mesh);
    for (size_t k = 0; k < normals.size(); ++k)
        if (!fixture().modes.covers(static_cast<int>(k))) normals[k] = glm::dvec3(0.0);
    return measureScanFidelity(face, mesh.vertices, normals, {}, cavityVertices(mesh, normals, 2.0));
}

double largestSeamGap(const SurfaceModel& face) {
    GenericSurfaces posed = fixture().built;
    posed.model = face;
    double gap = 0;
    for (const SharedEdge& e : sharedEdges(posed)) gap = std::max(gap, e.gap);
    return gap;
}

}  // namespace

TEST_CASE("generic identities: the committed file is build-identities' output", "[model][identities][assets]") {
    auto text = formatIdentities(fixture().fitted.set, fixture().model, kIdentityStep);
    REQUIRE(text.ok());
    auto committed = readTextFile(kAssets + "/identities.zid");
    REQUIRE(committed.ok());
    // Else: mimicface build-identities --displacements assets/third_party/ict-face/identities_displacements.txt
    //       --out assets/identities.zid (README, "Identity units").
    CHECK(*committed == *text);
}

TEST_CASE("generic identities: the committed modes are the ICT OBJ files' displacements",
          "[model][identities][assets]") {
#ifdef MIMICFACE_ICT_IDENTITIES_DIR
    const ScanDisplacements& committed = fixture().modes;
    REQUIRE(committed.shapes.size() == 100);
    std::vector<ObjMesh> meshes;
    std::vector<ExpressedScan> expressed;
    for (int k = 0; k < kIdentityModes; ++k) {
        auto mesh = readObj(std::string(MIMICFACE_ICT_IDENTITIES_DIR) + "/" + identityName(k) + ".obj");
        REQUIRE(mesh.ok());
        meshes.push_back(std::move(*mesh));
    }
    for (int k = 0; k < kIdentityModes; ++k) expressed.push_back({identityName(k), meshes[static_cast<size_t>(k)].vertices});
    auto fromObjs = scanDisplacementsFrom(test::genericFaceInputs().scan.vertices, expressed,
                                          genericDisplacementCoverage(fixture().model, test::genericFaceInputs().scan));
    REQUIRE(fromObjs.ok());
    CHECK(fromObjs->covered == committed.covered);
    for (size_t k = 0; k < committed.shapes.size(); ++k) {
        INFO(committed.shapes[k].name);
        CHECK(fromObjs->shapes[k].steps == committed.shapes[k].steps);
    }
#else
    WARN("the ICT identity OBJ files are not here (../shared); the committed modes are not compared with them");
#endif
}

TEST_CASE("generic identities: every unit reproduces its mode; the face of a unit is within 0.06 cm of its mesh",
          "[model][identities][assets]") {
    const GenericExpressions& fitted = fixture().fitted;
    REQUIRE(fitted.set.units.size() == 100);
    for (size_t k = 0; k < fitted.stats.size(); ++k) {
        const ExpressionFitStats& s = fitted.stats[k];
        INFO(fitted.set.units[k].name << ": RMS " << s.rms << " cm, max " << s.max << " cm; expressed RMS "
                                      << s.expressedRms << " cm");
        CHECK(fitted.set.units[k].name == identityName(static_cast<int>(k)));
        CHECK(s.rms <= 0.005);           // the deltas against the mode's displacements at the mapped vertices
        CHECK(s.expressedRms <= 0.06);   // the shaped face against the mode's mesh, at those vertices
        CHECK(s.seamGap <= 1e-9);
    }
    // Closest-point fidelity, the measure, on the largest modes and the last one.
    for (int k : {0, 1, 2, 99}) {
        std::vector<double> w(100, 0.0);
        w[static_cast<size_t>(k)] = 1.0;
        const SurfaceModel face = space().face(w);
        const ScanFidelity f = fidelity(face, ictMesh(w));
        INFO(identityName(k) << ": RMS " << f.rms << " cm, max " << f.max << " cm over " << f.verticesUsed);
        CHECK(f.verticesUsed > 4300);
        CHECK(f.rms <= 0.06);
        CHECK(f.max <= 0.35);
        CHECK(largestSeamGap(face) <= 1e-9);
    }
}

TEST_CASE("identity space: a random face is within 0.06 cm of the ICT mesh of its weights, seams closed",
          "[model][identities][assets]") {
    const std::vector<double> w = randomIdentityWeights(7, 1.0, 100);
    CHECK(w == randomIdentityWeights(7, 1.0, 100));  // deterministic per seed
    CHECK(w != randomIdentityWeights(8, 1.0, 100));
    const SurfaceModel face = space().face(w);
    const ScanFidelity f = fidelity(face, ictMesh(w));
    INFO("random face: RMS " << f.rms << " cm, max " << f.max << " cm over " << f.verticesUsed);
    CHECK(f.verticesUsed > 4300);
    CHECK(f.rms <= 0.06);
    CHECK(f.max <= 0.35);
    CHECK(largestSeamGap(face) <= 1e-9);
    // The projection gives the weights back.
    auto projected = space().project(face);
    REQUIRE(projected.ok());
    for (size_t i = 0; i < w.size(); ++i) CHECK(projected->weights[i] == Approx(w[i]).margin(1e-6));
    CHECK(projected->residualRms < 1e-9);
    CHECK(projected->mahalanobis < implausibleMahalanobis(100));
}

TEST_CASE("identity space: random weights are N(0, sigma^2)", "[model][identities]") {
    double sum = 0, sum2 = 0;
    const int n = 20000;
    const std::vector<double> w = randomIdentityWeights(1, 2.0, n);
    for (double x : w) sum += x, sum2 += x * x;
    CHECK(sum / n == Approx(0).margin(0.05));
    CHECK(std::sqrt(sum2 / n) == Approx(2.0).epsilon(0.03));
    // The chi distribution's 99.9th percentile for 100 modes: sqrt(149.449) = 12.225.
    CHECK(implausibleMahalanobis(100) == Approx(12.225).epsilon(0.001));
}

namespace {

const Proportions& proportions() {
    static const Proportions p = [] {
        auto read = readProportions(kAssets + "/proportions.txt");
        if (!read) FAIL(read.error().message);
        return std::move(*read);
    }();
    return p;
}

// A measurement on the ICT mesh's own landmark vertices.
double measureMesh(const Measurement& m, const std::vector<glm::dvec3>& mesh) {
    std::vector<glm::dvec3> landmarks;
    for (int v : test::genericFaceInputs().landmarks) landmarks.push_back(mesh[static_cast<size_t>(v)]);
    return measure(m, landmarks);
}

}  // namespace

TEST_CASE("identity space: nose width +0.5 cm widens the ICT mesh of the new weights by 0.5 cm, the rest held",
          "[model][identities][assets]") {
    const IdentitySpace& s = space();
    const Proportions& p = proportions();
    const int nose = p.findMeasurement("nose_width");
    REQUIRE(nose >= 0);
    const Measurement& width = p.measurements[static_cast<size_t>(nose)];
    const std::vector<double> zero(100, 0.0);
    const std::vector<glm::dvec3> at = s.landmarks(zero);

    // Held: the other measurements stay; the mesh of the weights agrees with the NURBS face.
    auto held = s.changeMeasurement(at, zero, width, 0.5, p.measurements);
    REQUIRE(held.ok());
    const std::vector<double> before = measureAll(p, at), after = measureAll(p, s.landmarks(*held));
    CHECK(after[static_cast<size_t>(nose)] - before[static_cast<size_t>(nose)] == Approx(0.5).margin(1e-6));
    for (size_t m = 0; m < before.size(); ++m)
        if (static_cast<int>(m) != nose) CHECK(after[m] == Approx(before[m]).margin(1e-5));
    const double meshChange = measureMesh(width, ictMesh(*held)) - measureMesh(width, ictMesh(zero));
    CHECK(meshChange == Approx(0.5).margin(0.05));
    double norm = 0;
    for (double w : *held) norm += w * w;
    CHECK(std::sqrt(norm) < implausibleMahalanobis(100));

    // Followed: the least-cost direction alone is cheaper and moves the correlated measurements.
    auto followed = s.changeMeasurement(at, zero, width, 0.5);
    REQUIRE(followed.ok());
    double followedNorm = 0;
    for (double w : *followed) followedNorm += w * w;
    CHECK(followedNorm < norm);
    CHECK(measureMesh(width, ictMesh(*followed)) - measureMesh(width, ictMesh(zero)) == Approx(0.5).margin(0.05));
}
