#include "core/util/atomic_file.h"
#include "core/io/landmarks.h"
#include "core/mesh/obj_mesh.h"
#include "core/io/zcm.h"
#include "core/io/surface_landmarks_file.h"
#include "core/io/zsm.h"
#include "core/model/generic_surfaces.h"
#include "core/model/shared_points.h"
#include "tests/core/model/generic_face_inputs.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <set>

using namespace mf;

namespace {

const std::string& kAssets = test::kAssetsDir;

struct Built {
    GenericCurves curves;
    FaceTopology topology;
    GenericSurfaces surfaces;
    std::vector<SurfaceRegionFit> fits;
};

const Built& built() {
    static const Built b = [] {
        const test::GenericFaceInputs& in = test::genericFaceInputs();
        auto curves = buildGenericCurves(in.scan, in.segmentation);
        if (!curves) FAIL(curves.error().message);
        auto topology = readFaceTopology(kAssets + "/generic_face_surfaces.txt", in.landmarks, in.segmentation);
        if (!topology) FAIL(topology.error().message);
        auto surfaces = buildGenericSurfaces(*curves, *topology);
        if (!surfaces) FAIL(surfaces.error().message);
        auto fits = fitGenericSurfaces(*surfaces, in.scan);
        if (!fits) FAIL(fits.error().message);
        return Built{std::move(*curves), std::move(*topology), std::move(*surfaces), std::move(*fits)};
    }();
    return b;
}

}  // namespace

TEST_CASE("generic face: the committed ZSM, ZCM and edge list are build-generic's output",
          "[model][generic-face][assets]") {
    auto text = formatZsm(built().surfaces.model);
    REQUIRE(text.ok());
    auto committed = readTextFile(kAssets + "/generic_face.zsm");
    REQUIRE(committed.ok());
    CHECK(*committed == *text);  // else: mimicface build-generic ... --out assets (assets/GENERIC_FACE.md)
    auto curves = formatZcm(built().surfaces.curves);
    REQUIRE(curves.ok());
    auto committedCurves = readTextFile(kAssets + "/generic_face.zcm");
    REQUIRE(committedCurves.ok());
    CHECK(*committedCurves == *curves);
    auto edges = readTextFile(kAssets + "/generic_face_edges.txt");
    REQUIRE(edges.ok());
    CHECK(*edges == formatSharedEdges(sharedEdges(built().surfaces)));
}

TEST_CASE("generic face: the committed landmarks are build-generic's, each near its scan vertex",
          "[model][generic-face][assets]") {
    const test::GenericFaceInputs& in = test::genericFaceInputs();
    auto found = findSurfaceLandmarks(built().surfaces.model, in.scan, in.landmarks);
    REQUIRE(found.ok());
    REQUIRE(found->size() == 68);
    auto committed = readTextFile(kAssets + "/generic_face_landmarks.txt");
    REQUIRE(committed.ok());
    CHECK(*committed == formatSurfaceLandmarks({kGenericLandmarkComments, *found}));
    for (size_t i = 0; i < found->size(); ++i) {
        INFO("landmark " << i);
        const glm::dvec3 vertex = in.scan.vertices[static_cast<size_t>(in.landmarks[i])];
        // The inner lips' landmarks (60-67) lie in the mouth's slit, which the lips span.
        CHECK(glm::distance(pointOn(built().surfaces.model, (*found)[i]), vertex) < (i >= 60 ? 0.35 : 0.15));
    }
    // The inner lips part with the lips.
    for (int i : {61, 62, 63}) CHECK((*found)[static_cast<size_t>(i)].surface == sfUpperLip);
    for (int i : {65, 66, 67}) CHECK((*found)[static_cast<size_t>(i)].surface == sfLowerLip);
}

TEST_CASE("generic face: 21 valid bicubic surfaces of table 5.4", "[model][generic-face][assets]") {
    auto model = readZsm(kAssets + "/generic_face.zsm");
    if (!model) FAIL(model.error().message);
    REQUIRE(model->features.size() == static_cast<size_t>(kSurfaceFeatureCount));
    for (int id = 0; id < kSurfaceFeatureCount; ++id) {
        INFO("surface " << id << " " << featureName(SurfaceFeatureID{id}));
        const SurfaceFeature& f = model->features[static_cast<size_t>(id)];
        CHECK(f.description == featureDescription(SurfaceFeatureID{id}));
        CHECK(validateSurface(f.surface).ok());
        CHECK(f.surface.degreeU == 3);
        CHECK(f.surface.degreeV == 3);
    }
}

TEST_CASE("generic face: every surface boundary lies on its curve pieces to 1e-9 cm", "[model][generic-face][assets]") {
    const auto& b = built();
    double worst = 0;
    for (const SurfaceBoundary& r : b.surfaces.boundaries) {
        if (r.curve < 0) continue;  // a split line, checked as a shared edge
        const Surface<double>& s = b.surfaces.model.features[static_cast<size_t>(r.surface)].surface;
        const Curve<double>& c = b.curves.model.features[static_cast<size_t>(r.curve)].curve;
        for (int k = 0; k <= 20; ++k) {
            const double a = k / 20.0, t = r.t0 + (r.t1 - r.t0) * a, side = r.s0 + (r.s1 - r.s0) * a;
            const glm::dvec3 p = r.side == kBottom ? surfacePoint(s, side, s.vStart())
                                 : r.side == kTop  ? surfacePoint(s, side, s.vEnd())
                                 : r.side == kLeft ? surfacePoint(s, s.uStart(), side)
                                                   : surfacePoint(s, s.uEnd(), side);
            worst = std::max(worst, glm::distance(p, curvePoint(c, t)));
        }
    }
    CHECK(worst <= 1e-9);
}

