#pragma once
// Morph targets on the GPU (the mechanism expression playback uses): K delta nets over all of a
// GpuModel's control points, blended with per-frame weights into the control points the
// evaluators read (shaders/morph_blend.comp; the formula of core/model/morph.h). Blending runs
// before evaluation in the same command buffer; edits of the base (GpuModel::updateControlPoints)
// take effect at the next blend. The weights live in one host-visible buffer per frame slot (one
// per frame in flight), so a frame's weights are written while the previous frame's blend may
// still read its own.

#include "core/model/morph.h"
#include "engine/gpu_model.h"

namespace mf {

class MorphBlender {
public:
    // Each delta net holds model.controlPointCount() (dx, dy, dz, dw), in the model's order.
    static Result<std::unique_ptr<MorphBlender>> create(Context& context, GpuModel& model,
                                                        std::span<const DeltaNet> deltas, int frameSlots = 1);

    // One weight per target, for slot `slot`, whose previous blend the GPU has finished.
    Status setWeights(std::span<const double> weights, int slot = 0);
    // Records the blend with slot `slot`'s weights, with barriers: uploads before it, and its
    // output visible to the evaluators' shader reads after it.
    void record(VkCommandBuffer cmd, int slot = 0) const;
    int targetCount() const { return targets_; }

private:
    MorphBlender(Context& context, GpuModel& model) : context_(context), model_(model) {}

    Context& context_;
    GpuModel& model_;
    struct Slot {
        Buffer weights;
        OwnedDescriptorSet set;
    };
    int targets_ = 0;
    Buffer deltas_;
    Buffer masks_;  // which targets move each workgroup's block of points
    vk::UniqueDescriptorSetLayout setLayout_;
    std::vector<Slot> slots_;
    vk::UniquePipelineLayout pipelineLayout_;
    vk::UniquePipeline pipeline_;
};

}  // namespace mf
