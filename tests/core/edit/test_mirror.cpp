#include "core/edit/mirror.h"

#include "core/edit/edit_history.h"
#include "core/edit/face_document.h"
#include "core/nurbs/knots.h"
#include "tests/core/edit/edit_test_support.h"

#include <catch2/catch.hpp>

using namespace mf;
using Kind = ControlPointRef::Kind;

namespace {

// A bicubic 4 x 4 sheet on [x0, x0 + 3] x [0, 3] (point (i, j) at (x0 + j, i, z(i, j))).
SurfaceFeature sheet(int id, double x0, double zBump = 0.0) {
    SurfaceFeature f;
    f.id = static_cast<SurfaceFeatureID>(id);
    f.description = "sheet " + std::to_string(id);
    Surface<double>& s = f.surface;
    s.rows = s.cols = 4;
    s.knotsU = s.knotsV = clampedUniformKnots<double>(3, 4);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            s.controlPoints.push_back(homogeneous(Vec3<double>(x0 + j, i, (i == 1 && j == 1) ? zBump : 0.0), 1.0));
    return f;
}

}  // namespace

TEST_CASE("mirror features follow tables 5.3 and 5.4", "[edit][mirror]") {
    CHECK(mirrorFeature(sfLeftCheek) == sfRightCheek);
    CHECK(mirrorFeature(sfRightLowerJaw) == sfLeftLowerJaw);
    CHECK(mirrorFeature(sfNose) == sfNose);
    CHECK(mirrorFeature(cfLeftEye) == cfRightEye);
    CHECK(mirrorFeature(cfRightNoseMouthCorner) == cfLeftMouthNoseCorner);
    CHECK(mirrorFeature(cfNoseCentre) == cfNoseCentre);
    CHECK(mirrorFeature(static_cast<SurfaceFeatureID>(21)) == sfNull);
    // An involution that swaps "Left" and "Right" in the names and keeps central ones.
    for (int id = 0; id < kSurfaceFeatureCount; ++id) {
        const auto f = static_cast<SurfaceFeatureID>(id);
        CHECK(mirrorFeature(mirrorFeature(f)) == f);
        const std::string name(featureName(f)), image(featureName(mirrorFeature(f)));
        const bool sided = name.find("Left") != std::string::npos || name.find("Right") != std::string::npos;
        CHECK((image != name) == sided);
    }
    for (int id = 0; id < kCurveFeatureCount; ++id) {
        const auto f = static_cast<CurveFeatureID>(id);
        CHECK(mirrorFeature(mirrorFeature(f)) == f);
        const std::string name(featureName(f)), image(featureName(mirrorFeature(f)));
        const bool sided = name.find("Left") != std::string::npos || name.find("Right") != std::string::npos;
        CHECK((image != name) == sided);
    }
}

TEST_CASE("a symmetric pair of sheets mirrors point for point, the shared column is on the plane", "[edit][mirror]") {
    SurfaceModel model;
    model.features = {sheet(0, -3.0), sheet(1, 0.0)};  // x in [-3, 0] and [0, 3]: column x = 0 shared
    const SharedPoints shared = SharedPoints::find(&model, nullptr);
    REQUIRE(shared.logicalCount() == 28);
    const MirrorMap map = MirrorMap::build(&model, nullptr, shared);
    CHECK(map.statistics().exactPairs == 12);
    CHECK(map.statistics().exactOnPlane == 4);
    CHECK(map.statistics().unmatched == 0);
    for (int i = 0; i < 4; ++i) {
        // (i, j) of the left sheet at x = j - 3 mirrors to (i, 3 - j) of the right one at x = 3 - j.
        for (int j = 0; j < 3; ++j)
            CHECK(map.mirrorOf(shared.logicalPoint({Kind::Surface, 0, i, j})) ==
                  shared.logicalPoint({Kind::Surface, 1, i, 3 - j}));
        const int onPlane = shared.logicalPoint({Kind::Surface, 0, i, 3});
        CHECK(map.onPlane(onPlane));
        CHECK(map.match(onPlane) == MirrorMatch::Exact);
    }
    CHECK(map.mirrorOf(-1) == -1);
    CHECK(map.mirrorOf(28) == -1);

    // A bump on one side only: the geometric stages leave it unmatched within 1e-6, the fallback
    // pairs it when the bump is under the fallback tolerance.
    model.features[0] = sheet(0, -3.0, 0.05);  // 0.05 / diagonal (~4.2) ~ 1.2e-2
    const SharedPoints bumped = SharedPoints::find(&model, nullptr);
    const int bump = bumped.logicalPoint({Kind::Surface, 0, 1, 1});
    const int image = bumped.logicalPoint({Kind::Surface, 1, 1, 2});
    MirrorOptions strict;
    strict.fallbackTolerance = 1e-3;
    CHECK(MirrorMap::build(&model, nullptr, bumped, strict).mirrorOf(bump) == -1);
    CHECK(MirrorMap::build(&model, nullptr, bumped, strict).statistics().unmatched == 2);
    MirrorOptions loose;
    loose.fallbackTolerance = 2e-2;
    const MirrorMap fallback = MirrorMap::build(&model, nullptr, bumped, loose);
    CHECK(fallback.mirrorOf(bump) == image);
    CHECK(fallback.mirrorOf(image) == bump);
    CHECK(fallback.fromFallback(bump));
    CHECK(fallback.statistics().nearestPairs == 1);  // these sheets are not the document's features
}

