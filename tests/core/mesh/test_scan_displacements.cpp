#include "core/mesh/scan_displacements.h"

#include <catch2/catch.hpp>

using namespace mf;

TEST_CASE("scan displacements: quantised to 1 um, covered vertices only, written and read back exactly",
          "[io][scan-displacements]") {
    const std::vector<glm::dvec3> neutral = {{0, 0, 10}, {1, 0, 10}, {2, 0, 10}, {3, 0, 10}, {4, 0, 10}};
    const std::vector<glm::dvec3> smile = {{0, 0, 10.00004}, {1.25, 0, 10}, {2, -0.00016, 10}, {3, 0, 10}, {9, 9, 9}};
    const std::vector<ExpressedScan> expressed = {{"smile", smile}};
    auto d = scanDisplacementsFrom(neutral, expressed, {{0, 2}});  // vertex 4 is outside the face region
    REQUIRE(d.ok());
    d->comments = {"a test"};
    REQUIRE(d->shapes.size() == 1);
    CHECK(d->shapes[0].steps[0] == glm::ivec3(0, 0, 0));  // 0.4 um: below half a step
    CHECK(d->shapes[0].steps[1] == glm::ivec3(2500, 0, 0));
    CHECK(d->shapes[0].steps[2] == glm::ivec3(0, -2, 0));
    CHECK(d->shapes[0].steps[4] == glm::ivec3(0));  // not covered
    const std::string text = formatScanDisplacements(*d);
    CHECK(text == "# a test\nn 5 1\nr 0 2\ne smile\nv 1 2500 0 0\nv 2 0 -2 0\n");
    auto back = parseScanDisplacements(text, "t.txt");
    if (!back) FAIL(back.error().message);
    CHECK(back->comments == d->comments);
    CHECK(back->covered == d->covered);
    CHECK(back->shapes[0].steps == d->shapes[0].steps);
    CHECK(back->displacements(0)[1] == glm::dvec3(0.25, 0, 0));
    CHECK(back->displacements(0)[2].y == -2e-4);  // steps / 1e4: the double nearest the decimal
    CHECK(back->covers(2));
    CHECK(!back->covers(3));
    CHECK(formatScanDisplacements(*back) == text);
    const std::vector<int> vertices = {1, 2, 3, 7, 9, 10};
    CHECK(vertexRanges(vertices) == std::vector<std::pair<int, int>>{{1, 3}, {7, 7}, {9, 10}});
}

TEST_CASE("scan displacement files: malformed ones are refused with file, line and rule", "[io][scan-displacements]") {
    auto error = [](const std::string& text) {
        auto d = parseScanDisplacements(text, "d.txt");
        return d ? std::string() : d.error().message;
    };
    CHECK(error("# only\n") == "d.txt: no 'n VERTICES UNITS' line: this is not a scan displacement file");
    CHECK(error("e smile\n") == "d.txt:1: the first line that is not a comment must be 'n VERTICES UNITS'");
    CHECK(error("n 99999999 1\n") == "d.txt:1: the vertex count 99999999 is over the reader's limit of 4194304");
    CHECK(error("n 4000000 900\n") ==
          "d.txt:1: 900 shapes of 4000000 vertices are over the reader's limit of 16777216 displacements");
    CHECK(error("n 5 1\nr 0 9\ne a\n") == "d.txt:2: the range's last vertex 9 is outside 0..4");
    CHECK(error("n 5 1\nr 2 3\nr 3 4\ne a\n") ==
          "d.txt:3: range 3..4 must start at vertex 5 or later (ranges ascend, apart)");
    CHECK(error("n 5 1\nr 0 4\ne a\nr 0 1\n") == "d.txt:4: r lines must come before the first e line");
    CHECK(error("n 5 1\nr 0 2\nv 1 0 0 0\ne a\n") == "d.txt:3: a v line must follow the e line of its shape");
    CHECK(error("n 5 1\nr 0 2\ne a\nv 3 1 1 1\n") == "d.txt:4: vertex 3 is not in a covered range (r lines)");
    CHECK(error("n 5 1\nr 0 2\ne a\nv 1 1 1 1\nv 1 2 2 2\n") ==
          "d.txt:5: shape 'a': vertex 1 is given twice (first on line 4)");
    CHECK(error("n 5 1\nr 0 2\ne a\nv 1 1 0.5 1\n") == "d.txt:4: vertex 1 DY '0.5' is not an integer");
    CHECK(error("n 5 1\nr 0 2\ne a\ne a\n") ==
          "d.txt:4: shape 'a' is given twice (first on line 3)\n"
          "d.txt:1: the header declares 1 shapes, but the file has 2 e lines");
    CHECK(error("n 5 2\nr 0 2\ne a\n") == "d.txt:1: the header declares 2 shapes, but the file has 1 e lines");
    CHECK(error("n 5 1\nr 0 2\ne a\nq\n") ==
          "d.txt:4: unknown line type 'q' (a scan displacement file has #, n, r, e and v lines)");
    const std::vector<glm::dvec3> two(2), three(3);
    const std::vector<ExpressedScan> wrong = {{"w", three}};
    CHECK(scanDisplacementsFrom(two, wrong, {{0, 1}}).error().message == "shape w has 3 vertices, the neutral scan 2");
}
