#include "engine/surface_renderer.h"

#include "engine/pipeline_builder.h"
#include "engine/vk/check.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "shaders/surface_capture_tese.h"
#include "shaders/surface_frag.h"
#include "shaders/surface_tesc.h"
#include "shaders/surface_tese.h"
#include "shaders/surface_vert.h"

namespace mf {
namespace {

constexpr int kMaxVerticesPerDraw = 65535;  // lavapipe: more in one draw renders wrongly
constexpr int kMaxLevel = 64;
constexpr VkDeviceSize kCaptureHeader = 16;  // the capture's counter, padded to a vec4

}  // namespace

Result<std::unique_ptr<SurfaceRenderer>> SurfaceRenderer::create(Context& context, const GpuModel& model,
                                                                 VkRenderPass renderPass, VkSampleCountFlagBits samples,
                                                                 bool capture, int frameSlots) {
    if (!context.enabledFeatures().tessellationShader)
        return Error{"device " + context.deviceName() + " lacks tessellationShader"};
    if (capture && !context.enabledFeatures().vertexPipelineStoresAndAtomics)
        return Error{"device " + context.deviceName() + " lacks vertexPipelineStoresAndAtomics (vertex capture)"};
    std::unique_ptr<SurfaceRenderer> r(new SurfaceRenderer(context, model));
    r->capture_ = capture;
    const VkDevice device = context.device();

    const VkShaderStageFlags frameStages = VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT |
                                           VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
    r->frames_ = std::make_unique<FrameUniforms>(context, frameStages, frameSlots, capture);
    const VkDescriptorSetLayout frameLayout = r->frames_->layout();
    const VkDescriptorSetLayout layouts[2] = {model.setLayout(), frameLayout};
    r->pipelineLayout_ = createPipelineLayout(device, layouts);
    const VkPipelineLayout pipelineLayout = r->pipelineLayout_.get();

    const vk::UniqueShaderModule vert = createShaderModule(device, surface_vert);
    const vk::UniqueShaderModule tesc = createShaderModule(device, surface_tesc);
    const vk::UniqueShaderModule tese =
        capture ? createShaderModule(device, surface_capture_tese) : createShaderModule(device, surface_tese);
    const vk::UniqueShaderModule frag = createShaderModule(device, surface_frag);
    for (bool rule : {false, true}) {
        const DegenerateRuleConstant constant(rule);
        PipelineBuilder builder;
        builder.topology = VK_PRIMITIVE_TOPOLOGY_PATCH_LIST;
        builder.patchControlPoints = 1;
        builder.samples = samples;
        builder.stage(VK_SHADER_STAGE_VERTEX_BIT, vert.get())
            .stage(VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT, tesc.get(), &constant.info)
            .stage(VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT, tese.get(), &constant.info)
            .stage(VK_SHADER_STAGE_FRAGMENT_BIT, frag.get());
        r->pipelines_[rule] = builder.build(device, pipelineLayout, renderPass);
    }
    return r;
}

void SurfaceRenderer::update(const FrameSettings& s, int slot) {
    const Tessellation& t = s.tessellation;
    const int fixedLevel = std::clamp(t.fixedLevel, 0, kMaxLevel);
    const int maxLevel = fixedLevel > 0 ? fixedLevel : std::clamp(t.maxLevel, 1, kMaxLevel);
    patchesPerDraw_ = std::max(1, kMaxVerticesPerDraw / ((maxLevel + 1) * (maxLevel + 1)));
    if (capture_) {
        // Room for every vertex of every patch at the highest level, within the device's limit
        // (capturedRecords reports an overflow); the counter starts at 0.
        const VkDeviceSize size =
            std::min<VkDeviceSize>(kCaptureHeader + static_cast<VkDeviceSize>(model_.patchCount()) * (maxLevel + 1) *
                                                        (maxLevel + 1) * sizeof(gpu::GpuCapturedVertex),
                                   context_.properties().limits.maxStorageBufferRange);
        if (captureBuffer_.size() != size) {
            captureBuffer_ = Buffer(context_, size, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Readback);
            frames_->bindStorage(captureBuffer_);
        }
        const uint32_t zero[4] = {0, 0, 0, 0};
        captureBuffer_.upload(0, std::as_bytes(std::span(zero)));
        captureLevel_ = fixedLevel;
    }
    frames_->write(slot, makeGpuFrame(s, fixedLevel, maxLevel, capture_));
}

void SurfaceRenderer::record(VkCommandBuffer cmd, int slot) const {
    const VkDescriptorSet sets[2] = {model_.descriptorSet(), frames_->set(slot)};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_.get(), 0, 2, sets, 0, nullptr);
    // Surface by surface with the pipeline variant it needs, in draws of at most patchesPerDraw_.
    int bound = -1;
    for (int s = 0; s < model_.surfaceCount(); ++s) {
        const gpu::GpuSurface& surface = model_.surface(s);
        const int rule = needsDegenerateRule(surface) ? 1 : 0;
        if (rule != bound) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_[rule].get());
        bound = rule;
        const int end = surface.firstPatch + surface.patchesU * surface.patchesV;
        for (int first = surface.firstPatch; first < end; first += patchesPerDraw_) {
            const int count = std::min(patchesPerDraw_, end - first);
            vkCmdDraw(cmd, static_cast<uint32_t>(count), 1, static_cast<uint32_t>(first), 0);
        }
    }
}

std::vector<gpu::GpuCapturedVertex> SurfaceRenderer::capturedRecords() const {
    uint32_t count = 0;
    captureBuffer_.download(0, std::as_writable_bytes(std::span(&count, 1)));
    const size_t capacity = (captureBuffer_.size() - kCaptureHeader) / sizeof(gpu::GpuCapturedVertex);
    if (count > capacity)
        throw std::runtime_error("the vertex capture overflowed its buffer (" + std::to_string(count) +
                                 " vertices, room for " + std::to_string(capacity) + ")");
    std::vector<gpu::GpuCapturedVertex> out(count);
    captureBuffer_.download(kCaptureHeader, std::as_writable_bytes(std::span(out)));
    return out;
}

std::vector<gpu::GpuVertex> SurfaceRenderer::capturedVertices() const {
    const int n = captureLevel_ + 1;
    std::vector<gpu::GpuVertex> out(static_cast<size_t>(model_.patchCount()) * n * n);
    for (const gpu::GpuCapturedVertex& v : capturedRecords()) {
        const auto i = static_cast<size_t>(std::lround(v.coordinates.x * captureLevel_)),
                   j = static_cast<size_t>(std::lround(v.coordinates.y * captureLevel_));
        out[static_cast<size_t>(v.coordinates.z) * n * n + i * n + j] = {v.position, v.normal};
    }
    return out;
}

}  // namespace mf
