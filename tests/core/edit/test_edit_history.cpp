#include "core/edit/edit_history.h"

#include "core/io/zcm.h"
#include "core/io/zsm.h"
#include "core/model/fidelity.h"
#include "tests/core/edit/edit_test_support.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

using namespace mf;
using Kind = ControlPointRef::Kind;

namespace {

std::vector<glm::dvec4> allStored(const FaceDocument& doc) {
    std::vector<glm::dvec4> out;
    for (const SurfaceFeature& f : doc.surfaces()->features)
        out.insert(out.end(), f.surface.controlPoints.begin(), f.surface.controlPoints.end());
    for (const CurveFeature& f : doc.curves()->features)
        out.insert(out.end(), f.curve.controlPoints.begin(), f.curve.controlPoints.end());
    return out;
}

bool bitIdentical(const std::vector<glm::dvec4>& a, const std::vector<glm::dvec4>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::dvec4)) == 0;
}

int sharedWithCurve(const FaceDocument& doc) {
    for (int l = 0; l < doc.logicalCount(); ++l) {
        int surfaces = 0, curves = 0;
        for (const ControlPointRef& ref : doc.copies(l)) ++(ref.kind == Kind::Surface ? surfaces : curves);
        if (surfaces >= 2 && curves >= 1) return l;
    }
    return -1;
}

// The ranges a set of logical points' copies make.
ChangedRanges rangesOf(const FaceDocument& doc, std::span<const int> logicals) {
    ChangedRanges r;
    for (int l : logicals)
        for (const ControlPointRef& ref : doc.copies(l))
            if (ref.kind == Kind::Surface)
                r.addSurface(
                    ref.feature,
                    ref.row * doc.surfaces()->features[static_cast<size_t>(ref.feature)].surface.cols + ref.col);
            else
                r.addCurve(ref.feature, ref.col);
    return r;
}

}  // namespace

TEST_CASE("a drag is one undo step, it moves exactly the copies of the point, undo is bit-identical",
          "[edit][history]") {
    FaceDocument doc = test::openGeneric();
    EditHistory history(doc);
    const int l = sharedWithCurve(doc);
    REQUIRE(l >= 0);
    const std::vector<glm::dvec4> before = allStored(doc);
    const glm::dvec3 start = doc.position(l);
    const std::vector<int> points{l};
    REQUIRE(history.beginDrag(points).ok());
    CHECK(history.dragging());
    // Many mouse events with awkward fractions: positions come from the start, not accumulated.
    ChangedRanges reported;
    for (int event = 1; event <= 50; ++event) {
        Result<ChangedRanges> r = history.updateDrag(glm::dvec3(0.1, -0.07, 0.013) * (event / 7.0));
        REQUIRE(r.ok());
        CHECK(*r == rangesOf(doc, points));
        reported.merge(*r);
    }
    CHECK(history.endDrag().empty());
    CHECK_FALSE(history.dragging());
    CHECK(history.undoDepth() == 1);
    CHECK(history.undoDescription() == "drag 1 point");
    CHECK(doc.position(l) == start + glm::dvec3(0.1, -0.07, 0.013) * (50 / 7.0));

    // Exactly the copies changed.
    const std::vector<glm::dvec4> after = allStored(doc);
    size_t differing = 0;
    for (size_t i = 0; i < after.size(); ++i) differing += std::memcmp(&after[i], &before[i], sizeof(glm::dvec4)) != 0;
    CHECK(differing == doc.copies(l).size());
    for (const ControlPointRef& ref : doc.copies(l)) CHECK(doc.stored(ref) == doc.homogeneousPoint(l));

    Result<ChangedRanges> undone = history.undo();
    REQUIRE(undone.ok());
    CHECK(*undone == reported);
    CHECK(bitIdentical(allStored(doc), before));
    CHECK(history.canRedo());
    Result<ChangedRanges> redone = history.redo();
    REQUIRE(redone.ok());
    CHECK(*redone == reported);
    CHECK(bitIdentical(allStored(doc), after));
}

TEST_CASE("undo restores the original bytes of the saved file", "[edit][history]") {
    test::ScratchDir dir;
    FaceDocument doc = test::openGenericCopy(dir);
    EditHistory history(doc);
    const std::string originalZsm = test::readFile(dir.file("face.zsm"));
    const std::string originalZcm = test::readFile(dir.file("face.zcm"));
    const int l = sharedWithCurve(doc);
    const std::vector<int> points{l, l + 1, l + 2};
    REQUIRE(history.moveBy(points, {0.3, 0.1, -0.2}).ok());
    REQUIRE(history.setWeight(points, 1.7).ok());
    REQUIRE(doc.saveAll().ok());
    CHECK(test::readFile(dir.file("face.zsm")) != originalZsm);
    CHECK(test::readFile(dir.file("face.zcm")) != originalZcm);
    REQUIRE(history.undo().ok());
    REQUIRE(history.undo().ok());
    CHECK(doc.dirty());  // undoing is a change since the last save
    REQUIRE(doc.saveAll().ok());
    CHECK(test::readFile(dir.file("face.zsm")) == originalZsm);
    CHECK(test::readFile(dir.file("face.zcm")) == originalZcm);
}

