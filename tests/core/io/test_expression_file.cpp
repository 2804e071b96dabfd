#include "core/util/atomic_file.h"
#include "core/io/expression_file.h"
#include "core/io/zsm.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <map>
#include <sstream>

using namespace mf;

namespace {

const std::string kData = std::string(MIMICFACE_IO_DATA_DIR);
const std::string kCorpus = std::string(MIMICFACE_EXPRESSION_CORPUS_DIR);

const SurfaceModel& patch() {
    static const SurfaceModel model = [] {
        auto m = readZsm(kData + "/valid_surface.zsm");
        REQUIRE(m.ok());
        return *m;
    }();
    return model;
}

}  // namespace

TEST_CASE("expression files: the valid file reads, and writes back byte for byte", "[io][expressions]") {
    auto text = readTextFile(kData + "/valid_expressions.zex");
    REQUIRE(text.ok());
    auto set = parseExpressions(*text, "valid_expressions.zex", patch());
    if (!set) FAIL(set.error().message);
    REQUIRE(set->units.size() == 2);
    CHECK(set->comments.size() == 1);
    CHECK(set->units[0].name == "lift");
    CHECK(set->units[1].name == "shift");
    CHECK(set->findUnit("shift") == 1);
    REQUIRE(set->units[0].surfaceDeltas.size() == 1);
    const DeltaNet& lift = set->units[0].surfaceDeltas[0];
    REQUIRE(lift.size() == 4);
    CHECK(lift[0] == glm::dvec4(0, 0, 0.5, 0));
    CHECK(lift[1] == glm::dvec4(0));                 // no d line: does not move
    CHECK(lift[3] == glm::dvec4(0, 0, 0.25, -0.5));  // DW given
    CHECK(set->units[1].surfaceDeltas[0][1] == glm::dvec4(0.1, 0, 0, 0));
    auto again = formatExpressions(*set, patch());
    REQUIRE(again.ok());
    CHECK(*again == *text);
}

TEST_CASE("expression files: any set round-trips through the text exactly", "[io][expressions]") {
    ExpressionSet set;
    set.comments = {"made by a test", ""};
    const double awkward[] = {0.1, -1.0 / 3.0, 6.02214076e23, -1e-300, 1e-10, 123456.789};
    for (int k = 0; k < 3; ++k) {
        ExpressionUnit unit{"unit." + std::to_string(k) + "-x_", {DeltaNet(4, glm::dvec4(0))}};
        for (size_t p = 0; p < 4; ++p)
            unit.surfaceDeltas[0][p] =
                glm::dvec4(awkward[(p + static_cast<size_t>(k)) % 6], awkward[(p + 1) % 6], 0, p == 2 ? awkward[k] : 0);
        set.units.push_back(std::move(unit));
    }
    const std::string path = (std::filesystem::temp_directory_path() / "mimicface_round_trip.zex").string();
    REQUIRE(writeExpressions(path, set, patch()).ok());
    auto back = readExpressions(path, patch());
    if (!back) FAIL(back.error().message);
    CHECK(back->comments == set.comments);
    REQUIRE(back->units.size() == set.units.size());
    for (size_t k = 0; k < set.units.size(); ++k) {
        CHECK(back->units[k].name == set.units[k].name);
        CHECK(back->units[k].surfaceDeltas == set.units[k].surfaceDeltas);
    }
    CHECK(*formatExpressions(*back, patch()) == *readTextFile(path));
    std::filesystem::remove(path);
}

