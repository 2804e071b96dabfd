#pragma once
// What one frame of a Scene shows (camera, path, shading, overlay lines), what it reads back, and
// what comes back: the scene's whole per-frame input, so a front end hands over its state and
// steers nothing else.

#include "engine/camera.h"
#include "engine/frame_uniforms.h"
#include "engine/line_renderer.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace mf {

// How the surfaces are evaluated for drawing: tessellation shaders per knot span, or the compute
// evaluator's grids drawn as triangles (the editor's default; faster on lavapipe).
enum class SurfacePath { Tessellation, Compute };

// How the surfaces are coloured: Lit (Blinn-Phong with the view's Lighting) or Flat (the surface
// colour alone). Analysis modes (zebra stripes, curvature, seam continuity) and textured skin
// belong here as further modes.
enum class Shading { Lit, Flat };

struct SceneView {
    Camera camera;  // model transform included
    SurfacePath path = SurfacePath::Compute;
    Tessellation tessellation;  // the tessellation path's levels
    Shading shading = Shading::Lit;
    Lighting lighting;
    float wireframePixels = 0.0f;  // 0: no wireframe
    int highlightSurface = -1;     // a surface drawn tinted; -1: none
    bool drawSurfaces = true;
    // Lines (vertex pairs) and points drawn with the surfaces, depth-tested (curves, control nets,
    // control points, axes); they must stay valid until renderFrame returns.
    std::span<const LineVertex> lines, points;
    LineStyle lineStyle;
    float background[4] = {0.03f, 0.035f, 0.045f, 1.0f};  // linear RGBA
};

struct FrameRequest {
    bool readPixels = false;            // the final image, read back after the frame
    std::optional<VkOffset2D> depthAt;  // the depth buffer at this pixel, read back after the frame
    // The caller's draws inside the render pass, after the scene's (the editor's panels).
    std::function<void(VkCommandBuffer)> recordInPass;
};

struct RenderedImage {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba;  // sRGB-encoded, rows top down
};

struct FrameResult {
    uint64_t frame = 0;          // its number; 0 when it was not drawn
    bool outOfDate = false;      // a window's swapchain no longer fits: resize, then draw again
    RenderedImage image;         // with readPixels
    std::optional<float> depth;  // with depthAt: 1 where nothing was drawn
};

}  // namespace mf