TEST_CASE("weights <= 0, NaN and infinities are refused with a clear message, nothing changes", "[edit][history]") {
    FaceDocument doc = test::openGeneric();
    EditHistory history(doc);
    const std::vector<glm::dvec4> before = allStored(doc);
    const std::vector<int> points{3};
    for (double bad : {0.0, -1.0, -0.0, double(NAN), double(INFINITY), -double(INFINITY)}) {
        Result<ChangedRanges> r = history.setWeight(points, bad);
        REQUIRE_FALSE(r.ok());
        CHECK(r.error().message.find("refused: weights must be finite and > 0") != std::string::npos);
        CHECK(r.error().message.rfind("weight ", 0) == 0);
    }
    CHECK(history.setWeight(points, -2.5).error().message == "weight -2.5 refused: weights must be finite and > 0");
    CHECK(bitIdentical(allStored(doc), before));
    CHECK_FALSE(history.canUndo());
    CHECK_FALSE(doc.dirty());
    REQUIRE(history.beginDrag(points).ok());
    CHECK_FALSE(history.updateDragWeight(NAN).ok());
    CHECK_FALSE(history.updateDragWeight(0.0).ok());
    history.cancelDrag();

    // A valid weight keeps the Cartesian position.
    const glm::dvec3 p = doc.position(3);
    REQUIRE(history.setWeight(points, 2.5).ok());
    CHECK(doc.weight(3) == 2.5);
    CHECK(glm::length(doc.position(3) - p) <= 1e-15 * glm::length(p));
    CHECK(history.undoDescription() == "set weight of 1 point");
}

TEST_CASE("non-finite positions, unknown points and edits during a drag are refused", "[edit][history]") {
    FaceDocument doc = test::openGeneric();
    EditHistory history(doc);
    const std::vector<int> points{0};
    CHECK(history.moveBy(points, {NAN, 0, 0}).error().message.find("finite") != std::string::npos);
    CHECK(history.setPosition(0, {0, INFINITY, 0}).error().message.find("finite") != std::string::npos);
    const std::vector<int> unknown{doc.logicalCount()};
    CHECK(history.moveBy(unknown, {1, 0, 0}).error().message.find("no control point") != std::string::npos);
    CHECK_FALSE(history.moveBy({}, {1, 0, 0}).ok());
    CHECK_FALSE(history.beginDrag(unknown).ok());
    CHECK_FALSE(history.updateDrag({1, 0, 0}).ok());  // no drag
    CHECK(history.undo().error().message == "nothing to undo");
    CHECK(history.redo().error().message == "nothing to redo");

    REQUIRE(history.beginDrag(points).ok());
    CHECK(history.moveBy(points, {1, 0, 0}).error().message.find("drag is in progress") != std::string::npos);
    CHECK_FALSE(history.undo().ok());
    CHECK_FALSE(history.beginDrag(points).ok());
    CHECK_FALSE(history.updateDrag({0, NAN, 0}).ok());
    history.endDrag();  // nothing moved: no step
    CHECK_FALSE(history.canUndo());
}

TEST_CASE("a new edit clears redo, undo and redo walk the steps in order", "[edit][history]") {
    FaceDocument doc = test::openGeneric();
    EditHistory history(doc);
    const glm::dvec3 p0 = doc.position(7);
    const std::vector<int> points{7};
    REQUIRE(history.moveBy(points, {1, 0, 0}).ok());
    REQUIRE(history.setPosition(7, {5, 5, 5}).ok());
    REQUIRE(history.moveBy(points, {0, 0, 1}).ok());
    CHECK(history.undoDepth() == 3);
    CHECK(history.undoDescription() == "move 1 point");
    REQUIRE(history.undo().ok());
    CHECK(doc.position(7) == glm::dvec3(5, 5, 5));
    REQUIRE(history.undo().ok());
    CHECK(doc.position(7) == p0 + glm::dvec3(1, 0, 0));
    CHECK(history.redoDepth() == 2);
    CHECK(history.redoDescription() == "set position of 1 point");
    REQUIRE(history.moveBy(points, {0, 2, 0}).ok());  // a new edit: redo is gone
    CHECK_FALSE(history.canRedo());
    CHECK(history.redoDescription().empty());
    REQUIRE(history.undo().ok());
    REQUIRE(history.undo().ok());
    CHECK(doc.position(7) == p0);
    CHECK_FALSE(history.canUndo());
    // A command that changes nothing makes no step.
    REQUIRE(history.moveBy(points, {0, 0, 0}).ok());
    CHECK(history.moveBy(points, {0, 0, 0})->empty());
    CHECK_FALSE(history.canUndo());
}

