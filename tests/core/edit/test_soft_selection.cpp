#include "core/edit/soft_selection.h"

#include "core/edit/edit_history.h"
#include "core/model/feature_ids.h"
#include "tests/core/edit/edit_test_support.h"

#include <catch2/catch.hpp>

#include <glm/geometric.hpp>

#include <cstring>
#include <map>

using namespace mf;
using Kind = ControlPointRef::Kind;

namespace {

// The generic face's natural creases: the mouth line and the eye openings (the eyes against the
// lids above and the cheeks below).
const std::vector<std::pair<int, int>> kCreases = {
    {sfUpperLip, sfLowerLip}, {sfLeftEye, sfLeftLowerEyebrow}, {sfLeftEye, sfLeftCheek},
    {sfRightEye, sfRightLowerEyebrow}, {sfRightEye, sfRightCheek}};

int logicalAt(const FaceDocument& doc, int surface, int row, int col) {
    const int l = doc.logicalPoint({Kind::Surface, surface, row, col});
    REQUIRE(l >= 0);
    return l;
}

std::map<int, double> weightsOf(const EditHistory& history, std::vector<int> targets) {
    std::map<int, double> out;
    for (const auto& [l, w] : history.movedPoints(targets)) out[l] = w;
    return out;
}

double weightOf(const std::map<int, double>& weights, int logical) {
    const auto it = weights.find(logical);
    return it == weights.end() ? 0.0 : it->second;
}

bool copiesAgree(const FaceDocument& doc) {
    for (int l = 0; l < doc.logicalCount(); ++l) {
        const std::vector<glm::dvec4> values = doc.copyValues(l);
        for (const glm::dvec4& v : values)
            if (std::memcmp(&v, &values.front(), sizeof v) != 0) return false;
    }
    return true;
}

}  // namespace

TEST_CASE("soft selection: Blender's falloff curves", "[edit][soft]") {
    // At half the radius (t = 0.5).
    CHECK(falloffWeight(Falloff::Smooth, 1, 2) == Approx(0.5));
    CHECK(falloffWeight(Falloff::Sphere, 1, 2) == Approx(std::sqrt(0.75)));
    CHECK(falloffWeight(Falloff::Root, 1, 2) == Approx(std::sqrt(0.5)));
    CHECK(falloffWeight(Falloff::Linear, 1, 2) == Approx(0.5));
    CHECK(falloffWeight(Falloff::Sharp, 1, 2) == Approx(0.25));
    CHECK(falloffWeight(Falloff::Constant, 1, 2) == 1.0);
    // Smooth at a quarter: t = 0.75, 3t^2 - 2t^3 = 0.84375; every curve 1 at the centre, 0 at the radius.
    CHECK(falloffWeight(Falloff::Smooth, 0.5, 2) == Approx(0.84375));
    for (Falloff f : kFalloffs) {
        INFO(falloffName(f));
        CHECK(falloffWeight(f, 0, 2) == 1.0);
        CHECK(falloffWeight(f, 2, 2) == 0.0);
        CHECK(falloffWeight(f, 3, 2) == 0.0);
        CHECK(falloffFromName(falloffName(f)) == f);
    }
    CHECK_FALSE(falloffFromName("gaussian"));
    CHECK_FALSE(checkSoftRadius(0).ok());
    CHECK_FALSE(checkSoftRadius(-1).ok());
    CHECK_FALSE(checkSoftRadius(std::nan("")).ok());
    CHECK(checkSoftRadius(0.5).ok());
}

TEST_CASE("soft selection: over the surface, the upper lip does not drag the lower lip", "[edit][soft]") {
    FaceDocument doc = test::openGeneric();
    EditHistory history(doc);
    history.setCreases(kCreases);
    const Surface<double>& upper = doc.surfaces()->features[sfUpperLip].surface;
    const Surface<double>& lower = doc.surfaces()->features[sfLowerLip].surface;
    // The upper lip's row next to the mouth line (v = 0 there) and the lower lip's (v = 1 there), mid-mouth.
    const int above = logicalAt(doc, sfUpperLip, upper.rows / 2, 1);
    const int below = logicalAt(doc, sfLowerLip, lower.rows / 2, lower.cols - 2);
    const double air = glm::distance(doc.position(above), doc.position(below));
    INFO("through the air: " << air << " cm");
    REQUIRE(air < 0.6);
    REQUIRE(history.setSoftSelection({true, 1.0, Falloff::Smooth, false}).ok());
    std::map<int, double> w = weightsOf(history, {above});
    CHECK(weightOf(w, above) == 1.0);
    CHECK(weightOf(w, below) == 0.0);
    CHECK(w.size() > 3);  // the upper lip's neighbourhood moves
    const int line = logicalAt(doc, sfUpperLip, upper.rows / 2, 0);  // on the mouth line
    CHECK(weightOf(w, line) > 0.0);                                  // the falloff reaches the crease...
    for (const auto& [l, weight] : w)                                // ...but no point of the lower lip's inside
        for (const ControlPointRef& ref : doc.copies(l))
            if (ref.kind == Kind::Surface && ref.feature == sfLowerLip) CHECK((ref.col == lower.cols - 1 || weight == 0));
    // The toggle lets it cross.
    REQUIRE(history.setSoftSelection({true, 1.0, Falloff::Smooth, true}).ok());
    CHECK(weightOf(weightsOf(history, {above}), below) > 0.0);
}

