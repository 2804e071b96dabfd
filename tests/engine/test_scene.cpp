// The scene every front end draws through: offscreen frames of either path, edits and re-planned
// grids shown by the next frame without waiting for the device, frames in flight, readbacks
// (image, depth), statistics, and what frames in flight still use kept until they finish.

#include "engine/scene.h"
#include "tests/engine/gpu_test_context.h"
#include "tests/engine/sheet_model.h"

#include <catch2/catch.hpp>

#include <array>
#include <cstring>
#include <set>

using namespace mf;

namespace {

std::unique_ptr<Scene> offscreenScene(Context& context, const std::vector<Surface<double>>& surfaces, int width,
                                      int height, int samples, int framesInFlight = 1) {
    auto scene = Scene::createOffscreen(context, width, height, samples, framesInFlight);
    REQUIRE(scene.ok());
    REQUIRE((*scene)->setSurfaces(surfaces).ok());
    return std::move(*scene);
}

SceneView viewOf(const Scene& scene, View view, SurfacePath path) {
    SceneView v;
    v.camera = scene.framing(view);
    v.path = path;
    v.tessellation.fixedLevel = 16;
    return v;
}

RenderedImage draw(Scene& scene, const SceneView& view) {
    FrameRequest request;
    request.readPixels = true;
    auto frame = scene.renderFrame(view, request);
    REQUIRE(frame.ok());
    REQUIRE(frame->frame > 0);
    return std::move(frame->image);
}

int differingPixels(const RenderedImage& a, const RenderedImage& b) {
    REQUIRE(a.rgba.size() == b.rgba.size());
    int n = 0;
    for (size_t k = 0; k < a.rgba.size(); k += 4)
        for (size_t c = 0; c < 3; ++c)
            if (a.rgba[k + c] != b.rgba[k + c]) {
                ++n;
                break;
            }
    return n;
}

}  // namespace

TEST_CASE("a scene's offscreen frame shows the lit surfaces", "[engine][scene]") {
    auto context = test::gpuTestContext();
    auto scene = offscreenScene(*context, test::sheetModel(), 320, 200, 4);
    const RenderedImage image = draw(*scene, viewOf(*scene, View::ThreeQuarter, SurfacePath::Tessellation));
    REQUIRE(image.rgba.size() == 320 * 200 * 4);
    const uint8_t background = image.rgba[0];
    int covered = 0, minLuma = 255, maxLuma = 0;
    for (size_t k = 0; k < image.rgba.size(); k += 4) {
        const int luma = (image.rgba[k] * 2 + image.rgba[k + 1] * 5 + image.rgba[k + 2]) / 8;
        if (std::abs(int(image.rgba[k]) - background) > 8) {
            ++covered;
            minLuma = std::min(minLuma, luma);
            maxLuma = std::max(maxLuma, luma);
        }
    }
    const double coverage = double(covered) / (320 * 200);
    INFO("coverage " << coverage << ", luma " << minLuma << ".." << maxLuma);
    CHECK(coverage > 0.08);
    CHECK(coverage < 0.95);
    CHECK(maxLuma - minLuma > 40);  // shaded, not flat
    test::requireNoValidationErrors(*context);
}

TEST_CASE("the compute path draws the same surfaces as the tessellation path", "[engine][scene][compute-path]") {
    auto context = test::gpuTestContext();
    auto scene = offscreenScene(*context, test::sheetModel(), 320, 200, 1);
    const RenderedImage tessellated = draw(*scene, viewOf(*scene, View::ThreeQuarter, SurfacePath::Tessellation));
    REQUIRE(scene->setComputeGrid(65).ok());
    const RenderedImage computed = draw(*scene, viewOf(*scene, View::ThreeQuarter, SurfacePath::Compute));
    // Both paths evaluate the same rational surfaces with the same shading: the images agree but
    // for edge pixels and the slightly different triangulations.
    int covered = 0, different = 0;
    const uint8_t background = tessellated.rgba[0];
    for (size_t k = 0; k < tessellated.rgba.size(); k += 4) {
        const bool a = std::abs(int(tessellated.rgba[k]) - background) > 8;
        const bool b = std::abs(int(computed.rgba[k]) - background) > 8;
        covered += a;
        different += a != b || std::abs(int(tessellated.rgba[k]) - int(computed.rgba[k])) > 24;
    }
    INFO(different << " of " << covered << " covered pixels differ");
    CHECK(covered > 320 * 200 / 12);
    CHECK(different < covered / 50);
    test::requireNoValidationErrors(*context);
}

