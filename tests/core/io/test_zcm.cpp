#include "core/io/zcm.h"

#include "core/io/model_text.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

using namespace mf;

namespace {

// Curve 0 in the document's exact syntax, with its samples (Appendix A (a)): 19 control points,
// 23 knots, lines in no particular order. The other control points and knots are made up.
std::string documentCurve0() {
    std::string text =
        "# This is a comment line\n"
        "h 34\n"
        "u 0 6 0.183562\n"
        "f 0 forehead\n"
        "c 0 4 -47.505901 62.636185 32.970329\n"
        "- 0 19\n"
        "= 0 23\n";
    for (int i = 0; i < 19; ++i)
        if (i != 4) text += "c 0 " + std::to_string(i) + " " + std::to_string(i * 5 - 45) + " 60.5 " + std::to_string(30 + i) + "\n";
    const double interior[15] = {0.0625, 0.125, 0.183562, 0.25, 0.3125, 0.375, 0.4375, 0.5,
                                 0.5625, 0.625, 0.6875, 0.75, 0.8125, 0.875, 0.9375};
    for (int i = 0; i < 23; ++i) {
        if (i == 6) continue;
        const double t = i < 4 ? 0 : i > 18 ? 1 : interior[i - 4];
        text += "u 0 " + std::to_string(i) + " " + formatNumber(t) + "\n";
    }
    return text;
}

// Curves 1..33: small cubic Bezier curves, so that the file holds the h 34 curves it declares.
std::string otherCurves() {
    std::string text;
    for (int id = 1; id < 34; ++id) {
        const std::string s = std::to_string(id);
        text += "f " + s + " curve " + s + "\n- " + s + " 4\n= " + s + " 8\n";
        for (int i = 0; i < 4; ++i) text += "c " + s + " " + std::to_string(i) + " " + std::to_string(i) + " " + s + " 0\n";
        for (int i = 0; i < 8; ++i) text += "u " + s + " " + std::to_string(i) + (i < 4 ? " 0\n" : " 1\n");
    }
    return text;
}

CurveFeature cubic(int id, double weight) {
    CurveFeature f{CurveFeatureID{id}, "curve " + std::to_string(id), {}};
    f.curve.degree = 3;
    f.curve.knots = {0, 0, 0, 0, 0.5, 1, 1, 1, 1};
    for (int i = 0; i < 5; ++i)
        f.curve.controlPoints.push_back(homogeneous(Vec3<double>(i * 0.1, 1.0 / 3.0, -1.25 * i), i == 2 ? weight : 1.0));
    return f;
}

std::string mustFormat(const CurveModel& model) {
    auto text = formatZcm(model);
    REQUIRE(text.ok());
    return *text;
}

}  // namespace

TEST_CASE("ZCM: the document's syntax and samples read", "[io][zcm]") {
    const auto model = parseZcm(documentCurve0() + otherCurves(), "face.zcm");
    REQUIRE(model.ok());
    CHECK(model->comments == std::vector<std::string>{"This is a comment line"});
    REQUIRE(model->features.size() == 34);
    const CurveFeature& forehead = model->features[0];
    CHECK(forehead.id == cfForehead);
    CHECK(forehead.description == "forehead");
    CHECK(forehead.curve.degree == 3);  // 23 knots - 19 control points = order 4
    CHECK(forehead.curve.numControlPoints() == 19);
    CHECK(forehead.curve.knots.size() == 23);
    CHECK(forehead.curve.knots[6] == 0.183562);
    CHECK(forehead.curve.controlPoints[4] == Vec4<double>(-47.505901, 62.636185, 32.970329, 1));
    CHECK(model->features[33].id == cfNoseBottomLine);
    CHECK(model->features[33].description == "curve 33");
}

TEST_CASE("ZCM: an optional fifth number on c lines is the weight", "[io][zcm]") {
    const auto model = parseZcm("h 1\nf 0 arc\n- 0 3\n= 0 6\nc 0 0 1 0 0\nc 0 1 1 1 0 0.7071067811865476\nc 0 2 0 1 0\n"
                                "u 0 0 0\nu 0 1 0\nu 0 2 0\nu 0 3 1\nu 0 4 1\nu 0 5 1\n",
                                "arc.zcm");
    REQUIRE(model.ok());
    const Curve<double>& c = model->features[0].curve;
    CHECK(c.degree == 2);
    CHECK(c.controlPoints[0] == Vec4<double>(1, 0, 0, 1));
    const double w = 0.7071067811865476;  // cos 45 degrees
    CHECK(c.controlPoints[1] == Vec4<double>(w, w, 0, w));  // stored homogeneous
    // A quarter circle: every point at distance 1 from the origin.
    for (double u : {0.1, 0.5, 0.9}) CHECK(glm::length(curvePoint(c, u)) == Approx(1).epsilon(1e-14));
}

TEST_CASE("ZCM: the writer omits W when all weights are 1", "[io][zcm]") {
    const CurveModel polynomial{{"MimicFace test"}, {cubic(0, 1.0)}};
    CHECK(mustFormat(polynomial) ==
          "# MimicFace test\n"
          "h 1\n"
          "f 0 curve 0\n"
          "- 0 5\n"
          "= 0 9\n"
          "c 0 0 0 0.3333333333333333 -0\n"
          "c 0 1 0.1 0.3333333333333333 -1.25\n"
          "c 0 2 0.2 0.3333333333333333 -2.5\n"
          "c 0 3 0.30000000000000004 0.3333333333333333 -3.75\n"
          "c 0 4 0.4 0.3333333333333333 -5\n"
          "u 0 0 0\nu 0 1 0\nu 0 2 0\nu 0 3 0\nu 0 4 0.5\nu 0 5 1\nu 0 6 1\nu 0 7 1\nu 0 8 1\n");
    const std::string rational = mustFormat(CurveModel{{}, {cubic(0, 2.0)}});
    CHECK(rational.find("c 0 0 0 0.3333333333333333 -0 1\n") != std::string::npos);
    CHECK(rational.find("c 0 2 0.2 0.3333333333333333 -2.5 2\n") != std::string::npos);  // Cartesian, then W
}

