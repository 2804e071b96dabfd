#include "engine/headless_player.h"

#include "core/io/zsm.h"
#include "core/model/expression_pose.h"
#include "tests/core/anim/synthetic_expressions.h"
#include "tests/engine/gpu_test_context.h"

#include <catch2/catch.hpp>

using namespace mf;

namespace {

// Pixels whose colour differs by more than 8 in any channel, and in which image rows.
struct Difference {
    int pixels = 0;
    int firstRow = -1, lastRow = -1;
};

Difference difference(const RenderedImage& a, const RenderedImage& b) {
    Difference d;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x)
            for (int c = 0; c < 3; ++c) {
                const size_t k = (static_cast<size_t>(y) * a.width + x) * 4 + c;
                if (std::abs(int(a.rgba[k]) - int(b.rgba[k])) > 8) {
                    ++d.pixels;
                    if (d.firstRow < 0) d.firstRow = y;
                    d.lastRow = y;
                    break;
                }
            }
    return d;
}

}  // namespace

TEST_CASE("the headless player renders frame after frame with new weights", "[engine][headless-player]") {
    auto context = test::gpuTestContext();
    auto face = readZsm(std::string(MIMICFACE_ASSETS_DIR) + "/generic_face.zsm");
    REQUIRE(face.ok());
    const ExpressionSet set = test::syntheticExpressions(*face);
    const std::vector<DeltaNet> deltas = concatenatedDeltas(set);
    PlayerSettings settings;
    settings.width = 160;
    settings.height = 160;
    settings.computeGrid = GENERATE(25, 0);  // the compute path (the editing default), tessellation
    INFO("compute grid " << settings.computeGrid);
    auto player = HeadlessPlayer::create(*context, surfacesOf(*face), deltas, settings);
    REQUIRE(player.ok());
    CHECK((*player)->unitCount() == 3);

    // Weights 0 draw the neutral face, as the plain headless render does.
    REQUIRE((*player)->setWeights(std::vector<double>{0, 0, 0}).ok());
    auto neutral = (*player)->render();
    REQUIRE(neutral.ok());
    RenderRequest request;
    request.width = request.height = 160;
    request.tessellation = settings.tessellation;
    request.computePath = settings.computeGrid > 0;
    request.computeGrid = settings.computeGrid;
    auto reference = renderHeadless(*context, surfacesOf(*face), request);
    REQUIRE(reference.ok());
    CHECK(difference(*neutral, *reference).pixels == 0);

    // jawOpen at 1 moves the lower face only: the changed pixels are in the lower part of the image.
    REQUIRE((*player)->setWeights(std::vector<double>{1, 0, 0}).ok());
    auto open = (*player)->render();
    REQUIRE(open.ok());
    const Difference jaw = difference(*neutral, *open);
    INFO("changed pixels " << jaw.pixels << ", rows " << jaw.firstRow << ".." << jaw.lastRow);
    CHECK(jaw.pixels > 200);
    CHECK(jaw.firstRow > 160 / 3);

    // Back to 0: the same image again (the blend reads the unchanged base every frame).
    REQUIRE((*player)->setWeights(std::vector<double>{0, 0, 0}).ok());
    CHECK(difference(*(*player)->render(), *neutral).pixels == 0);
    auto noReadback = (*player)->render(false);
    REQUIRE(noReadback.ok());
    CHECK(noReadback->rgba.empty());

    CHECK((*player)->setWeights(std::vector<double>{1}).message() == "1 weights for 3 morph targets");
    test::requireNoValidationErrors(*context);
}

TEST_CASE("a player without expression units draws the neutral face", "[engine][headless-player]") {
    auto context = test::gpuTestContext();
    auto face = readZsm(std::string(MIMICFACE_ASSETS_DIR) + "/generic_face.zsm");
    REQUIRE(face.ok());
    PlayerSettings settings;
    settings.width = 64;
    settings.height = 48;
    auto player = HeadlessPlayer::create(*context, surfacesOf(*face), {}, settings);
    REQUIRE(player.ok());
    CHECK((*player)->unitCount() == 0);
    CHECK((*player)->setWeights({}).ok());
    CHECK((*player)->setWeights(std::vector<double>{0.5}).message() == "1 weights for a face without expression units");
    auto image = (*player)->render();
    REQUIRE(image.ok());
    CHECK(image->rgba.size() == 64 * 48 * 4);
    test::requireNoValidationErrors(*context);
}