TEST_CASE("multi-point moves, cancelled drags, the step limit", "[edit][history]") {
    FaceDocument doc = test::openGeneric();
    EditHistory history(doc);
    const std::vector<glm::dvec4> before = allStored(doc);
    const std::vector<int> points{10, 20, 30, 20};  // 20 twice: moved once
    std::vector<glm::dvec3> start;
    for (int l : points) start.push_back(doc.position(l));
    Result<ChangedRanges> moved = history.moveBy(points, {0.5, 0.5, 0.5});
    REQUIRE(moved.ok());
    CHECK(*moved == rangesOf(doc, std::vector<int>{10, 20, 30}));
    CHECK(history.undoDescription() == "move 3 points");
    for (size_t k = 0; k < 3; ++k) CHECK(doc.position(points[k]) == start[k] + glm::dvec3(0.5));
    REQUIRE(history.undo().ok());
    CHECK(bitIdentical(allStored(doc), before));

    REQUIRE(history.beginDrag(points).ok());
    REQUIRE(history.updateDrag({3, 2, 1}).ok());
    REQUIRE(history.updateDragWeight(0.5).ok());
    CHECK(doc.weight(10) == 0.5);
    const ChangedRanges restored = history.cancelDrag();
    CHECK(restored == rangesOf(doc, std::vector<int>{10, 20, 30}));
    CHECK(bitIdentical(allStored(doc), before));
    CHECK_FALSE(history.canUndo());

    history.setMaxSteps(2);
    const std::vector<int> one{1};
    for (int k = 0; k < 4; ++k) REQUIRE(history.moveBy(one, {1, 0, 0}).ok());
    CHECK(history.undoDepth() == 2);
}

TEST_CASE("reset to generic: a point, a feature, the whole face", "[edit][history]") {
    FaceDocument doc = test::openGeneric();
    EditHistory history(doc);
    const std::vector<glm::dvec4> before = allStored(doc);
    const std::vector<int> nose = doc.logicalPointsOf(ModelKind::Surfaces, sfNose);
    const std::vector<int> one{nose[3]};
    REQUIRE(history.moveBy(nose, {0, 0, 1}).ok());
    REQUIRE(history.moveBy(std::vector<int>{0}, {0, 1, 0}).ok());
    REQUIRE(history.resetToGeneric(one).ok());
    CHECK(doc.copyValues(nose[3]) == doc.genericCopyValues(nose[3]));
    CHECK(doc.position(nose[4]) != cartesian(doc.genericStored(doc.copies(nose[4])[0])));
    Result<ChangedRanges> feature = history.resetFeatureToGeneric(ModelKind::Surfaces, sfNose);
    REQUIRE(feature.ok());
    std::vector<int> rest = nose;  // nose[3] is generic already: unchanged, unreported
    rest.erase(rest.begin() + 3);
    CHECK(*feature == rangesOf(doc, rest));
    for (int l : nose) CHECK(doc.copyValues(l) == doc.genericCopyValues(l));
    CHECK_FALSE(bitIdentical(allStored(doc), before));  // point 0 still moved
    REQUIRE(history.resetAllToGeneric().ok());
    CHECK(bitIdentical(allStored(doc), before));
    CHECK_FALSE(history.resetFeatureToGeneric(ModelKind::Curves, 99).ok());
    // Each reset is undoable.
    REQUIRE(history.undo().ok());
    CHECK(doc.position(0) != cartesian(before[0]));
}

TEST_CASE("edits keep the generic face watertight: moving every seam point keeps every seam closed",
          "[edit][history][generic-face]") {
    // Issue 5: a point on a boundary shared by surfaces (and the curve model) is one logical point.
    // Move every point that has copies in two or more surfaces, each by its own amount (up to half a
    // millimetre, an artist's nudge), then measure the seams the way `mimicface fidelity` does.
    FaceDocument doc = test::openGeneric();
    EditHistory history(doc);
    int moved = 0;
    for (int l = 0; l < doc.logicalCount(); ++l) {
        int surfaces = 0;
        for (const ControlPointRef& ref : doc.copies(l)) surfaces += ref.kind == Kind::Surface ? 1 : 0;
        if (surfaces < 2) continue;
        const int one[] = {l};
        REQUIRE(history.moveBy(one, glm::dvec3(0.05 * std::sin(l), 0.04 * std::cos(0.7 * l), 0.03 * std::sin(1.3 * l)))
                    .ok());
        ++moved;
    }
    CHECK(moved > 700);  // the seams' points (measured: 792)
    const BoundaryContinuity c = measureBoundaryContinuity(*doc.surfaces());
    INFO(moved << " seam points moved; largest gap " << c.g0Max << " cm over " << c.pairs.size() << " pairs");
    CHECK(c.pairs.size() >= 40);  // the seams are still found as seams
    CHECK(c.g0Max <= 1e-9);
}
