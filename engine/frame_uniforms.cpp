#include "engine/frame_uniforms.h"

#include "engine/vk/check.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace mf {

gpu::GpuFrame makeGpuFrame(const FrameSettings& s, int fixedLevel, int maxLevel, bool capture) {
    gpu::GpuFrame f{};
    f.viewProjection = s.camera.viewProjection();
    f.eye = glm::vec4(s.camera.eye, 1.0f);
    f.viewport = glm::vec4(float(s.viewport.width), float(s.viewport.height),
                           std::max(s.tessellation.targetEdgePixels, 0.5f), float(maxLevel));
    f.tessellation = glm::vec4(float(fixedLevel), capture ? 1.0f : 0.0f, 0, 0);
    const Lighting& l = s.lighting;
    f.lightDirection = glm::vec4(glm::normalize(l.direction), l.ambient);
    f.lightColour = glm::vec4(l.colour, l.diffuse);
    f.surfaceColour = glm::vec4(l.surfaceColour, l.specular);
    f.material = glm::vec4(l.shininess, s.wireframePixels, float(s.highlightSurface), 0);
    return f;
}

FrameUniforms::FrameUniforms(Context& context, VkShaderStageFlags stages, int slots, bool withStorage)
    : context_(context) {
    const VkDevice device = context.device();
    const VkDescriptorSetLayoutBinding bindings[2] = {
        {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, stages, nullptr},
        {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT, nullptr}};
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.bindingCount = withStorage ? 2 : 1;
    setInfo.pBindings = bindings;
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    vk::check(vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &layout), "vkCreateDescriptorSetLayout");
    layout_ = vk::UniqueDescriptorSetLayout(device, layout);
    const VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1},
                                           {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1}};
    for (int slot = 0; slot < std::max(slots, 1); ++slot) {
        buffers_.emplace_back(context, sizeof(gpu::GpuFrame), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryUse::Upload);
        sets_.push_back(allocateDescriptorSet(device, layout, std::span(sizes, withStorage ? 2 : 1)));
        VkDescriptorBufferInfo info{buffers_.back().get(), 0, VK_WHOLE_SIZE};
        VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        write.dstSet = sets_.back().set;
        write.descriptorCount = 1;
        write.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        write.pBufferInfo = &info;
        vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
    }
}

void FrameUniforms::write(int slot, const gpu::GpuFrame& frame) {
    buffers_[static_cast<size_t>(slot)].upload(0, std::as_bytes(std::span(&frame, 1)));
}

void FrameUniforms::bindStorage(const Buffer& buffer) {
    VkDescriptorBufferInfo info{buffer.get(), 0, VK_WHOLE_SIZE};
    for (const OwnedDescriptorSet& set : sets_) {
        VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        write.dstSet = set.set;
        write.dstBinding = 1;
        write.descriptorCount = 1;
        write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        write.pBufferInfo = &info;
        vkUpdateDescriptorSets(context_.device(), 1, &write, 0, nullptr);
    }
}

}  // namespace mf