TEST_CASE("the generic face's mirror map: statistics, one-to-one, feature pairs", "[edit][mirror]") {
    const FaceDocument doc = test::openGeneric();
    const MirrorMap& map = doc.mirrorMap();
    const MirrorStatistics& s = map.statistics();
    WARN("generic face: " << s.logicalPoints << " logical points; exact pairs " << s.exactPairs << ", exact on plane "
                          << s.exactOnPlane << ", net-correspondence pairs " << s.netPairs << " (+" << s.netOnPlane
                          << " on plane), nearest pairs " << s.nearestPairs << " (+" << s.nearestOnPlane
                          << " on plane), unmatched " << s.unmatched << ", largest fallback error "
                          << s.maxFallbackError << " of the diagonal, cross-check rejections " << s.rejectedByFeatures);
    CHECK(s.logicalPoints == doc.logicalCount());
    CHECK(s.matched() + s.unmatched == s.logicalPoints);
    // Today's figures (assets/generic_face.*: 8,309 logical points): 1,656 exact, 8,231 in all.
    // The scan is not symmetric, so the harmonised knots of left and right patches differ.
    CHECK(s.exactPairs * 2 + s.exactOnPlane >= 1550);
    CHECK(s.matched() >= 8100);
    CHECK(s.unmatched <= 120);
    CHECK(s.maxFallbackError <= MirrorOptions{}.fallbackTolerance);

    const double diagonal = doc.diagonal();
    int netCrossChecked = 0;
    for (int l = 0; l < doc.logicalCount(); ++l) {
        const int m = map.mirrorOf(l);
        const glm::dvec3 p = doc.position(l);
        if (p.x == 0.0) CHECK(m == l);  // on the plane exactly: its own image
        if (m < 0) continue;
        CHECK(map.mirrorOf(m) == l);  // one-to-one
        const glm::dvec3 q = doc.position(m);
        const double error = glm::length(q - glm::dvec3(-p.x, p.y, p.z)) / diagonal;
        if (map.match(l) == MirrorMatch::Exact) CHECK(error <= 1e-6);
        CHECK(error <= 1e-2);
        // Every partner lies in the mirror feature of one of the point's features.
        bool agrees = false;
        for (const ControlPointRef& a : doc.copies(l))
            for (const ControlPointRef& b : doc.copies(m))
                if (a.kind == b.kind &&
                    (a.kind == Kind::Surface ? mirrorFeature(static_cast<SurfaceFeatureID>(a.feature)) == b.feature
                                             : mirrorFeature(static_cast<CurveFeatureID>(a.feature)) == b.feature))
                    agrees = true;
        CHECK(agrees);
        netCrossChecked += map.match(l) == MirrorMatch::NetCorrespondence;
    }
    CHECK(netCrossChecked == 2 * s.netPairs + s.netOnPlane);
    // A point inside the left cheek has its partner inside the right cheek.
    const int l = doc.logicalPoint({Kind::Surface, sfLeftCheek, 12, 8});
    const int r = map.mirrorOf(l);
    REQUIRE(r >= 0);
    CHECK(doc.copies(r).size() == 1);
    CHECK(doc.copies(r)[0].feature == sfRightCheek);
}

TEST_CASE("mirror editing moves both sides, a point on the plane keeps its x", "[edit][mirror]") {
    FaceDocument doc = test::openGeneric();
    EditHistory history(doc);
    history.setMirrorEnabled(true);
    const MirrorMap& map = doc.mirrorMap();
    const int l = doc.logicalPoint({Kind::Surface, sfLeftCheek, 12, 8});
    const int m = map.mirrorOf(l);
    REQUIRE(m >= 0);
    REQUIRE(m != l);
    const glm::dvec3 pl = doc.position(l), pm = doc.position(m);
    const std::vector<int> one{l};
    Result<ChangedRanges> moved = history.moveBy(one, {0.5, 0.25, -0.125});
    REQUIRE(moved.ok());
    CHECK(doc.position(l) == pl + glm::dvec3(0.5, 0.25, -0.125));
    CHECK(doc.position(m) == pm + glm::dvec3(-0.5, 0.25, -0.125));
    CHECK(moved->pointCount() == static_cast<int>(doc.copies(l).size() + doc.copies(m).size()));

    // On the plane: only y and z move.
    int centre = -1;
    for (int k = 0; k < doc.logicalCount() && centre < 0; ++k)
        if (map.onPlane(k)) centre = k;
    REQUIRE(centre >= 0);
    const glm::dvec3 pc = doc.position(centre);
    const std::vector<int> c{centre};
    REQUIRE(history.moveBy(c, {1.0, 2.0, 3.0}).ok());
    CHECK(doc.position(centre) == pc + glm::dvec3(0.0, 2.0, 3.0));
    history.setMirrorEnabled(false);
    REQUIRE(history.moveBy(c, {1.0, 0.0, 0.0}).ok());
    CHECK(doc.position(centre).x == pc.x + 1.0);  // without mirror the whole move applies

    // Both points selected: each moves once, as a target.
    history.setMirrorEnabled(true);
    const std::vector<int> both{l, m};
    REQUIRE(history.moveBy(both, {0.0, 1.0, 0.0}).ok());
    CHECK(doc.position(l) == pl + glm::dvec3(0.5, 1.25, -0.125));
    CHECK(doc.position(m) == pm + glm::dvec3(-0.5, 1.25, -0.125));

    // set-position mirrors x; set-weight applies to both; undo restores both.
    REQUIRE(history.setPosition(l, {-3.0, 1.0, 2.0}).ok());
    CHECK(doc.position(l) == glm::dvec3(-3.0, 1.0, 2.0));
    CHECK(doc.position(m) == glm::dvec3(3.0, 1.0, 2.0));
    REQUIRE(history.setWeight(one, 2.0).ok());
    CHECK(doc.weight(m) == 2.0);
    for (int k = 0; k < 6; ++k) REQUIRE(history.undo().ok());
    CHECK(doc.position(l) == pl);
    CHECK(doc.position(m) == pm);
    CHECK(doc.position(centre) == pc);
}