TEST_CASE("edits, re-planned grids and flat shading show in the next frame, two frames in flight", "[engine][scene]") {
    auto context = test::gpuTestContext();
    std::vector<Surface<double>> surfaces = test::sheetModel();
    auto scene = offscreenScene(*context, surfaces, 200, 160, 1, 2);
    const SurfacePath path = GENERATE(SurfacePath::Compute, SurfacePath::Tessellation);
    INFO((path == SurfacePath::Compute ? "compute path" : "tessellation path"));
    SceneView view = viewOf(*scene, View::Front, path);
    REQUIRE(scene->setComputeGrid(17).ok());
    for (int k = 0; k < 3; ++k) REQUIRE(scene->renderFrame(view).ok());  // frames in flight, nothing waited for

    // Edit a row of surface 1 in overlapping steps, before a frame and between frames; re-plan the
    // grid and shade flat.
    Surface<double>& s = surfaces[1];
    for (int j = 0; j < s.cols; ++j) s.controlPoints[size_t(s.cols + j)].z += 0.3 * s.controlPoints[size_t(j)].w;
    const auto row = std::span(s.controlPoints).subspan(size_t(s.cols), size_t(s.cols));
    REQUIRE(scene->updateControlPoints(1, s.cols, row.first(2)).ok());
    REQUIRE(scene->renderFrame(view).ok());
    REQUIRE(scene->updateControlPoints(1, s.cols + 1, row.subspan(1)).ok());
    REQUIRE(scene->updateControlPoints(1, s.cols, row).ok());
    REQUIRE(scene->setComputeGrid(33).ok());
    view.shading = Shading::Flat;
    const RenderedImage edited = draw(*scene, view);

    auto fresh = offscreenScene(*context, surfaces, 200, 160, 1);
    REQUIRE(fresh->setComputeGrid(33).ok());
    CHECK(differingPixels(edited, draw(*fresh, view)) == 0);
    // Flat: one sample per pixel, so every covered pixel has the surface colour exactly.
    std::set<std::array<uint8_t, 3>> colours;
    for (size_t k = 0; k < edited.rgba.size(); k += 4)
        colours.insert({edited.rgba[k], edited.rgba[k + 1], edited.rgba[k + 2]});
    CHECK(colours.size() == 2);
    CHECK(scene->updateControlPoints(9, 0, row).message() == "surface 9 does not exist");
    test::requireNoValidationErrors(*context);
}

TEST_CASE("a frame reads back the depth under a pixel, and its statistics count the triangles drawn",
          "[engine][scene]") {
    auto context = test::gpuTestContext();
    const auto surfaces = test::sheetModel();
    auto scene = offscreenScene(*context, surfaces, 160, 120, 1);
    REQUIRE(scene->setComputeGrid(17).ok());
    const SceneView view = viewOf(*scene, View::Front, SurfacePath::Compute);
    const RenderedImage image = draw(*scene, view);
    // A covered pixel (the first that differs from the background corner) and the corner.
    int x = 0, y = 0;
    for (int k = 0; k < 160 * 120 && x == 0 && y == 0; ++k)
        if (std::memcmp(&image.rgba[size_t(k) * 4], &image.rgba[0], 3) != 0) x = k % 160, y = k / 160;
    REQUIRE(x + y > 0);
    FrameRequest request;
    request.depthAt = VkOffset2D{x, y};
    auto covered = scene->renderFrame(view, request);
    request.depthAt = VkOffset2D{0, 0};
    auto corner = scene->renderFrame(view, request);
    REQUIRE(covered.ok());
    REQUIRE(corner.ok());
    REQUIRE(covered->depth);
    CHECK(*corner->depth == 1.0f);
    CHECK(*covered->depth < 1.0f);
    // Unprojected (eq. 6.3), the covered pixel's depth lies on the surfaces: near some grid vertex.
    const glm::vec4 ndc((x + 0.5f) / 80.0f - 1.0f, (y + 0.5f) / 60.0f - 1.0f, *covered->depth, 1.0f);
    const glm::vec4 world = glm::inverse(view.camera.viewProjection()) * ndc;
    const glm::vec3 point = glm::vec3(world) / world.w;
    double nearest = 1e300;
    for (const gpu::GpuVertex& v : scene->evaluator()->readVertices())
        nearest = std::min(nearest, double(glm::length(glm::vec3(v.position) - point)));
    const auto [lo, hi] = controlPointBounds(std::span(surfaces));
    CHECK(nearest < 0.05 * glm::length(hi - lo));

    // Every grid cell is two triangles, and each reaches the clipper.
    uint64_t triangles = 0;
    for (const SurfaceGrid& g : scene->evaluator()->grid().surfaces)
        triangles += 2 * (g.u.size() - 1) * (g.v.size() - 1);
    if (context->enabledFeatures().pipelineStatisticsQuery) CHECK(scene->statistics().triangles == triangles);
    auto msaa = offscreenScene(*context, surfaces, 64, 64, 4);
    if (msaa->samples() == VK_SAMPLE_COUNT_4_BIT)
        CHECK(msaa->renderFrame(view, request).error().message == "reading the depth back needs one sample per pixel");
    test::requireNoValidationErrors(*context);
}

TEST_CASE("what frames in flight may use is kept until they finish", "[engine][scene][frame-pacer]") {
    auto context = test::gpuTestContext();
    struct Sentinel {
        bool* destroyed;
        explicit Sentinel(bool* d) : destroyed(d) {}
        Sentinel(Sentinel&& o) noexcept : destroyed(std::exchange(o.destroyed, nullptr)) {}
        ~Sentinel() {
            if (destroyed) *destroyed = true;
        }
    };
    FramePacer pacer(*context, 2);
    bool beforeAny = false, afterFirst = false, afterSecond = false;
    pacer.retire(Sentinel(&beforeAny));  // no frame was submitted: released at the first begin
    pacer.begin();
    CHECK(beforeAny);
    pacer.submit();
    pacer.retire(Sentinel(&afterFirst));
    pacer.begin();
    pacer.submit();
    pacer.retire(Sentinel(&afterSecond));
    CHECK(pacer.submitted() == 2);
    pacer.wait(1);  // frame 2 may still run: only what frame 1 may use goes
    CHECK(afterFirst);
    CHECK_FALSE(afterSecond);
    pacer.waitAll();
    CHECK(afterSecond);
    CHECK(pacer.finishedAt(2).has_value());
    CHECK_FALSE(pacer.finishedAt(3).has_value());
    test::requireNoValidationErrors(*context);
}
