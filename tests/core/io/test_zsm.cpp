#include "core/io/zsm.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

using namespace mf;

namespace {

// A surface's lines in the document's syntax; the u/v knot lines come from `uKnots`/`vKnots`.
std::string surfaceLines(int id, const std::string& description, int rows, int cols, const std::vector<double>& uKnots,
                         const std::vector<double>& vKnots) {
    const std::string s = std::to_string(id);
    std::string text = "s " + s + " " + description + "\nr " + s + " " + std::to_string(rows) + "\nc " + s + " " +
                       std::to_string(cols) + "\nd " + s + " 4\no " + s + " 4\n";
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < cols; ++j)
            text += "* " + s + " " + std::to_string(i) + " " + std::to_string(j) + " " + std::to_string(j) + " " +
                    std::to_string(i) + " " + std::to_string(id) + " 1\n";
    text += "| " + s + " " + std::to_string(uKnots.size()) + "\n";
    for (size_t k = 0; k < uKnots.size(); ++k) text += "> " + s + " " + std::to_string(k) + " " + formatNumber(uKnots[k]) + "\n";
    text += "- " + s + " " + std::to_string(vKnots.size()) + "\n";
    for (size_t k = 0; k < vKnots.size(); ++k) text += "^ " + s + " " + std::to_string(k) + " " + formatNumber(vKnots[k]) + "\n";
    return text;
}

const std::vector<double> kBezierKnots = {0, 0, 0, 0, 1, 1, 1, 1};

// 21 surfaces; the document's sample lines (Appendix A (b)) appear verbatim: `f 21 number of
// features`, `s 0 Left Upper Eyebrow`, `r 0 4`, `c 0 9`, `d 0 4`, `o 1 4`, `| 0 8`,
// `> 3 5 0.333333`, `- 5 12`, `^ 6 4 0.071429`.
std::string documentModel() {
    std::string text = "# This is the comment line\n# Author: Xu ZHANG\n# Created: 22 June 2011\nf 21 number of features\n";
    const std::vector<double> nineColumns = {0, 0, 0, 0, 1.0 / 6, 2.0 / 6, 0.5, 4.0 / 6, 5.0 / 6, 1, 1, 1, 1};
    text += surfaceLines(0, "Left Upper Eyebrow", 4, 9, kBezierKnots, nineColumns);
    for (int id = 1; id < 21; ++id) {
        std::vector<double> u = kBezierKnots, v = kBezierKnots;
        int rows = 4, cols = 4;
        if (id == 3) rows = 6, u = {0, 0, 0, 0, 0.1, 0.333333, 1, 1, 1, 1};
        if (id == 5) cols = 8, v = {0, 0, 0, 0, 0.2, 0.4, 0.6, 0.8, 1, 1, 1, 1};
        if (id == 6) cols = 5, v = {0, 0, 0, 0, 0.071429, 1, 1, 1, 1};
        text += surfaceLines(id, "surface " + std::to_string(id), rows, cols, u, v);
    }
    return text;
}

Surface<double> patch(int rows, int cols, double weight) {
    Surface<double> s;
    s.rows = rows;
    s.cols = cols;
    s.knotsU = clampedUniformKnots<double>(rows, 3);
    s.knotsV = clampedUniformKnots<double>(cols, 3);
    for (int i = 0; i < rows; ++i)
        for (int j = 0; j < cols; ++j)
            s.controlPoints.push_back(homogeneous(Vec3<double>(j * 0.7, i * 1.3, std::sin(i + j) / 3), (i + j) % 3 ? 1.0 : weight));
    return s;
}

std::string mustFormat(const SurfaceModel& model) {
    auto text = formatZsm(model);
    REQUIRE(text.ok());
    return *text;
}

}  // namespace

TEST_CASE("ZSM: the document's syntax and samples read", "[io][zsm]") {
    const std::string text = documentModel();
    for (const char* sample : {"\nf 21 number of features\n", "\ns 0 Left Upper Eyebrow\n", "\nr 0 4\n", "\nc 0 9\n",
                               "\nd 0 4\n", "\no 1 4\n", "\n| 0 8\n", "\n> 3 5 0.333333\n", "\n- 5 12\n", "\n^ 6 4 0.071429\n"})
        REQUIRE(text.find(sample) != std::string::npos);
    const auto model = parseZsm(text, "face.zsm");
    REQUIRE(model.ok());
    CHECK(model->comments == std::vector<std::string>{"This is the comment line", "Author: Xu ZHANG", "Created: 22 June 2011"});
    CHECK(model->countDescription == "number of features");
    REQUIRE(model->features.size() == 21);
    const SurfaceFeature& first = model->features[0];
    CHECK(first.id == sfLeftUpperEyebrow);
    CHECK(first.description == "Left Upper Eyebrow");
    CHECK(first.surface.rows == 4);
    CHECK(first.surface.cols == 9);
    CHECK(first.surface.degreeU == 3);
    CHECK(first.surface.degreeV == 3);
    CHECK(first.surface.at(2, 7) == Vec4<double>(7, 2, 0, 1));
    CHECK(model->features[3].surface.knotsU[5] == 0.333333);
    CHECK(model->features[5].surface.knotsV.size() == 12);
    CHECK(model->features[6].surface.knotsV[4] == 0.071429);
    CHECK(model->features[20].id == sfNostril);
}

