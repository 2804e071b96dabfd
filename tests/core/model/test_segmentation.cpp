#include "core/model/segmentation.h"

#include <catch2/catch.hpp>

using namespace mf;

namespace {
// Curves 1..33 as "ID cN 0 1", so that a test only writes the line under test (curve 0).
std::string otherCurves() {
    std::string s;
    for (int id = 1; id < kCurveFeatureCount; ++id) s += std::to_string(id) + " c" + std::to_string(id) + " 0 1\n";
    return s;
}
const std::vector<int> kLandmarks = {7, 8, 9};
}  // namespace

TEST_CASE("segmentation: vertex indices and landmark references", "[model][segmentation]") {
    auto s = parseCurveSegmentation("# comment\n0 forehead 3 lm2 lm0 4\r\n" + otherCurves(), "seg.txt", kLandmarks, 10);
    REQUIRE(s.ok());
    REQUIRE(s->size() == kCurveFeatureCount);
    CHECK((*s)[0].id == cfForehead);
    CHECK((*s)[0].name == "forehead");
    CHECK((*s)[0].vertices == std::vector<int>{3, 9, 7, 4});
    CHECK((*s)[33].id == cfNoseBottomLine);
}

TEST_CASE("segmentation errors name the file, line and rule", "[model][segmentation]") {
    auto error = [](const std::string& line0) {
        return parseCurveSegmentation(line0 + otherCurves(), "seg.txt", kLandmarks, 10).error().message;
    };
    CHECK(error("34 x 1 2\n") == "seg.txt:1: '34' is not a curve feature ID (0 to 33)");
    CHECK(error("0\n") == "seg.txt:1: curve 0 has no name");
    CHECK(error("0 f 1\n") == "seg.txt:1: curve 0 needs at least 2 data points");
    CHECK(error("0 f 1 lm3\n") == "seg.txt:1: curve 0: 'lm3' is not a landmark (lm0 to lm2)");
    CHECK(error("0 f 1 x\n") == "seg.txt:1: curve 0: 'x' is neither a vertex index nor lmN");
    CHECK(error("0 f 1 10\n") == "seg.txt:1: curve 0: vertex 10 (10) is outside the scan's 10 vertices");
    CHECK(error("0 f 7 lm0\n") == "seg.txt:1: curve 0: vertex 7 repeats the point before it");
    CHECK(error("0 f 1 2\n1 g 1 2\n") == "seg.txt:3: curve 1 is already defined on line 2");
    CHECK(parseCurveSegmentation("0 f 1 2\n", "seg.txt", kLandmarks, 10).error().message ==
          "seg.txt: curve 1 (cfLeftEyebrow) is not defined");
}
