#include "core/io/point_list.h"

#include <catch2/catch.hpp>

using namespace mf;

TEST_CASE("point lists: comments, blank lines, any spacing", "[io][point-list]") {
    auto points = parsePointList("# header\n\n1 2 3\n  -4.5\t5e-1 6 # trailing comment\r\n\n7 8 9", "p.txt");
    REQUIRE(points.ok());
    REQUIRE(points->size() == 3);
    CHECK((*points)[1] == glm::dvec3(-4.5, 0.5, 6));
    CHECK((*points)[2] == glm::dvec3(7, 8, 9));
    CHECK(parsePointList("", "empty.txt")->empty());
}

TEST_CASE("point list errors name the file and line", "[io][point-list]") {
    CHECK(parsePointList("1 2 3\n1 2\n", "p.txt").error().message == "p.txt:2: expected 3 numbers x y z, found 2");
    CHECK(parsePointList("1 2 3 4\n", "p.txt").error().message == "p.txt:1: more than 3 numbers (expected x y z)");
    CHECK(parsePointList("\n\n1 x 3\n", "p.txt").error().message == "p.txt:3: 'x' is not a number");
    CHECK(parsePointList("1 nan 3\n", "p.txt").error().message == "p.txt:1: 'nan' is not finite");
    CHECK(parsePointList("1 2 inf\n", "p.txt").error().message == "p.txt:1: 'inf' is not finite");
    CHECK(parsePointList("1,2,3\n", "p.txt").error().message == "p.txt:1: '1,2,3' is not a number");
    CHECK(readPointList("/no/such/points.txt").error().message == "/no/such/points.txt: no such file");
}
