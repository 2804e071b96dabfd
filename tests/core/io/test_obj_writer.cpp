#include "core/io/obj_writer.h"

#include <catch2/catch.hpp>

#include <sstream>

using namespace mf;

namespace {
SurfaceModel tiltedPatch() {
    SurfaceModel model;
    SurfaceFeature f;
    f.id = SurfaceFeatureID(0);
    f.description = "patch";
    Surface<double>& s = f.surface;
    s.degreeU = s.degreeV = 1;
    s.rows = s.cols = 2;
    s.knotsU = s.knotsV = {0, 0, 1, 1};
    for (auto p : {Vec3<double>(0, 0, 0), Vec3<double>(0, 1, 0.5), Vec3<double>(1, 0, 0.25), Vec3<double>(1, 1, 1)})
        s.controlPoints.push_back(homogeneous(p, 1.0));
    model.features.push_back(f);
    return model;
}
}  // namespace

TEST_CASE("OBJ meshes: counts, named objects, faces oriented like the normals", "[io][obj-writer]") {
    auto text = formatObjMesh(tiltedPatch(), 4);
    REQUIRE(text.ok());
    std::istringstream in(*text);
    std::vector<Vec3<double>> v, vn;
    std::vector<std::array<int, 3>> faces;
    std::string objectName;
    for (std::string line; std::getline(in, line);) {
        std::istringstream words(line);
        std::string tag;
        words >> tag;
        if (tag == "o") std::getline(words >> std::ws, objectName);
        if (tag == "v" || tag == "vn") {
            Vec3<double> p;
            words >> p.x >> p.y >> p.z;
            (tag == "v" ? v : vn).push_back(p);
        }
        if (tag == "f") {
            std::array<int, 3> f{};
            for (int& index : f) {
                std::string corner;
                words >> corner;
                index = std::stoi(corner.substr(0, corner.find('/')));
            }
            faces.push_back(f);
        }
    }
    CHECK(objectName == "patch");
    CHECK(v.size() == 16);
    CHECK(vn.size() == 16);
    CHECK(faces.size() == 18);
    CHECK(glm::length(v.back() - Vec3<double>(1, 1, 1)) < 1e-9);
    for (const auto& f : faces) {
        const Vec3<double> a = v[f[0] - 1], b = v[f[1] - 1], c = v[f[2] - 1];
        CHECK(glm::dot(glm::cross(b - a, c - a), vn[f[0] - 1]) > 0);
    }
}

TEST_CASE("OBJ export refuses bad requests before writing", "[io][obj-writer]") {
    CHECK(formatObjMesh(tiltedPatch(), 1).error().message == "tessellation 1 is outside 2..1024");
    SurfaceModel broken = tiltedPatch();
    broken.features[0].surface.knotsU = {0, 1, 0, 1};
    CHECK(!formatObjMesh(broken, 4).ok());
    CHECK(writeObjMesh("/no/such/dir/face.obj", broken, 4).message().find("nothing written") != std::string::npos);
}