TEST_CASE("expression files: sets that cannot be written are refused and nothing is written", "[io][expressions]") {
    ExpressionSet set{{}, {{"ok", {DeltaNet(4)}}}};
    CHECK(formatExpressions(ExpressionSet{}, patch()).error().message ==
          "invalid expression set: an expression set holds 1 to 1000 units, not 0");
    set.units.push_back({"ok", {DeltaNet(4)}});
    CHECK(formatExpressions(set, patch()).error().message == "invalid expression set: expression 'ok' is given twice");
    set.units[1] = {"two words", {DeltaNet(4)}};
    CHECK(formatExpressions(set, patch()).error().message.find("expression name 'two words' must be") !=
          std::string::npos);
    set.units[1] = {"short", {DeltaNet(3)}};
    CHECK(formatExpressions(set, patch()).error().message ==
          "invalid expression set: expression 'short' has 3 deltas for surface 0's 2 x 2 control points");
    set.units[1] = {"nets", {DeltaNet(4), DeltaNet(4)}};
    CHECK(formatExpressions(set, patch()).error().message ==
          "invalid expression set: expression 'nets' has 2 delta nets for 1 surfaces");
    set.units[1] = {"nan", {DeltaNet(4)}};
    set.units[1].surfaceDeltas[0][2].w = NAN;
    CHECK(formatExpressions(set, patch()).error().message ==
          "invalid expression set: expression 'nan' has a non-finite delta on surface 0");
    set.comments = {"two\nlines"};
    set.units.pop_back();
    CHECK(formatExpressions(set, patch()).error().message ==
          "invalid expression set: a comment spans more than one line");
    const std::string path = (std::filesystem::temp_directory_path() / "mimicface_never.zex").string();
    std::filesystem::remove(path);
    CHECK(!writeExpressions(path, set, patch()).ok());
    CHECK(!std::filesystem::exists(path));
}

TEST_CASE("every malformed expression file gives its specific error", "[io][expressions][corpus]") {
    auto manifest = readTextFile(kCorpus + "/MANIFEST");
    REQUIRE(manifest.ok());
    std::map<std::string, std::string> expected;
    std::istringstream lines(*manifest);
    for (std::string line; std::getline(lines, line);) {
        if (line.empty() || line[0] == '#') continue;
        const size_t tab = line.find('\t');
        REQUIRE(tab != std::string::npos);
        expected[line.substr(0, tab)] = line.substr(tab + 1);
    }
    CHECK(expected.size() >= 25);
    for (const auto& entry : std::filesystem::directory_iterator(kCorpus)) {
        const std::string name = entry.path().filename().string();
        if (name == "MANIFEST") continue;
        INFO(name);
        CHECK(expected.count(name) == 1);  // every file is listed
    }
    for (const auto& [name, message] : expected) {
        const std::string path = kCorpus + "/" + name;
        auto set = readExpressions(path, patch());
        const std::string error = set ? std::string() : set.error().message;
        INFO(name << "\n  expected: " << path << ":" << message << "\n  got: " << error);
        CHECK(error.find(path + ":" + message) != std::string::npos);
    }
}

TEST_CASE("expression files: hostile sizes are refused before anything is allocated", "[io][expressions]") {
    // A model of 1000 x 1000 control points: 9 units would need 9e6 dense deltas, over the limit.
    SurfaceModel big;
    Surface<double> s;
    s.rows = s.cols = 1000;
    s.degreeU = s.degreeV = 1;
    s.knotsU = s.knotsV = clampedUniformKnots<double>(1000, 1);
    s.controlPoints.assign(1000 * 1000, Vec4<double>(0, 0, 0, 1));
    big.features = {{SurfaceFeatureID{0}, "big", std::move(s)}};
    auto set = parseExpressions("h 9 1\ne a\n", "big.zex", big);
    CHECK(set.error().message ==
          "big.zex:1: 9 units of the model's 1000000 control points are over the reader's limit of 8388608 deltas");
    CHECK(readExpressions("/no/such/file.zex", patch()).error().message.find("/no/such/file.zex: no such file") == 0);
    // Errors past the first hundred are counted, not listed.
    std::string many = "h 1 1\ne a\n";
    for (int k = 0; k < 150; ++k) many += "d 0 9 9 0 0 0\n";
    const std::string message = parseExpressions(many, "many.zex", patch()).error().message;
    CHECK(message.find("many.zex: 50 more errors not shown") != std::string::npos);
}
