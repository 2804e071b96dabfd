#include "core/io/proportions_file.h"

#include <catch2/catch.hpp>

#include <glm/vec3.hpp>

#include <string>
#include <vector>

using namespace mf;

namespace {

std::string errorsOf(const std::string& text) {
    auto p = parseProportions(text, "p.txt");
    REQUIRE_FALSE(p.ok());
    return p.error().message;
}

}  // namespace

TEST_CASE("proportion files: measurements of landmark distances and their ratios", "[io][proportions]") {
    auto p = parseProportions(
        "# face measures\n"
        "m width 0:1 the first two\n"
        "m height 2:0+1 3:0+1 above them, twice\n"
        "r aspect width height 1.5 a canon\n"
        "r plain height width -\n",
        "p.txt");
    if (!p) FAIL(p.error().message);
    CHECK(p->comments == std::vector<std::string>{"face measures"});
    REQUIRE(p->measurements.size() == 2);
    CHECK(p->measurements[1].distances.size() == 2);
    CHECK(p->measurements[1].distances[0].to == std::vector<int>{0, 1});
    CHECK(p->measurements[1].description == "above them, twice");
    REQUIRE(p->ratios.size() == 2);
    CHECK(*p->ratios[0].ideal == 1.5);
    CHECK_FALSE(p->ratios[1].ideal);
    // Landmarks 0 (0,0,0), 1 (2,0,0), 2 (1,3,0), 3 (1,1,0): width 2, height mean(3, 1) = 2.
    const std::vector<glm::dvec3> at = {{0, 0, 0}, {2, 0, 0}, {1, 3, 0}, {1, 1, 0}};
    const std::vector<double> m = measureAll(*p, at);
    CHECK(m == std::vector<double>{2.0, 2.0});
    CHECK(ratiosOf(*p, m) == std::vector<double>{1.0, 1.0});
    // d/dt of width when landmark 1 moves along +x: 1; of height when 2 moves along +y: 1/2.
    std::vector<glm::dvec3> v(4, glm::dvec3(0));
    v[1] = {1, 0, 0};
    CHECK(measureDerivative(p->measurements[0], at, v) == Approx(1.0));
    v[1] = {0, 0, 0}, v[2] = {0, 1, 0};
    CHECK(measureDerivative(p->measurements[1], at, v) == Approx(0.5));
}

TEST_CASE("proportion files: every malformed line is reported with its line number", "[io][proportions]") {
    CHECK(errorsOf("# nothing\n") == "p.txt: no 'm NAME TERM ...' line: no measurements");
    CHECK(errorsOf("m w 0:1\nx\n") == "p.txt:2: unknown line type 'x' (a proportion file has #, m and r lines)");
    CHECK(errorsOf("m w 0:68\n") == "p.txt:1: measurement 'w': landmark 68 is outside 0..67");
    CHECK(errorsOf("m w 0-1\n") == "p.txt:1: measurement 'w' has no term A:B (e.g. 31:35)");
    CHECK(errorsOf("m w 0:x\n") ==
          "p.txt:1: measurement 'w': term '0:x' is not A:B with landmark indices (e.g. 31:35 or 19:37+38)");
    CHECK(errorsOf("m w 0:1\nm w 1:2\n") == "p.txt:2: 'w' is given twice (first on line 1)");
    CHECK(errorsOf("m bad! 0:1\n") == "p.txt:1: name 'bad!' must be 1 to 64 of A-Z a-z 0-9 _ . -");
    CHECK(errorsOf("m w 0:1\nr q w h 2\n") == "p.txt:2: ratio 'q': no measurement 'h'");
    CHECK(errorsOf("m w 0:1\nr q w w zero\n") == "p.txt:2: ratio 'q': the ideal 'zero' is not a positive number or -");
    CHECK(errorsOf("m w 0:1\nr q w\n") == "p.txt:2: ratio 'q': expected NUMERATOR DENOMINATOR IDEAL (IDEAL - for none)");
}
