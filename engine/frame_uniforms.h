#pragma once
// The per-frame uniforms (gpu::GpuFrame) of the renderers, one buffer and descriptor set per frame
// slot (one slot per frame in flight), as descriptor set 1 of their pipelines: binding 0 the
// uniform buffer, and optionally binding 1 a storage buffer (the tessellation renderer's vertex
// capture).

#include "engine/buffer.h"
#include "engine/camera.h"
#include "engine/gpu_model.h"

#include <glm/vec3.hpp>

#include <vector>

namespace mf {

struct Tessellation {
    int fixedLevel = 16;             // 1..64; 0 selects adaptive
    float targetEdgePixels = 16.0f;  // adaptive: wanted screen length of a tessellated edge
    int maxLevel = 64;               // adaptive: upper bound
};

struct Lighting {
    glm::vec3 direction{0.4f, 0.5f, 1.0f};  // towards the light
    glm::vec3 colour{1.0f};
    float ambient = 0.18f, diffuse = 0.85f, specular = 0.25f, shininess = 32.0f;
    glm::vec3 surfaceColour{0.80f, 0.56f, 0.45f};  // linear RGB (a skin tone)
};

struct FrameSettings {
    Camera camera;
    VkExtent2D viewport{};
    Tessellation tessellation;
    Lighting lighting;
    float wireframePixels = 0.0f;  // 0: no wireframe
    int highlightSurface = -1;     // a surface drawn tinted (the editor's selection); -1: none
};

// The uniform block for `settings`; fixedLevel and maxLevel already clamped.
gpu::GpuFrame makeGpuFrame(const FrameSettings& settings, int fixedLevel, int maxLevel, bool capture);

class FrameUniforms {
public:
    FrameUniforms(Context& context, VkShaderStageFlags stages, int slots, bool withStorage);
    VkDescriptorSetLayout layout() const { return layout_.get(); }
    VkDescriptorSet set(int slot) const { return sets_[static_cast<size_t>(slot)].set; }
    int slots() const { return static_cast<int>(buffers_.size()); }
    void write(int slot, const gpu::GpuFrame& frame);
    // Binding 1 of every slot's set (withStorage only).
    void bindStorage(const Buffer& buffer);

private:
    Context& context_;
    vk::UniqueDescriptorSetLayout layout_;
    std::vector<Buffer> buffers_;
    std::vector<OwnedDescriptorSet> sets_;
};

}  // namespace mf
