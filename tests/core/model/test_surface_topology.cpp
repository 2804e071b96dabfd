#include "core/model/surface_topology.h"

#include <catch2/catch.hpp>

using namespace mf;

namespace {

// A square of four curves around vertices 0 (bottom-left), 1, 2, 3 (top-left): curve 0 runs
// 0 -> 4 -> 1, curve 1 runs 1 -> 2, curve 2 runs 3 -> 2, curve 3 runs 0 -> 3; the rest unused.
std::vector<CurveDataPoints> square() {
    std::vector<CurveDataPoints> seg(kCurveFeatureCount);
    for (int id = 0; id < kCurveFeatureCount; ++id) seg[static_cast<size_t>(id)] = {CurveFeatureID{id}, "c", {8, 9}};
    seg[0].vertices = {0, 4, 1};
    seg[1].vertices = {1, 2};
    seg[2].vertices = {3, 2};
    seg[3].vertices = {0, 3};
    seg[4].vertices = {5, 6, 5};  // closed
    return seg;
}

const std::vector<int> kLandmarks = {0, 1, 2, 3};

std::string surfacesUsing(const std::string& patch) {
    std::string s;
    for (int id = 0; id < kSurfaceFeatureCount; ++id) s += "surface " + std::to_string(id) + " " + patch + std::to_string(id) + " whole\n";
    return s;
}

std::string squarePatches(int count) {
    std::string s;
    for (int k = 0; k < count; ++k) {
        const std::string p = "patch p" + std::to_string(k);
        s += p + " bottom 0/0/1\n" + p + " right 1/1/2\n" + p + " top 2/3/2\n" + p + " left 3/0/3\n";
    }
    return s;
}

}  // namespace

TEST_CASE("topology: patches, pieces, points, halves", "[model][topology]") {
    const auto seg = square();
    const std::string text = "point A 0\npoint TL lm3\n" + squarePatches(kSurfaceFeatureCount) +
                             "patch q bottom 0/A/4 0/4/1\npatch q right 1/start/end\npatch q top 2/TL/2\npatch q left 3/A/TL\n" +
                             "patch lens bottom 4/start/6\npatch lens right @6\npatch lens top 4/end/6\npatch lens left @5\n";
    std::string surfaces = surfacesUsing("p");
    auto t = parseFaceTopology(text + surfaces, "t.txt", kLandmarks, seg);
    if (!t) FAIL(t.error().message);
    REQUIRE(t->surfaces.size() == static_cast<size_t>(kSurfaceFeatureCount));
    const PatchTopology& q = t->patches[static_cast<size_t>(kSurfaceFeatureCount)];
    CHECK(q.name == "q");
    REQUIRE(q.sides[kBottom].pieces.size() == 2);
    CHECK(q.sides[kBottom].pieces[1].from == 1);
    CHECK(q.sides[kBottom].pieces[1].to == 2);
    const PatchTopology& lens = t->patches.back();
    CHECK(lens.sides[kRight].collapsedVertex == 6);
    CHECK(lens.sides[kTop].pieces[0].from == 2);  // end of the closed curve
    CHECK(lens.sides[kTop].pieces[0].to == 1);
}

TEST_CASE("topology errors name the file, line and rule", "[model][topology]") {
    const auto seg = square();
    auto error = [&](const std::string& text) {
        auto t = parseFaceTopology(text, "t.txt", kLandmarks, seg);
        return t ? std::string("(no error)") : t.error().message;
    };
    CHECK(error("patch p sideways 0/0/1\n") == "t.txt:1: 'sideways' is not a side (bottom, right, top or left)");
    CHECK(error("patch p bottom 0/0/7\n") == "t.txt:1: vertex 7 (7) is not a data point of curve 0 (c)");
    CHECK(error("patch p bottom 4/5/6\n") == "t.txt:1: vertex 5 (5) occurs twice on curve 4 (c); write start or end");
    CHECK(error("patch p bottom 0/0/4 1/1/2\n") == "t.txt:1: piece '1/1/2' starts at vertex 1, not where the piece before it ends (vertex 4)");
    CHECK(error("patch p bottom 0/0/0\n") == "t.txt:1: piece '0/0/0' is empty (it starts where it ends)");
    CHECK(error("patch p bottom 0-0-1\n") == "t.txt:1: '0-0-1' is not a piece CURVE/FROM/TO or @VERTEX");
    CHECK(error("patch p bottom 0/0/1\npatch p bottom 0/0/1\n") == "t.txt:2: patch p bottom is already defined on line 1");
    CHECK(error("patch p bottom @1 0/0/1\n") == "t.txt:1: a collapsed side @VERTEX stands alone");
    CHECK(error("patch p bottom 0/0/1\npatch p right 1/1/2\npatch p top 2/3/2\npatch p left 3/3/0\n") ==
          "t.txt:4: patch p bottom-left corner: bottom has vertex 0, left has vertex 3");
    CHECK(error("patch p bottom 0/0/1\n") == "t.txt: patch p has no right side");
    CHECK(error("surface 0 nowhere whole\n") == "t.txt:1: patch nowhere is not defined (before this line)");
    CHECK(error(squarePatches(1) + "surface 0 p0 lower\nsurface 1 p0 whole\n") == "t.txt:6: patch p0 is already used by surface 0");
    CHECK(error(squarePatches(1) + "surface 0 p0 top\n") == "t.txt:5: 'top' is not a part (whole, lower or upper)");
    CHECK(error(squarePatches(1) + "surface 21 p0 whole\n") == "t.txt:5: '21' is not a surface feature ID (0 to 20)");
    CHECK(error(squarePatches(1) + "surface 0 p0 whole\n") == "t.txt: surface 1 (sfRightUpperEyebrow) is not defined");
    CHECK(error("facet 1\n") == "t.txt:1: unknown keyword 'facet' (point, patch or surface)");
}
