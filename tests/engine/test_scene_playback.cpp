// Expression playback through the scene: the face posed frame after frame by its units blended on
// the GPU, as `play`, `bench playback` and the editor do.

#include "engine/scene.h"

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

// An offscreen scene (MSAA 4x) of the face with `deltas` as morph targets.
std::unique_ptr<Scene> playbackScene(Context& context, const SurfaceModel& face, std::span<const DeltaNet> deltas,
                                     int width, int height) {
    auto scene = Scene::createOffscreen(context, width, height, 4);
    REQUIRE(scene.ok());
    REQUIRE((*scene)->setSurfaces(surfacesOf(face)).ok());
    REQUIRE((*scene)->setMorphTargets(deltas).ok());
    return std::move(*scene);
}

// The front view on the compute path at `grid` (25: the editing default) or, with grid 0, the
// tessellation path.
SceneView faceView(Scene& scene, int grid) {
    SceneView view;
    view.camera = scene.framing(View::Front);
    view.path = grid > 0 ? SurfacePath::Compute : SurfacePath::Tessellation;
    view.tessellation = {0, 16.0f, 64};  // adaptive, 16 px edges
    if (grid > 0) REQUIRE(scene.setComputeGrid(grid).ok());
    return view;
}

RenderedImage frame(Scene& scene, const SceneView& view) {
    FrameRequest request;
    request.readPixels = true;
    auto result = scene.renderFrame(view, request);
    REQUIRE(result.ok());
    return std::move(result->image);
}

}  // namespace

TEST_CASE("the scene renders frame after frame with new weights", "[engine][scene][playback]") {
    auto context = test::gpuTestContext();
    auto face = readZsm(std::string(MIMICFACE_ASSETS_DIR) + "/generic_face.zsm");
    REQUIRE(face.ok());
    const ExpressionSet set = test::syntheticExpressions(*face);
    const std::vector<DeltaNet> deltas = concatenatedDeltas(set);
    const int grid = GENERATE(25, 0);  // the compute path (the editing default), tessellation
    INFO("compute grid " << grid);
    auto scene = playbackScene(*context, *face, deltas, 160, 160);
    const SceneView view = faceView(*scene, grid);
    CHECK(scene->morphTargetCount() == 3);

    // Weights 0 draw the neutral face, as a scene without morph targets does.
    REQUIRE(scene->setWeights(std::vector<double>{0, 0, 0}).ok());
    const RenderedImage neutral = frame(*scene, view);
    auto plain = playbackScene(*context, *face, {}, 160, 160);
    const RenderedImage reference = frame(*plain, faceView(*plain, grid));
    CHECK(difference(neutral, reference).pixels == 0);

    // jawOpen at 1 moves the lower face only: the changed pixels are in the lower part of the image.
    REQUIRE(scene->setWeights(std::vector<double>{1, 0, 0}).ok());
    const RenderedImage open = frame(*scene, view);
    const Difference jaw = difference(neutral, open);
    INFO("changed pixels " << jaw.pixels << ", rows " << jaw.firstRow << ".." << jaw.lastRow);
    CHECK(jaw.pixels > 200);
    CHECK(jaw.firstRow > 160 / 3);

    // Back to 0: the same image again (the blend reads the unchanged base every frame).
    REQUIRE(scene->setWeights(std::vector<double>{0, 0, 0}).ok());
    CHECK(difference(frame(*scene, view), neutral).pixels == 0);
    auto noReadback = scene->renderFrame(view);
    REQUIRE(noReadback.ok());
    CHECK(noReadback->image.rgba.empty());

    CHECK(scene->setWeights(std::vector<double>{1}).message() == "1 weights for 3 morph targets");
    CHECK(scene->setWeights(std::vector<double>{0, NAN, 0}).message() == "morph weight 1 is not finite");
    test::requireNoValidationErrors(*context);
}

TEST_CASE("an edit of the posed face is blended again from the edited base", "[engine][scene][playback]") {
    auto context = test::gpuTestContext();
    auto face = readZsm(std::string(MIMICFACE_ASSETS_DIR) + "/generic_face.zsm");
    REQUIRE(face.ok());
    const std::vector<DeltaNet> deltas = concatenatedDeltas(test::syntheticExpressions(*face));
    const std::vector<double> posed = {1, 0, 0.5};
    const int grid = GENERATE(25, 0);
    INFO("compute grid " << grid);
    auto scene = playbackScene(*context, *face, deltas, 160, 160);
    const SceneView view = faceView(*scene, grid);
    REQUIRE(scene->setWeights(posed).ok());
    const RenderedImage before = frame(*scene, view);

    // Every surface moved towards the camera while posed (a translation: the compute grid's plan,
    // made from the surfaces' arc lengths, stays the same).
    for (size_t s = 0; s < face->features.size(); ++s) {
        Surface<double>& surface = face->features[s].surface;
        for (Vec4<double>& p : surface.controlPoints) p.z += 2.0 * p.w;
        REQUIRE(scene->updateControlPoints(int(s), 0, surface.controlPoints).ok());
    }
    const RenderedImage edited = frame(*scene, view);
    CHECK(difference(before, edited).pixels > 1000);

    auto fresh = playbackScene(*context, *face, deltas, 160, 160);
    REQUIRE(fresh->setWeights(posed).ok());
    (void)faceView(*fresh, grid);  // the same grid; the camera stays the first scene's
    CHECK(difference(edited, frame(*fresh, view)).pixels == 0);
    test::requireNoValidationErrors(*context);
}

TEST_CASE("a scene without morph targets draws the neutral face", "[engine][scene][playback]") {
    auto context = test::gpuTestContext();
    auto face = readZsm(std::string(MIMICFACE_ASSETS_DIR) + "/generic_face.zsm");
    REQUIRE(face.ok());
    auto scene = playbackScene(*context, *face, {}, 64, 48);
    CHECK(scene->morphTargetCount() == 0);
    CHECK(scene->setWeights({}).ok());
    CHECK(scene->setWeights(std::vector<double>{0.5}).message() == "1 weights for a face without morph targets");
    const RenderedImage image = frame(*scene, faceView(*scene, 25));
    CHECK(image.rgba.size() == 64 * 48 * 4);
    test::requireNoValidationErrors(*context);
}
