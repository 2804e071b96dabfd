#include "core/io/identity_file.h"
#include "core/io/zsm.h"

#include <catch2/catch.hpp>

#include <string>

using namespace mf;

namespace {

const std::string kData = std::string(MIMICFACE_IO_DATA_DIR);

// Two surfaces: the valid 2 x 2 patch, and a copy of it.
const SurfaceModel& twoPatches() {
    static const SurfaceModel model = [] {
        auto m = readZsm(kData + "/valid_surface.zsm");
        REQUIRE(m.ok());
        SurfaceModel two = *m;
        two.features.push_back(two.features[0]);
        two.features[1].id = SurfaceFeatureID{1};
        return two;
    }();
    return model;
}

std::string errorsOf(const std::string& text) {
    auto set = parseIdentities(text, "ids.zid", twoPatches());
    REQUIRE_FALSE(set.ok());
    return set.error().message;
}

}  // namespace

TEST_CASE("identity files: deltas in steps, whole nets, surfaces without a line still", "[io][identities]") {
    const std::string text =
        "# two modes\n"
        "h 2 2 1e-04\n"
        "e identity000\n"
        "s 1 1 2 3 -4 5 -6 0 0 0 10000 0 -1\n"
        "e identity001\n"
        "s 0 0 0 7 0 0 0 0 0 0 0 0 0\n";
    auto set = parseIdentities(text, "ids.zid", twoPatches());
    if (!set) FAIL(set.error().message);
    REQUIRE(set->units.size() == 2);
    CHECK(set->comments == std::vector<std::string>{"two modes"});
    const ExpressionUnit& first = set->units[0];
    CHECK(first.name == "identity000");
    CHECK(first.surfaceDeltas[0] == DeltaNet(4, glm::dvec4(0)));  // no s line: does not move
    CHECK(first.surfaceDeltas[1][0].x == Approx(1e-4).margin(1e-15));
    CHECK(first.surfaceDeltas[1][0].z == Approx(3e-4).margin(1e-15));
    CHECK(first.surfaceDeltas[1][1].x == Approx(-4e-4).margin(1e-15));
    CHECK(first.surfaceDeltas[1][1].w == 0);
    CHECK(first.surfaceDeltas[1][3].x == Approx(1.0));
    CHECK(first.surfaceDeltas[1][3].z == Approx(-1e-4));
    CHECK(set->units[1].surfaceDeltas[0][0].z == Approx(7e-4));
    auto again = formatIdentities(*set, twoPatches(), 1e-4);
    REQUIRE(again.ok());
    CHECK(*again == text);
}

TEST_CASE("identity files: writing quantises to the step, copies of a point stay equal", "[io][identities]") {
    ExpressionSet set;
    ExpressionUnit unit{"mode", {DeltaNet(4, glm::dvec4(0)), DeltaNet(4, glm::dvec4(0))}};
    unit.surfaceDeltas[0][1] = glm::dvec4(0.123456, -0.00004, 0.00006, 0);  // -0.4 and 0.6 steps
    unit.surfaceDeltas[1][0] = unit.surfaceDeltas[0][1];                     // the same point on another net
    set.units.push_back(unit);
    auto text = formatIdentities(set, twoPatches(), 1e-4);
    REQUIRE(text.ok());
    CHECK(text->find("s 0 0 0 0 1235 0 1 0 0 0 0 0 0\n") != std::string::npos);
    auto read = parseIdentities(*text, "q.zid", twoPatches());
    REQUIRE(read.ok());
    CHECK(read->units[0].surfaceDeltas[0][1] == read->units[0].surfaceDeltas[1][0]);
    CHECK(read->units[0].surfaceDeltas[0][1].x == Approx(0.1235).margin(1e-12));
    auto again = formatIdentities(*read, twoPatches(), 1e-4);
    REQUIRE(again.ok());
    CHECK(*again == *text);

    unit.surfaceDeltas[0][2].w = 0.5;
    set.units = {unit};
    CHECK(formatIdentities(set, twoPatches(), 1e-4).error().message ==
          "unit 'mode' changes a weight: identity files hold none");
    CHECK(formatIdentities(set, twoPatches(), 0).error().message == "the step 0 is outside (0, 1] cm");
}

