#include "core/mesh/obj_mesh.h"

#include <catch2/catch.hpp>

using namespace mf;

TEST_CASE("OBJ: vertices, quads triangulated, corner forms, negative indices", "[io][obj]") {
    auto mesh = parseObj("# a comment\nv 0 0 0\nv 1 0 0\nv 1 1 0 1.0\nv 0 1 0\r\nvt 0 0\nvn 0 0 1\ng face\n"
                         "f 1/1/1 2//1 3 4\nf -4 -3 -1\n",
                         "m.obj");
    REQUIRE(mesh.ok());
    REQUIRE(mesh->vertices.size() == 4);
    CHECK(mesh->vertices[2] == glm::dvec3(1, 1, 0));
    REQUIRE(mesh->faces.size() == 2);
    CHECK(mesh->faces[0] == std::vector<int>{0, 1, 2, 3});
    CHECK(mesh->faces[1] == std::vector<int>{0, 1, 3});
    REQUIRE(mesh->triangles.size() == 3);
    CHECK(mesh->triangles[0] == std::array<int, 3>{0, 1, 2});
    CHECK(mesh->triangles[1] == std::array<int, 3>{0, 2, 3});
    CHECK(mesh->triangles[2] == std::array<int, 3>{0, 1, 3});
}

TEST_CASE("OBJ errors name the file, line and rule", "[io][obj]") {
    CHECK(parseObj("v 1 2\n", "m.obj").error().message == "m.obj:1: a vertex needs 3 coordinates x y z (and an optional w)");
    CHECK(parseObj("v 1 x 3\n", "m.obj").error().message == "m.obj:1: 'x' is not a number");
    CHECK(parseObj("v 1 2 nan\n", "m.obj").error().message == "m.obj:1: vertex coordinate 'nan' is not finite");
    CHECK(parseObj("v 0 0 0\nv 1 0 0\nf 1 2\n", "m.obj").error().message == "m.obj:3: a face needs at least 3 corners");
    CHECK(parseObj("v 0 0 0\nv 1 0 0\nf 1 2 3\n", "m.obj").error().message ==
          "m.obj:3: face corner 3 refers to a vertex not defined yet (2 so far)");
    CHECK(parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", "m.obj").error().message ==
          "m.obj:4: face corner '0' is not a vertex index (1-based, or negative)");
    CHECK(parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", "m.obj").error().message ==
          "m.obj:4: face corner -4 refers to a vertex not defined yet (3 so far)");
    CHECK(parseObj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 2\n", "m.obj").error().message == "m.obj:4: face uses vertex 2 twice");
    CHECK(parseObj("v 0 0 0\nbogus 1\n", "m.obj").error().message == "m.obj:2: unknown statement 'bogus'");
    CHECK(parseObj("# nothing\n", "m.obj").error().message == "m.obj: no vertices");
    CHECK(!readObj("/no/such/scan.obj").ok());
}

#ifdef MIMICFACE_ASSETS_DIR
TEST_CASE("OBJ: the committed ICT scan reads as 9,409 vertices in quads", "[io][obj][assets]") {
    auto mesh = readObj(MIMICFACE_ASSETS_DIR "/third_party/ict-face/neutral_face.obj");
    REQUIRE(mesh.ok());
    CHECK(mesh->vertices.size() == 9409);
    CHECK(mesh->faces.size() == 9230);
    CHECK(mesh->triangles.size() == 2 * 9230);
}
#endif
