#include "core/io/zcm_writer.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>

using namespace mf;

namespace {
CurveFeatureRecord line(double weight) {
    CurveFeatureRecord r;
    r.id = 7;
    r.description = "nose centre line";
    r.curve.degree = 3;
    r.curve.knots = {0, 0, 0, 0, 1, 1, 1, 1};
    for (int i = 0; i < 4; ++i) r.curve.controlPoints.push_back(homogeneous(Vec3<double>(i, 0.5, -1.25), i == 1 ? weight : 1.0));
    return r;
}
}  // namespace

TEST_CASE("ZCM output follows Appendix A, weights only when rational", "[io][zcm-writer]") {
    const CurveFeatureRecord polynomial = line(1.0);
    CHECK(formatZcm(std::span(&polynomial, 1), 34, "MimicFace test") ==
          "# MimicFace test\n"
          "h 34\n"
          "f 7 nose centre line\n"
          "- 7 4\n"
          "= 7 8\n"
          "c 7 0 0 0.5 -1.25\n"
          "c 7 1 1 0.5 -1.25\n"
          "c 7 2 2 0.5 -1.25\n"
          "c 7 3 3 0.5 -1.25\n"
          "u 7 0 0\nu 7 1 0\nu 7 2 0\nu 7 3 0\nu 7 4 1\nu 7 5 1\nu 7 6 1\nu 7 7 1\n");
    const CurveFeatureRecord rational = line(2.0);
    const std::string text = formatZcm(std::span(&rational, 1), 34, "");
    CHECK(text.find("c 7 0 0 0.5 -1.25 1\n") != std::string::npos);
    CHECK(text.find("c 7 1 1 0.5 -1.25 2\n") != std::string::npos);  // Cartesian point, then W
}

TEST_CASE("an invalid curve is refused before anything is written", "[io][zcm-writer]") {
    CurveFeatureRecord bad = line(1.0);
    bad.curve.knots.pop_back();
    const std::string path = "/tmp/mimicface-zcm-writer-test.zcm";
    std::remove(path.c_str());
    const Status s = writeZcm(path, std::span(&bad, 1), 34, "");
    CHECK(s.message().find("curve 7 is invalid, nothing written") != std::string::npos);
    CHECK(!std::ifstream(path).good());
}