TEST_CASE("identity files: every malformed line is reported with its line number", "[io][identities]") {
    CHECK(errorsOf("e x\n") ==
          "ids.zid:1: the first line that is not a comment must be 'h UNITS SURFACES STEP' (the number of units, of "
          "the model's surfaces, and the quantum in cm)");
    CHECK(errorsOf("# only a comment\n") == "ids.zid: no 'h UNITS SURFACES STEP' line: this is not an identity file");
    CHECK(errorsOf("h 1 3 0.0001\n") == "ids.zid:1: the deltas are for a model of 3 surfaces; the model has 2");
    CHECK(errorsOf("h 1 2 -1\n") == "ids.zid:1: the step -1 is outside (0, 1] cm");
    CHECK(errorsOf("h 1 2 nan\n") == "ids.zid:1: the step 'nan' is not a finite number");
    CHECK(errorsOf("h 99999 2 1\n") == "ids.zid:1: the unit count 99999 is over the reader's limit of 1000");
    const std::string h = "h 1 2 0.0001\ne m\n";
    CHECK(errorsOf("h 1 2 0.0001\ns 0 0 0 0 0 0 0 0 0 0 0 0 0\n") ==
          "ids.zid:2: an s line must follow the e line of its unit\n"
          "ids.zid:1: the header declares 1 units, but the file has 0 e lines");
    CHECK(errorsOf(h + "s 0 1 2 3\n") ==
          "ids.zid:3: surface 0 has 3 numbers; its 2 x 2 net needs 12 (DX DY DZ per control point)");
    CHECK(errorsOf(h + "s 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n") ==
          "ids.zid:3: surface 0 has more than 12 numbers; its 2 x 2 net needs 12 (DX DY DZ per control point)");
    CHECK(errorsOf(h + "s 0 0 0 0 0 0.5 0 0 0 0 0 0 0\n") == "ids.zid:3: surface 0 delta 4 '0.5' is not an integer");
    CHECK(errorsOf(h + "s 0 0 0 0 0 0 0 0 0 0 0 0 2000000000\n") ==
          "ids.zid:3: surface 0 delta 11 2000000000 is outside -1000000000..1000000000 steps");
    CHECK(errorsOf(h + "s 2 0 0 0 0 0 0 0 0 0 0 0 0\n") == "ids.zid:3: surface ID 2 is outside 0..1");
    CHECK(errorsOf(h + "s 0 0 0 0 0 0 0 0 0 0 0 0 0\ns 0 0 0 0 0 0 0 0 0 0 0 0 0\n") ==
          "ids.zid:4: unit 'm': surface 0 is given twice (first on line 3)");
    CHECK(errorsOf("h 2 2 0.0001\ne m\ne m\n") ==
          "ids.zid:3: unit 'm' is given twice (first on line 2)");
    CHECK(errorsOf("h 1 2 0.0001\ne bad name\n") == "ids.zid:2: unit name 'bad name' must be 1 to 64 of A-Z a-z 0-9 _ . -");
    CHECK(errorsOf("h 2 2 0.0001\ne m\n") == "ids.zid:1: the header declares 2 units, but the file has 1 e lines");
    CHECK(errorsOf(h + "d 0 0 0 1 2 3\n") ==
          "ids.zid:3: unknown line type 'd' (an identity file has #, h, e and s lines)");
    // Errors are all reported, each with its line.
    CHECK(errorsOf(h + "s 0 1\nx\ns 9\n") ==
          "ids.zid:3: surface 0 has 1 numbers; its 2 x 2 net needs 12 (DX DY DZ per control point)\n"
          "ids.zid:4: unknown line type 'x' (an identity file has #, h, e and s lines)\n"
          "ids.zid:5: surface ID 9 is outside 0..1");
}
