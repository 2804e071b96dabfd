#pragma once
// Renders surfaces to an RGBA image without a window (mimicface render, tests, benchmarks).

#include "engine/offscreen_target.h"
#include "engine/surface_renderer.h"

#include <span>

namespace mf {

struct RenderRequest {
    int width = 1280;
    int height = 720;
    int samples = 4;  // MSAA where the device has it
    View view = View::Front;
    Tessellation tessellation;
    Lighting lighting;
    float wireframePixels = 0.0f;
    float background[4] = {0.03f, 0.035f, 0.045f, 1.0f};  // linear RGBA
};

struct RenderedImage {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // sRGB-encoded, rows top down
};

// The bounding box of the control points (which contains the surfaces: positive weights keep
// each surface inside its control net's convex hull).
void controlBox(std::span<const Surface<double>> surfaces, glm::vec3& lo, glm::vec3& hi);

Result<RenderedImage> renderHeadless(Context& context, std::span<const Surface<double>> surfaces,
                                     const RenderRequest& request);

}  // namespace mf
