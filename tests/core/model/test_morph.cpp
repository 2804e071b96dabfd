#include "core/model/morph.h"

#include <catch2/catch.hpp>

using namespace mf;

TEST_CASE("morph deltas blend Cartesian points and weights", "[model][morph]") {
    const std::vector<Vec4<double>> base = {homogeneous(Vec3<double>(1, 2, 3), 2.0),
                                            homogeneous(Vec3<double>(0, 0, 0), 1.0)};
    const std::vector<DeltaNet> deltas = {{{1, 0, 0, 0}, {0, 1, 0, 0.5}}, {{0, 0, 2, -1}, {0, 0, 0, -4}}};
    const std::vector<double> weights = {0.5, 0.25};
    auto out = blendMorphs(base, deltas, weights);
    REQUIRE(out.ok());
    // Point 0: (1, 2, 3) + 0.5 (1, 0, 0) + 0.25 (0, 0, 2) = (1.5, 2, 3.5), weight 2 - 0.25 = 1.75.
    CHECK(glm::length(cartesian((*out)[0]) - Vec3<double>(1.5, 2, 3.5)) < 1e-15);
    CHECK((*out)[0].w == 1.75);
    // Point 1: (0, 0.5, 0), weight 1 + 0.5 * 0.5 - 0.25 * 4 = 0.25.
    CHECK(glm::length(cartesian((*out)[1]) - Vec3<double>(0, 0.5, 0)) < 1e-15);
    CHECK((*out)[1].w == Approx(0.25));
    const std::vector<double> heavy = {0.0, 1.0};  // weight 1 - 4 < 0: clamped
    CHECK((*blendMorphs(base, deltas, heavy))[1].w == kMinimumBlendedWeight);
    const std::vector<double> none = {0.0, 0.0};
    CHECK(glm::length((*blendMorphs(base, deltas, none))[0] - base[0]) < 1e-15);
}

TEST_CASE("mismatched morph data is refused", "[model][morph]") {
    const std::vector<Vec4<double>> base(3, Vec4<double>(0, 0, 0, 1));
    const std::vector<DeltaNet> deltas = {DeltaNet(2)};
    const std::vector<double> one = {1.0}, two = {1.0, 2.0}, nan = {NAN};
    CHECK(blendMorphs(base, deltas, two).error().message == "2 weights for 1 morph targets");
    CHECK(blendMorphs(base, deltas, one).error().message == "morph target 0 has 2 deltas for 3 control points");
    const std::vector<DeltaNet> good = {DeltaNet(3)};
    CHECK(blendMorphs(base, good, nan).error().message == "morph weight 0 is not finite");
}