TEST_CASE("ZSM: X Y Z are Cartesian, stored homogeneous as (W*X, W*Y, W*Z, W)", "[io][zsm]") {
    std::string text = "f 1 one\ns 0 weighted\nr 0 2\nc 0 2\nd 0 4\no 0 2\n"
                       "* 0 0 0 0 0 0 1\n* 0 0 1 1 0 4 0.5\n* 0 1 0 0 2 0 2\n* 0 1 1 1 1 1 1\n"
                       "| 0 4\n> 0 0 0\n> 0 1 0\n> 0 2 1\n> 0 3 1\n- 0 4\n^ 0 0 0\n^ 0 1 0\n^ 0 2 1\n^ 0 3 1\n";
    const auto model = parseZsm(text, "w.zsm");
    REQUIRE(model.ok());
    const Surface<double>& s = model->features[0].surface;
    CHECK(s.degreeU == 1);
    CHECK(s.at(0, 1) == Vec4<double>(0.5, 0, 2, 0.5));
    CHECK(s.at(1, 0) == Vec4<double>(0, 4, 0, 2));
    CHECK(surfacePoint(s, 0.0, 1.0) == Vec3<double>(1, 0, 4));  // corners interpolate the Cartesian points
    CHECK(surfacePoint(s, 1.0, 0.0) == Vec3<double>(0, 2, 0));
}

TEST_CASE("ZSM: write, read, write gives identical bytes and the same surfaces", "[io][zsm]") {
    SurfaceModel model;
    model.comments = {"MimicFace round trip"};
    for (int id = 0; id < kSurfaceFeatureCount; ++id)
        model.features.push_back({SurfaceFeatureID{id}, std::string(featureDescription(SurfaceFeatureID{id})),
                                  patch(4 + id % 3, 5 + id % 4, id % 2 ? 0.37 + id : 1.0)});
    const std::string first = mustFormat(model);
    const auto read = parseZsm(first, "round.zsm");
    REQUIRE(read.ok());
    CHECK(mustFormat(*read) == first);
    for (size_t i = 0; i < model.features.size(); ++i) {
        const Surface<double>& a = model.features[i].surface;
        const Surface<double>& b = read->features[i].surface;
        CHECK(b.knotsU == a.knotsU);
        CHECK(b.knotsV == a.knotsV);
        for (double u : {0.0, 0.25, 0.6, 1.0})
            for (double v : {0.0, 0.5, 0.9, 1.0}) {
                CHECK(glm::length(surfacePoint(a, u, v) - surfacePoint(b, u, v)) <= 1e-14 * 10);
                if (i % 2 == 0) CHECK(surfacePoint(a, u, v) == surfacePoint(b, u, v));
            }
    }
}

TEST_CASE("ZSM: surfaces with different u and v degrees are refused by the writer", "[io][zsm]") {
    SurfaceModel model;
    model.features.push_back({sfLeftUpperEyebrow, "a", patch(4, 4, 1.0)});
    model.features[0].surface.degreeV = 2;
    model.features[0].surface.knotsV = clampedUniformKnots<double>(4, 2);
    const auto text = formatZsm(model);
    REQUIRE(!text.ok());
    CHECK(text.error().message == "surface 0 has degrees 3 (u) and 2 (v): a ZSM file stores one order per surface");
}

TEST_CASE("ZSM: writing is atomic and refuses an invalid model", "[io][zsm]") {
    const std::string path = (std::filesystem::temp_directory_path() / "mimicface-test-zsm.zsm").string();
    std::remove(path.c_str());
    SurfaceModel bad;
    bad.features.push_back({sfLeftUpperEyebrow, "a", patch(4, 5, 1.0)});
    bad.features[0].surface.at(3, 4).w = -2;
    CHECK(writeZsm(path, bad).message() == path + ": nothing written: invalid surface model: surface 0: control point "
                                                  "(3,4) has weight -2: weights must be finite and > 0");
    CHECK(!std::filesystem::exists(path));

    SurfaceModel good;
    good.features.push_back({sfLeftUpperEyebrow, "a", patch(5, 4, 2.5)});
    REQUIRE(writeZsm(path, good).ok());
    const auto read = readZsm(path);
    REQUIRE(read.ok());
    CHECK(mustFormat(*read) == mustFormat(good));
    std::remove(path.c_str());
}

TEST_CASE("ZSM: errors name the surface, the index and the net", "[io][zsm]") {
    std::string text = "f 8 number of features\n";
    for (int id = 0; id < 8; ++id) text += surfaceLines(id, "s", 4, 9, kBezierKnots, std::vector<double>{0, 0, 0, 0, 0.2, 0.4, 0.6, 0.8, 0.9, 1, 1, 1, 1});
    const long line = std::count(text.begin(), text.end(), '\n') + 1;
    text += "* 7 3 12 0 0 0 1\n";
    const auto model = parseZsm(text, "face.zsm");
    REQUIRE(!model.ok());
    CHECK(model.error().message ==
          "face.zsm:" + std::to_string(line) + ": surface 7 control point (3,12) is outside the 4 x 9 net");
}
