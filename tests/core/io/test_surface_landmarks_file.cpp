#include "core/io/surface_landmarks_file.h"
#include "core/io/zsm.h"

#include <catch2/catch.hpp>

#include <string>

using namespace mf;

namespace {

const SurfaceModel& patch() {
    static const SurfaceModel model = [] {
        auto m = readZsm(std::string(MIMICFACE_IO_DATA_DIR) + "/valid_surface.zsm");
        REQUIRE(m.ok());
        return *m;
    }();
    return model;
}

std::string errorsOf(const std::string& text) {
    auto l = parseSurfaceLandmarks(text, "l.txt", patch());
    REQUIRE_FALSE(l.ok());
    return l.error().message;
}

}  // namespace

TEST_CASE("surface landmark files: round trip, and the points on the surface", "[io][landmarks]") {
    const std::string text = "# two\nn 2\nl 0 0 0.25 0.5\nl 1 0 1 0\n";
    auto l = parseSurfaceLandmarks(text, "l.txt", patch());
    if (!l) FAIL(l.error().message);
    REQUIRE(l->points.size() == 2);
    CHECK(l->points[0].u == 0.25);
    CHECK(formatSurfaceLandmarks(*l) == text);
    // The bilinear patch's point (0.25, 0.5): x = u, y = v.
    CHECK(pointOn(patch(), l->points[0]).x == Approx(0.25));
    CHECK(pointOn(patch(), l->points[0]).y == Approx(0.5));
}

TEST_CASE("surface landmark files: every malformed line is reported with its line number", "[io][landmarks]") {
    CHECK(errorsOf("l 0 0 0 0\n") ==
          "l.txt:1: the first line that is not a comment must be 'n COUNT' (the number of landmarks)");
    CHECK(errorsOf("") == "l.txt: no 'n COUNT' line: this is not a surface landmark file");
    CHECK(errorsOf("n 1\nl 0 1 0 0\n") == "l.txt:2: surface ID 1 is outside 0..0");
    CHECK(errorsOf("n 1\nl 0 0 1.5 0\n") ==
          "l.txt:2: landmark 0 at (1.5, 0) is outside surface 0's domain [0, 1] x [0, 1]");
    CHECK(errorsOf("n 2\nl 0 0 0 0\nl 0 0 0 0\n") ==
          "l.txt:3: landmark 0 is given twice (first on line 2)\nl.txt:1: landmark 1 has no 'l 1 SURFACE U V' line");
    CHECK(errorsOf("n 1\nl 0 0 nan 0\n") == "l.txt:2: landmark 0 U 'nan' is not a finite number");
    CHECK(errorsOf("n 1\nq\n") == "l.txt:2: unknown line type 'q' (a surface landmark file has #, n and l lines)\n"
                                  "l.txt:1: landmark 0 has no 'l 0 SURFACE U V' line");
}
