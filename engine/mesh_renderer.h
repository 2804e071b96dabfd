#pragma once
// The compute path of the renderer: the ComputeEvaluator's grid of evaluated vertices
// per surface, drawn as indexed triangles, shaded by the same fragment stage as the tessellation
// path. Evaluation runs only when the control points change (an edit, a morph blend); a frame that
// only moves the camera just draws. Fixed density: each surface's grid of the evaluator.

#include "engine/compute_evaluator.h"
#include "engine/frame_uniforms.h"

namespace mf {

class MeshRenderer {
public:
    static Result<std::unique_ptr<MeshRenderer>> create(Context& context, const ComputeEvaluator& evaluator,
                                                        VkRenderPass renderPass, VkSampleCountFlagBits samples,
                                                        int frameSlots = 1);
    void update(const FrameSettings& settings, int slot = 0);
    // Inside the render pass; the evaluator's vertices must be current (evaluator.record earlier).
    void record(VkCommandBuffer cmd, int slot = 0) const;
    long long triangleCount() const;

private:
    MeshRenderer(Context& context, const ComputeEvaluator& evaluator) : context_(context), evaluator_(evaluator) {}
    Context& context_;
    const ComputeEvaluator& evaluator_;
    struct Draw {
        uint32_t firstIndex, indexCount;
    };
    std::vector<Draw> draws_;  // one per surface
    Buffer indices_;
    std::unique_ptr<FrameUniforms> frames_;
    vk::UniqueDescriptorSetLayout verticesLayout_;
    OwnedDescriptorSet vertices_;
    vk::UniquePipelineLayout pipelineLayout_;
    vk::UniquePipeline pipeline_;
};

}  // namespace mf
