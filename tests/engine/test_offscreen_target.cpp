#include "engine/offscreen_target.h"
#include "tests/engine/gpu_test_context.h"

#include <catch2/catch.hpp>

using namespace mf;

TEST_CASE("a cleared target reads back sRGB-encoded pixels", "[engine][offscreen-target]") {
    auto context = test::gpuTestContext();
    for (int samples : {1, 4}) {
        auto target = OffscreenTarget::create(*context, 33, 17, samples);
        REQUIRE(target.ok());
        const float clear[4] = {0.5f, 0.0f, 1.0f, 1.0f};  // linear
        context->runOnce([&](VkCommandBuffer cmd) {
            (*target)->begin(cmd, clear);
            (*target)->endAndCopy(cmd);
        });
        const auto pixels = (*target)->pixels();
        REQUIRE(pixels.size() == 33 * 17 * 4);
        // Linear 0.5 is sRGB 0.7354, i.e. 187.5 of 255.
        CHECK(std::abs(int(pixels[0]) - 188) <= 1);
        CHECK(pixels[1] == 0);
        CHECK(pixels[2] == 255);
        CHECK(pixels[3] == 255);
        CHECK(pixels[pixels.size() - 4] == pixels[0]);
    }
    test::requireNoValidationErrors(*context);
}

TEST_CASE("bad target sizes are refused", "[engine][offscreen-target]") {
    auto context = test::gpuTestContext();
    CHECK(OffscreenTarget::create(*context, 0, 10, 1).error().message == "image size 0 x 10 is outside 1..8192");
    CHECK(OffscreenTarget::create(*context, 10, 10, 2).error().message == "samples must be 1 or 4, not 2");
}