TEST_CASE("ZCM: write, read, write gives identical bytes and the same curves", "[io][zcm]") {
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> coordinate(-100, 100), weight(0.05, 20);
    CurveModel model{{"round trip", "  indented comment"}, {}};
    for (int id = 0; id < kCurveFeatureCount; ++id) {
        CurveFeature f = cubic(id, 1.0);
        for (auto& p : f.curve.controlPoints)
            p = homogeneous(Vec3<double>(coordinate(random), coordinate(random), coordinate(random)), id % 2 ? weight(random) : 1.0);
        model.features.push_back(f);
    }
    const std::string first = mustFormat(model);
    const auto read = parseZcm(first, "round.zcm");
    REQUIRE(read.ok());
    CHECK(read->comments == model.comments);
    CHECK(mustFormat(*read) == first);
    for (size_t i = 0; i < model.features.size(); ++i) {
        const Curve<double>& a = model.features[i].curve;
        const Curve<double>& b = read->features[i].curve;
        CHECK(b.knots == a.knots);
        for (double u : {0.0, 0.3, 0.5, 0.77, 1.0}) {
            const Vec3<double> d = curvePoint(a, u) - curvePoint(b, u);
            CHECK(glm::length(d) <= 1e-12 * 100);
            if (i % 2 == 0) CHECK(curvePoint(a, u) == curvePoint(b, u));  // weights 1: exact to the last bit
        }
    }
}

TEST_CASE("ZCM: orders other than 4 read; unsupported orders are refused clearly", "[io][zcm]") {
    const auto linear = parseZcm("h 1\nf 0 polyline\n- 0 3\n= 0 5\nc 0 0 0 0 0\nc 0 1 1 0 0\nc 0 2 1 1 0\n"
                                 "u 0 0 0\nu 0 1 0\nu 0 2 0.5\nu 0 3 1\nu 0 4 1\n",
                                 "line.zcm");
    REQUIRE(linear.ok());
    CHECK(linear->features[0].curve.degree == 1);
    CHECK(curvePoint(linear->features[0].curve, 0.75) == Vec3<double>(1, 0.5, 0));

    const auto tooHigh = parseZcm("h 1\nf 0 x\n- 0 2\n= 0 11\n", "high.zcm");
    REQUIRE(!tooHigh.ok());
    CHECK(tooHigh.error().message ==
          "high.zcm:4: curve 0 has 11 knots for 2 control points, so order 9; orders 2 to 8 (degree 1 to 7) are supported");
}

TEST_CASE("ZCM: all errors are reported, each with file and line", "[io][zcm]") {
    const auto model = parseZcm("h 2\nf 0 a\n- 0 4\n= 0 8\nc 0 0 0 0 0\nc 0 0 1 1 1\nc 0 9 0 0 0\nx 1 2\nc 0 1 0 0 0 -1\n", "bad.zcm");
    REQUIRE(!model.ok());
    CHECK(model.error().message ==
          "bad.zcm:8: unknown line type 'x' (a ZCM file has #, h, f, -, =, c and u lines)\n"
          "bad.zcm:9: curve 0 control point 1 has weight -1: weights must be > 0\n"
          "bad.zcm:1: the header declares 2 curves, but curve 1 has no 'f 1 DESCRIPTION' line\n"
          "bad.zcm:7: curve 0 control point 9 is outside 0..3\n"
          "bad.zcm:6: curve 0 control point 0 is given twice (first on line 5)\n"
          "bad.zcm:3: curve 0 control point 1 is missing (3 of 4 are missing)\n"
          "bad.zcm:4: curve 0 knot 0 is missing (8 of 8 are missing)");
}

TEST_CASE("ZCM: writing is atomic and refuses an invalid model", "[io][zcm]") {
    const std::string path = (std::filesystem::temp_directory_path() / "mimicface-test-zcm.zcm").string();
    std::remove(path.c_str());
    CurveModel bad{{}, {cubic(0, 1.0)}};
    bad.features[0].curve.knots.pop_back();
    const Status refused = writeZcm(path, bad);
    CHECK(refused.message().find("nothing written: invalid curve model: curve 0: 8 knots given") != std::string::npos);
    CHECK(!std::filesystem::exists(path));

    const CurveModel good{{"written"}, {cubic(0, 3.0)}};
    REQUIRE(writeZcm(path, good).ok());
    const auto read = readZcm(path);
    REQUIRE(read.ok());
    CHECK(mustFormat(*read) == mustFormat(good));
    std::remove(path.c_str());
}

TEST_CASE("ZCM: files over the size limit are refused unread", "[io][zcm]") {
    const std::string path = (std::filesystem::temp_directory_path() / "mimicface-test-huge.zcm").string();
    { std::ofstream(path) << "h 1\n"; }
    std::filesystem::resize_file(path, modeltext::kMaxModelFileBytes + 1);  // sparse: no disk used
    const auto read = readZcm(path);
    REQUIRE(!read.ok());
    CHECK(read.error().message.find("over the limit of 16777216") != std::string::npos);
    std::remove(path.c_str());
}
