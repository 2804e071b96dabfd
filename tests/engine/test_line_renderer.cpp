#include "engine/scene.h"
#include "tests/engine/gpu_test_context.h"
#include "tests/engine/sheet_model.h"

#include <catch2/catch.hpp>

using namespace mf;

namespace {

// A frame of the scene framing the sheets from the front, read back.
RenderedImage render(Context& context, int width, int height, const SceneView& view) {
    auto scene = Scene::createOffscreen(context, width, height, 1);
    REQUIRE(scene.ok());
    REQUIRE((*scene)->setSurfaces(test::sheetModel()).ok());
    SceneView framed = view;
    framed.camera = (*scene)->framing(View::Front);
    FrameRequest request;
    request.readPixels = true;
    auto frame = (*scene)->renderFrame(framed, request);
    REQUIRE(frame.ok());
    return std::move(frame->image);
}

void controlBox(const std::vector<Surface<double>>& surfaces, glm::vec3& lo, glm::vec3& hi) {
    const auto [low, high] = controlPointBounds(std::span(surfaces));
    lo = glm::vec3(low);
    hi = glm::vec3(high);
}

int count(const RenderedImage& image, bool (*match)(const uint8_t*)) {
    int n = 0;
    for (size_t k = 0; k < image.rgba.size(); k += 4) n += match(&image.rgba[k]);
    return n;
}

bool red(const uint8_t* p) {
    return p[0] > 200 && p[1] < 60 && p[2] < 60;
}
bool green(const uint8_t* p) {
    return p[1] > 200 && p[0] < 60 && p[2] < 60;
}

}  // namespace

TEST_CASE("lines and points are drawn where they project, points in pixels", "[engine][lines]") {
    auto context = test::gpuTestContext();
    const auto surfaces = test::sheetModel();
    glm::vec3 lo, hi;
    controlBox(surfaces, lo, hi);
    SceneView view;
    view.drawSurfaces = false;
    const glm::vec3 centre = (lo + hi) * 0.5f;
    // A red line through the centre across the whole box, a green point at the centre.
    const std::vector<LineVertex> lines = {{glm::vec3(lo.x - 1000, centre.y, centre.z), packColour(1, 0, 0)},
                                           {glm::vec3(hi.x + 1000, centre.y, centre.z), packColour(1, 0, 0)}};
    const std::vector<LineVertex> points = {{centre, packColour(0, 1, 0)}};
    view.lines = lines;
    view.points = points;
    view.lineStyle.pointSize = 5;
    const RenderedImage rendered = render(*context, 200, 100, view);
    const RenderedImage* image = &rendered;
    // The line spans the image width along the middle row; the point is a 5 x 5 square on top.
    int redInMiddle = 0;
    for (int x = 0; x < 200; ++x) {
        const uint8_t* row49 = &image->rgba[(49 * 200 + x) * 4];
        const uint8_t* row50 = &image->rgba[(50 * 200 + x) * 4];
        redInMiddle += red(row49) || red(row50) || green(row49) || green(row50);
    }
    CHECK(redInMiddle == 200);
    CHECK(count(*image, red) + count(*image, green) < 200 * 3);  // one pixel wide, not a band
    CHECK(count(*image, green) == 25);
    const uint8_t* centrePixel = &image->rgba[(50 * 200 + 100) * 4];
    CHECK(green(centrePixel));
    test::requireNoValidationErrors(*context);
}

TEST_CASE("lines on a surface stay visible, behind it they are hidden", "[engine][lines]") {
    auto context = test::gpuTestContext();
    const auto surfaces = test::sheetModel();
    glm::vec3 lo, hi;
    controlBox(surfaces, lo, hi);
    SceneView view;
    view.path = SurfacePath::Tessellation;
    view.lighting.surfaceColour = glm::vec3(0.2f);
    // Far behind the model (the front view looks along -z): hidden by the surfaces.
    const float behind = lo.z - 0.45f * (hi.z - lo.z) - 1e-3f;
    const glm::vec3 c = (lo + hi) * 0.5f;
    const std::vector<LineVertex> lines = {{glm::vec3(lo.x, c.y, behind), packColour(1, 0, 0)},
                                           {glm::vec3(hi.x, c.y, behind), packColour(1, 0, 0)}};
    view.lines = lines;
    const RenderedImage hidden = render(*context, 160, 120, view);
    view.drawSurfaces = false;
    const RenderedImage shown = render(*context, 160, 120, view);
    CHECK(count(shown, red) > 50);
    CHECK(count(hidden, red) < count(shown, red) / 4);
    test::requireNoValidationErrors(*context);
}
