#pragma once
// Something a Scene draws every frame: the face's surfaces, and next to them whatever else the
// face is made of (meshes driven by the same unit weights, blended on the GPU). A drawable is
// created for the scene's render pass, sample count and frames in flight; per frame it records its
// compute work before the render pass (prepare) and its draws inside it (draw).

#include "engine/scene_view.h"

#include <vulkan/vulkan.h>
#include <span>

namespace mf {

struct FrameContext {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    int slot = 0;  // the frame in flight: per-slot uniforms may be written, its previous use has finished
    const SceneView& view;
    VkExtent2D extent{};
    std::span<const double> weights;  // the scene's unit weights this frame
};

class Drawable {
public:
    virtual ~Drawable() = default;
    // Outside the render pass: uploads, blends, evaluations and uniforms this frame needs.
    virtual Status prepare(const FrameContext& frame) = 0;
    // Inside the render pass.
    virtual void draw(const FrameContext& frame) = 0;
};

}  // namespace mf