TEST_CASE("soft selection: closing an eyelid does not move the cheek below the eye opening", "[edit][soft]") {
    FaceDocument doc = test::openGeneric();
    EditHistory history(doc);
    history.setCreases(kCreases);
    const Surface<double>& eye = doc.surfaces()->features[sfLeftEye].surface;
    // The eye surface's middle column, next to its upper lid (v = 1) and its lower lid (v = 0).
    const int upperLid = logicalAt(doc, sfLeftEye, eye.rows / 2, eye.cols - 1);
    const int lowerLid = logicalAt(doc, sfLeftEye, eye.rows / 2, 0);
    // The lid above: the patch between the brow and the eye; its points nearest the opening's middle.
    const std::vector<glm::dvec3> positions = doc.logicalPositions();
    int lid = -1, cheek = -1;
    double lidDistance = 1e9, cheekDistance = 1e9;
    for (int l = 0; l < doc.logicalCount(); ++l)
        for (const ControlPointRef& ref : doc.copies(l)) {
            if (ref.kind != Kind::Surface || l == upperLid || l == lowerLid) continue;
            const double toUpper = glm::distance(positions[static_cast<size_t>(l)], positions[static_cast<size_t>(upperLid)]);
            const double toLower = glm::distance(positions[static_cast<size_t>(l)], positions[static_cast<size_t>(lowerLid)]);
            if (ref.feature == sfLeftLowerEyebrow && toUpper < lidDistance && doc.copies(l).size() == 1)
                lidDistance = toUpper, lid = l;
            if (ref.feature == sfLeftCheek && toLower < cheekDistance && doc.copies(l).size() == 1)
                cheekDistance = toLower, cheek = l;
        }
    REQUIRE(lid >= 0);
    REQUIRE(cheek >= 0);
    // Over the eye (creases crossed) the cheek is nearer than round the eye's corners (over skin).
    const SurfaceGraph graph = SurfaceGraph::build(doc, kCreases);
    const auto distanceTo = [&](bool crossing) {
        for (const auto& [l, d] : graph.within(std::vector<int>{upperLid, lid}, positions, 100.0, crossing))
            if (l == cheek) return d;
        return 1e9;
    };
    const double across = distanceTo(true), around = distanceTo(false);
    INFO("lid to cheek: " << across << " cm across the eye, " << around << " cm round it");
    REQUIRE(across < around);
    const double radius = (across + around) / 2;
    // Closing the lid (the upper lid's line and the lid above it move down): the cheek stays.
    REQUIRE(history.setSoftSelection({true, radius, Falloff::Smooth, false}).ok());
    CHECK(weightOf(weightsOf(history, {upperLid, lid}), cheek) == 0.0);
    REQUIRE(history.setSoftSelection({true, radius, Falloff::Smooth, true}).ok());
    CHECK(weightOf(weightsOf(history, {upperLid, lid}), cheek) > 0.0);
}

TEST_CASE("soft selection: one undo step, exact to the bit; seams stay closed", "[edit][soft]") {
    FaceDocument doc = test::openGeneric();
    EditHistory history(doc);
    history.setCreases(kCreases);
    REQUIRE(history.setSoftSelection({true, 2.0, Falloff::Smooth, false}).ok());
    const Surface<double>& nose = doc.surfaces()->features[sfNose].surface;
    const int target = logicalAt(doc, sfNose, nose.rows / 2, nose.cols / 2);
    const std::vector<glm::dvec3> before = doc.logicalPositions();
    const std::map<int, double> w = weightsOf(history, {target});
    auto moved = history.moveBy(std::vector<int>{target}, {0.5, 0, 0});
    REQUIRE(moved.ok());
    CHECK(history.undoDepth() == 1);
    CHECK(copiesAgree(doc));
    // Each point moved by its weight of the move, and only those.
    for (int l = 0; l < doc.logicalCount(); ++l) {
        const double expected = 0.5 * weightOf(w, l);
        CHECK(doc.position(l).x - before[static_cast<size_t>(l)].x == Approx(expected).margin(1e-12));
    }
    CHECK(w.size() > 20);
    REQUIRE(history.undo().ok());
    for (int l = 0; l < doc.logicalCount(); ++l)
        CHECK(std::memcmp(&before[static_cast<size_t>(l)], &doc.logicalPositions()[static_cast<size_t>(l)],
                          sizeof(glm::dvec3)) == 0);
    // A drag: weights fixed at its start, one step at its end.
    REQUIRE(history.beginDrag(std::vector<int>{target}).ok());
    REQUIRE(history.updateDrag({0, 0.2, 0}).ok());
    REQUIRE(history.updateDrag({0, 0.4, 0}).ok());
    history.endDrag();
    CHECK(history.undoDepth() == 1);
    CHECK(copiesAgree(doc));
    CHECK(doc.position(target).y - before[static_cast<size_t>(target)].y == Approx(0.4));
    // The inspector's field (set the one point's position): the same soft move.
    const glm::dvec3 to = doc.position(target) + glm::dvec3(0, 0, 0.3);
    REQUIRE(history.setPosition(target, to).ok());
    CHECK(history.undoDepth() == 2);
    CHECK(glm::distance(doc.position(target), to) < 1e-12);
}

