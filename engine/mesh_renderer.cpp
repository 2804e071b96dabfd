#include "engine/mesh_renderer.h"

#include "engine/pipeline_builder.h"
#include "engine/vk/check.h"
#include "shaders/mesh_vert.h"
#include "shaders/surface_frag.h"

namespace mf {
namespace {

struct GridConstants {  // shaders/mesh.vert's
    int firstVertex, gridV;
};

// Two triangles per grid cell, counter-clockwise seen from the side the surface normal faces.
std::vector<uint32_t> gridIndices(int gridU, int gridV) {
    std::vector<uint32_t> out;
    out.reserve(size_t(gridU - 1) * size_t(gridV - 1) * 6);
    for (int i = 0; i + 1 < gridU; ++i)
        for (int j = 0; j + 1 < gridV; ++j) {
            const uint32_t a = uint32_t(i * gridV + j), b = a + 1, c = a + uint32_t(gridV), d = c + 1;
            out.insert(out.end(), {a, c, b, b, c, d});
        }
    return out;
}

}  // namespace

Result<std::unique_ptr<MeshRenderer>> MeshRenderer::create(Context& context, const ComputeEvaluator& evaluator,
                                                           VkRenderPass renderPass, VkSampleCountFlagBits samples,
                                                           int frameSlots) {
    std::unique_ptr<MeshRenderer> r(new MeshRenderer(context, evaluator));
    const VkDevice device = context.device();
    std::vector<uint32_t> indices;
    for (const SurfaceGrid& g : evaluator.grid().surfaces) {
        r->draws_.push_back({static_cast<uint32_t>(indices.size()), 0});
        const std::vector<uint32_t> surface = gridIndices(static_cast<int>(g.u.size()), static_cast<int>(g.v.size()));
        indices.insert(indices.end(), surface.begin(), surface.end());
        r->draws_.back().indexCount = static_cast<uint32_t>(surface.size());
    }
    r->indices_ =
        Buffer(context, indices.size() * sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT, MemoryUse::GpuOnly);
    r->indices_.upload(0, std::as_bytes(std::span(indices)));
    r->frames_ = std::make_unique<FrameUniforms>(context, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                                                 frameSlots, false);
    r->verticesLayout_ = createStorageSetLayout(device, 1, VK_SHADER_STAGE_VERTEX_BIT);
    const VkDescriptorPoolSize sizes[1] = {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1}};
    r->vertices_ = allocateDescriptorSet(device, r->verticesLayout_.get(), sizes);
    const Buffer* buffers[1] = {&evaluator.vertices()};
    writeStorageSet(device, r->vertices_.set, buffers);

    const VkDescriptorSetLayout layouts[2] = {r->verticesLayout_.get(), r->frames_->layout()};
    const VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(GridConstants)};
    r->pipelineLayout_ = createPipelineLayout(device, layouts, std::span(&range, 1));
    const VkPipelineLayout layout = r->pipelineLayout_.get();
    const vk::UniqueShaderModule vert = createShaderModule(device, mesh_vert);
    const vk::UniqueShaderModule frag = createShaderModule(device, surface_frag);
    PipelineBuilder builder;
    builder.stage(VK_SHADER_STAGE_VERTEX_BIT, vert.get()).stage(VK_SHADER_STAGE_FRAGMENT_BIT, frag.get());
    builder.samples = samples;
    r->pipeline_ = builder.build(device, layout, renderPass);
    return r;
}

void MeshRenderer::update(const FrameSettings& settings, int slot) {
    frames_->write(slot, makeGpuFrame(settings, 0, 0, false));
}

void MeshRenderer::record(VkCommandBuffer cmd, int slot) const {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get());
    const VkDescriptorSet sets[2] = {vertices_.set, frames_->set(slot)};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_.get(), 0, 2, sets, 0, nullptr);
    vkCmdBindIndexBuffer(cmd, indices_.get(), 0, VK_INDEX_TYPE_UINT32);
    for (size_t s = 0; s < draws_.size(); ++s) {
        const SurfaceGrid& g = evaluator_.grid().surfaces[s];
        const GridConstants grid{g.firstVertex, static_cast<int>(g.v.size())};
        vkCmdPushConstants(cmd, pipelineLayout_.get(), VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof grid, &grid);
        vkCmdDrawIndexed(cmd, draws_[s].indexCount, 1, draws_[s].firstIndex, g.firstVertex, static_cast<uint32_t>(s));
    }
}

long long MeshRenderer::triangleCount() const {
    long long indices = 0;
    for (const Draw& d : draws_) indices += d.indexCount;
    return indices / 3;
}

}  // namespace mf