TEST_CASE("generic face: G0 gap <= 1e-9 cm on every shared edge; every surface has neighbours",
          "[model][generic-face][assets]") {
    const std::vector<SharedEdge> edges = sharedEdges(built().surfaces);
    CHECK(edges.size() == 47);
    std::set<int> touched;
    for (const SharedEdge& e : edges) {
        INFO(featureName(e.a) << " / " << featureName(e.b) << " along curve " << e.curve);
        CHECK(e.gap <= 1e-9);
        touched.insert(e.a), touched.insert(e.b);
    }
    CHECK(touched.size() == static_cast<size_t>(kSurfaceFeatureCount));
    // Spot checks of the segmentation: the nose meets the nostril along the nose bottom edge, the
    // philtrum meets the nostril area along the nose bottom line, the lips meet at the mouth line.
    auto meets = [&](SurfaceFeatureID a, SurfaceFeatureID b, int curve) {
        return std::any_of(edges.begin(), edges.end(), [&](const SharedEdge& e) {
            return e.curve == curve && ((e.a == a && e.b == b) || (e.a == b && e.b == a));
        });
    };
    CHECK(meets(sfNose, sfNostril, cfNoseBottom));
    CHECK(meets(sfPhiltrum, sfNostril, cfNoseBottomLine));
    CHECK(meets(sfLeftEye, sfLeftCheek, cfLeftEye));
    CHECK(meets(sfLeftForehead, sfRightForehead, cfForeheadLine));
    CHECK(meets(sfLeftLowerJaw, sfRightLowerJaw, cfJawLine));
}

TEST_CASE("generic face: neighbours hold the same control points along their seams, as do the curves",
          "[model][generic-face][assets]") {
    // Harmonised knots: the control points of both sides of every seam are the same, bit for bit.
    for (const SharedEdge& e : sharedEdges(built().surfaces)) {
        INFO(featureName(e.a) << " / " << featureName(e.b) << " along curve " << e.curve);
        CHECK(e.sameControlPoints);
        CHECK(e.controlPoints >= 4);
    }
    // A point on a shared seam is one logical point of both surfaces and of the curve model.
    const SharedPoints shared = SharedPoints::find(&built().surfaces.model, &built().surfaces.curves);
    int withCurve = 0, checked = 0;
    for (int l = 0; l < shared.logicalCount(); ++l) {
        const auto copies = shared.copies(l);
        if (copies.size() < 3) continue;
        ++checked;
        withCurve += std::any_of(copies.begin(), copies.end(),
                                 [](const ControlPointRef& r) { return r.kind == ControlPointRef::Kind::Curve; })
                         ? 1
                         : 0;
    }
    CHECK(checked > 300);
    CHECK(withCurve > 0.9 * checked);  // points shared by surfaces lie on curves, but for the split lines
}

TEST_CASE("generic face: surface normals point out of the skin, as the scan's do", "[model][generic-face][assets]") {
    const ObjMesh* scan = &test::genericFaceInputs().scan;
    std::vector<glm::dvec3> normals(scan->vertices.size(), glm::dvec3(0));
    for (const auto& t : scan->triangles) {
        const glm::dvec3 n =
            glm::cross(scan->vertices[static_cast<size_t>(t[1])] - scan->vertices[static_cast<size_t>(t[0])],
                       scan->vertices[static_cast<size_t>(t[2])] - scan->vertices[static_cast<size_t>(t[0])]);
        for (int v : t) normals[static_cast<size_t>(v)] += n;
    }
    // The scan's faces wind so that the nose tip (Multi-PIE 30, vertex 4857) faces the viewer, +z.
    REQUIRE(glm::normalize(normals[4857]).z > 0.9);
    for (const SurfaceFeature& f : built().surfaces.model.features) {
        INFO("surface " << f.id << " " << featureName(f.id));
        const Surface<double>& s = f.surface;
        const double u = 0.5 * (s.uStart() + s.uEnd()), v = 0.5 * (s.vStart() + s.vEnd());
        const glm::dvec3 p = surfacePoint(s, u, v);
        // The scan's normal near p: the sum over vertices within 1 cm (the eyes' centres lie over
        // the scan's eye openings, whose rims curl into the sockets).
        glm::dvec3 around(0);
        for (size_t i = 0; i < scan->vertices.size(); ++i)
            if (glm::distance(scan->vertices[i], p) < 1.0) around += glm::normalize(normals[i]);
        REQUIRE(glm::length(around) > 0);
        CHECK(glm::dot(surfaceNormal(s, u, v), glm::normalize(around)) > 0.5);
    }
}

TEST_CASE("generic face: the interior fit brings the surfaces closer to the scan", "[model][generic-face][assets]") {
    const auto& fits = built().fits;
    REQUIRE(fits.size() == built().surfaces.patches.size());
    double before = 0, after = 0;
    size_t points = 0, fitted = 0;
    for (size_t i = 0; i < fits.size(); ++i) {
        INFO("patch " << i);
        const SurfaceRegionFit& f = fits[i];
        CHECK(f.pointsUsed > 0);
        if (f.fitted) {
            ++fitted;
            CHECK(f.rmsAfter < f.rmsBefore);
        }
        before += f.rmsBefore * f.rmsBefore * static_cast<double>(f.pointsUsed);
        after += f.rmsAfter * f.rmsAfter * static_cast<double>(f.pointsUsed);
        points += f.pointsUsed;
    }
    // Measured when this was written: all 16 patches fitted; RMS 0.19 cm -> 0.048 cm over 4,451 vertices.
    CHECK(fitted == fits.size());
    CHECK(std::sqrt(after / static_cast<double>(points)) < 0.06);
    CHECK(std::sqrt(after / static_cast<double>(points)) < 0.3 * std::sqrt(before / static_cast<double>(points)));
}