TEST_CASE("soft selection with mirror editing: the mirror side gets the mirrored soft edit", "[edit][soft]") {
    FaceDocument doc = test::openGeneric();
    EditHistory history(doc);
    history.setCreases(kCreases);
    history.setMirrorEnabled(true);
    REQUIRE(history.setSoftSelection({true, 1.5, Falloff::Linear, false}).ok());
    const Surface<double>& cheek = doc.surfaces()->features[sfLeftCheek].surface;
    const int target = logicalAt(doc, sfLeftCheek, cheek.rows / 2, cheek.cols / 2);
    const int partner = doc.mirrorMap().mirrorOf(target);
    REQUIRE(partner >= 0);
    REQUIRE(partner != target);
    const std::vector<glm::dvec3> before = doc.logicalPositions();
    const std::map<int, double> w = weightsOf(history, {target});
    CHECK(weightOf(w, partner) == 1.0);
    REQUIRE(history.moveBy(std::vector<int>{target}, {0.3, 0.2, 0.1}).ok());
    const glm::dvec3 moved = doc.position(partner) - before[static_cast<size_t>(partner)];
    CHECK(moved.x == Approx(-0.3));
    CHECK(moved.y == Approx(0.2));
    // Every soft neighbour's partner moves by the mirrored share, unless it moves more on its own.
    int mirrored = 0;
    for (const auto& [l, weight] : w) {
        const int m = doc.mirrorMap().mirrorOf(l);
        if (m < 0 || m == l || weightOf(w, m) != weight) continue;
        const glm::dvec3 d = doc.position(l) - before[static_cast<size_t>(l)];
        const glm::dvec3 e = doc.position(m) - before[static_cast<size_t>(m)];
        CHECK(d.y == Approx(e.y).margin(1e-12));
        ++mirrored;
    }
    CHECK(mirrored > 10);
    CHECK(copiesAgree(doc));
}

TEST_CASE("soft selection: the radius changed mid-drag finds the neighbourhood again", "[edit][soft]") {
    FaceDocument doc = test::openGeneric();
    EditHistory history(doc);
    history.setCreases(kCreases);
    REQUIRE(history.setSoftSelection({true, 1.0, Falloff::Linear, false}).ok());
    const Surface<double>& nose = doc.surfaces()->features[sfNose].surface;
    const int target = logicalAt(doc, sfNose, nose.rows / 2, nose.cols / 2);
    const std::vector<glm::dvec3> before = doc.logicalPositions();
    const auto movedNow = [&] {
        int n = 0;
        for (int l = 0; l < doc.logicalCount(); ++l) n += doc.position(l) != before[static_cast<size_t>(l)];
        return n;
    };
    REQUIRE(history.beginDrag(std::vector<int>{target}).ok());
    REQUIRE(history.updateDrag({0.2, 0, 0}).ok());
    const int small = movedNow();
    REQUIRE(history.setDragRadius(3.0).ok());
    const int large = movedNow();
    CHECK(large > small);
    REQUIRE(history.setDragRadius(1.0).ok());
    CHECK(movedNow() == small);  // the points the larger radius moved are back
    CHECK_FALSE(history.setDragRadius(0).ok());
    history.endDrag();
    CHECK(history.undoDepth() == 1);
    REQUIRE(history.undo().ok());
    CHECK(movedNow() == 0);
}

TEST_CASE("a position drag sets its points, one undo step", "[edit][soft]") {
    FaceDocument doc = test::openGeneric();
    EditHistory history(doc);
    const std::vector<int> points = {0, 1, 2};
    const std::vector<glm::dvec3> before = doc.logicalPositions();
    REQUIRE(history.beginPositionDrag(points).ok());
    for (double t : {0.1, 0.2, 0.3}) {
        std::vector<glm::dvec3> to;
        for (int p : points) to.push_back(before[static_cast<size_t>(p)] + glm::dvec3(0, t, 0));
        REQUIRE(history.updateDragPositions(to).ok());
    }
    CHECK_FALSE(history.updateDrag({1, 0, 0}).ok());  // not a moving drag
    CHECK_FALSE(history.updateDragPositions(std::vector<glm::dvec3>(2)).ok());
    history.endDrag();
    CHECK(history.undoDepth() == 1);
    CHECK(doc.position(1).y == Approx(before[1].y + 0.3));
    REQUIRE(history.undo().ok());
    CHECK(doc.position(1) == before[1]);
}
