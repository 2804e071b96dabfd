#include "engine/morph_blender.h"

#include "engine/vk/check.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "shaders/morph_blend_comp.h"

namespace mf {
namespace {

constexpr uint32_t kGroupSize = 64;  // local_size_x of morph_blend.comp

struct PushConstants {  // as morph_blend.comp's
    int count;
    int targets;
};

// Bit k % 32 of word k / 32 of a workgroup's block of kGroupSize control points: target k moves
// some point of the block. Expression units are local (about 40 % of their deltas are non-zero),
// so the blend skips most (block, target) pairs; skipped deltas are exactly zero.
std::vector<uint32_t> blockTargetMasks(std::span<const glm::vec4> packed, size_t count, size_t targets) {
    const size_t words = (targets + 31) / 32, blocks = (count + kGroupSize - 1) / kGroupSize;
    std::vector<uint32_t> masks(blocks * words, 0u);
    for (size_t k = 0; k < targets; ++k)
        for (size_t i = 0; i < count; ++i)
            if (packed[k * count + i] != glm::vec4(0.0f)) masks[i / kGroupSize * words + k / 32] |= 1u << (k % 32);
    return masks;
}

}  // namespace

Result<std::unique_ptr<MorphBlender>> MorphBlender::create(Context& context, GpuModel& model,
                                                           std::span<const DeltaNet> deltas, int frameSlots) {
    if (deltas.empty()) return Error{"no morph targets"};
    const size_t count = static_cast<size_t>(model.controlPointCount());
    std::vector<glm::vec4> packed;
    packed.reserve(deltas.size() * count);
    for (size_t k = 0; k < deltas.size(); ++k) {
        if (deltas[k].size() != count)
            return Error{"morph target " + std::to_string(k) + " has " + std::to_string(deltas[k].size()) +
                         " deltas for " + std::to_string(count) + " control points"};
        for (const glm::dvec4& d : deltas[k]) {
            if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z) || !std::isfinite(d.w))
                return Error{"morph target " + std::to_string(k) + " has a non-finite delta"};
            packed.emplace_back(d);
        }
    }
    std::unique_ptr<MorphBlender> b(new MorphBlender(context, model));
    b->targets_ = static_cast<int>(deltas.size());
    const VkDevice device = context.device();
    b->deltas_ =
        Buffer(context, packed.size() * sizeof(glm::vec4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::GpuOnly);
    b->deltas_.upload(0, std::as_bytes(std::span(packed)));
    const std::vector<uint32_t> masks = blockTargetMasks(packed, count, deltas.size());
    b->masks_ =
        Buffer(context, masks.size() * sizeof(uint32_t), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::GpuOnly);
    b->masks_.upload(0, std::as_bytes(std::span(masks)));
    b->setLayout_ = createStorageSetLayout(device, 5, VK_SHADER_STAGE_COMPUTE_BIT);
    const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 5};
    const std::vector<double> zeros(deltas.size(), 0.0);
    for (int slot = 0; slot < std::max(frameSlots, 1); ++slot) {
        Slot& s = b->slots_.emplace_back();
        s.weights =
            Buffer(context, deltas.size() * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Upload);
        s.set = allocateDescriptorSet(device, b->setLayout_.get(), std::span(&poolSize, 1));
        const Buffer* buffers[5] = {&model.baseControlPoints(), &b->deltas_, &s.weights, &model.controlPoints(),
                                    &b->masks_};
        writeStorageSet(device, s.set.set, buffers);
        if (Status st = b->setWeights(zeros, slot); !st) return st.error();
    }

    const VkDescriptorSetLayout layout = b->setLayout_.get();
    const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(PushConstants)};
    b->pipelineLayout_ = createPipelineLayout(device, std::span(&layout, 1), std::span(&push, 1));
    const VkPipelineLayout pipelineLayout = b->pipelineLayout_.get();
    const vk::UniqueShaderModule module = createShaderModule(device, morph_blend_comp);
    VkComputePipelineCreateInfo pipelineInfo{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    pipelineInfo.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    pipelineInfo.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    pipelineInfo.stage.module = module.get();
    pipelineInfo.stage.pName = "main";
    pipelineInfo.layout = pipelineLayout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    vk::check(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &pipelineInfo, nullptr, &pipeline),
              "vkCreateComputePipelines");
    b->pipeline_ = vk::UniquePipeline(device, pipeline);
    return b;
}

Status MorphBlender::setWeights(std::span<const double> weights, int slot) {
    if (weights.size() != static_cast<size_t>(targets_))
        return Error{std::to_string(weights.size()) + " weights for " + std::to_string(targets_) + " morph targets"};
    std::vector<float> values;
    for (size_t k = 0; k < weights.size(); ++k) {
        if (!std::isfinite(weights[k])) return Error{"morph weight " + std::to_string(k) + " is not finite"};
        values.push_back(static_cast<float>(weights[k]));
    }
    slots_[static_cast<size_t>(slot)].weights.upload(0, std::as_bytes(std::span(values)));
    return {};
}

void MorphBlender::record(VkCommandBuffer cmd, int slot) const {
    GpuModel::recordUploadBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
    const VkDescriptorSet set = slots_[static_cast<size_t>(slot)].set.set;
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout_.get(), 0, 1, &set, 0, nullptr);
    const PushConstants push{model_.controlPointCount(), targets_};
    vkCmdPushConstants(cmd, pipelineLayout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
    vkCmdDispatch(cmd, (static_cast<uint32_t>(push.count) + kGroupSize - 1) / kGroupSize, 1, 1);
    // The blended control points, before any evaluator reads them (and before the next blend's
    // writes, after earlier reads: execution dependency through the same stages).
    VkMemoryBarrier after{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    after.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    after.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TESSELLATION_CONTROL_SHADER_BIT |
                             VK_PIPELINE_STAGE_TESSELLATION_EVALUATION_SHADER_BIT,
                         0, 1, &after, 0, nullptr, 0, nullptr);
}

}  // namespace mf
