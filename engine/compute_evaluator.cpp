#include "engine/compute_evaluator.h"

#include "engine/vk/check.h"

#include <algorithm>
#include <cstdint>

#include "shaders/evaluate_grid_comp.h"
#include "shaders/seam_copy_comp.h"
#include "shaders/tabulate_columns_comp.h"

namespace mf {
namespace {

constexpr uint32_t kGroup = 64;  // local_size_x of tabulate_columns.comp and seam_copy.comp
constexpr uint32_t kOutputBindings = 4;

struct PushConstants {  // shaders/grid.glsl's
    int surface;
    int gridU, gridV;
    int firstVertex;
    int firstU, firstV;
    int rowsPerGroup;
};
constexpr int kMaxSharedColumns = 256;  // evaluate_grid.comp's, rows x control columns

// Surface s's push constants; firstParameter: where its samples start in the parameter table.
// A workgroup takes as many rows as keep its lanes busy and its row curves in shared memory.
PushConstants pushConstants(const ComputeGrid& grid, const gpu::GpuSurface& surface, int s, int firstParameter) {
    const SurfaceGrid& g = grid.surfaces[static_cast<size_t>(s)];
    const int gridU = static_cast<int>(g.u.size()), gridV = static_cast<int>(g.v.size());
    const int rows = std::clamp(std::min(int(kGroup) / gridV, kMaxSharedColumns / surface.cols), 1, gridU);
    return {s, gridU, gridV, g.firstVertex, firstParameter, firstParameter + gridU, rows};
}

uint32_t groups(size_t count) {
    return static_cast<uint32_t>((count + kGroup - 1) / kGroup);
}

}  // namespace

Result<std::unique_ptr<ComputeEvaluator>> ComputeEvaluator::create(Context& context, const GpuModel& model, int grid) {
    if (grid < 2 || grid > 1024) return Error{"grid " + std::to_string(grid) + " is outside 2..1024"};
    std::unique_ptr<ComputeEvaluator> e(new ComputeEvaluator(context, model));
    e->grid_ = planComputeGrid(model.createdSurfaces(), model.patches(), model.seams(), grid);
    std::vector<float> parameters;
    for (const SurfaceGrid& g : e->grid_.surfaces) {
        parameters.insert(parameters.end(), g.u.begin(), g.u.end());
        parameters.insert(parameters.end(), g.v.begin(), g.v.end());
    }
    e->firstParameters_.clear();
    for (size_t s = 0, first = 0; s < e->grid_.surfaces.size(); ++s) {
        e->firstParameters_.push_back(static_cast<int>(first));
        first += e->grid_.surfaces[s].u.size() + e->grid_.surfaces[s].v.size();
    }
    const auto& copies = e->grid_.seamCopies;
    static_assert(sizeof(copies[0]) == 2 * sizeof(int));  // seam_copy.comp's ivec2
    constexpr VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    e->vertices_ = Buffer(context, static_cast<VkDeviceSize>(e->vertexCount()) * sizeof(gpu::GpuVertex),
                          storage | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, MemoryUse::GpuOnly);
    // Row and column bases, indexed like the parameter table.
    e->columns_ = Buffer(context, parameters.size() * sizeof(gpu::GpuBasisColumn), storage, MemoryUse::GpuOnly);
    e->parameters_ = Buffer(context, parameters.size() * sizeof(float), storage, MemoryUse::GpuOnly);
    e->parameters_.upload(0, std::as_bytes(std::span(parameters)));
    e->copies_ = Buffer(context, std::max<size_t>(copies.size(), 1) * sizeof(copies[0]), storage, MemoryUse::GpuOnly);
    if (!copies.empty()) e->copies_.upload(0, std::as_bytes(std::span(copies)));
    const VkDevice device = context.device();
    e->outputLayout_ = createStorageSetLayout(device, kOutputBindings, VK_SHADER_STAGE_COMPUTE_BIT);

    const VkDescriptorSetLayout layouts[2] = {model.setLayout(), e->outputLayout_.get()};
    const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(PushConstants)};
    e->pipelineLayout_ = createPipelineLayout(device, layouts, std::span(&push, 1));
    const VkPipelineLayout pipelineLayout = e->pipelineLayout_.get();

    auto pipeline = [&](std::span<const uint32_t> code, bool rule) {
        const vk::UniqueShaderModule module = createShaderModule(device, code);
        const DegenerateRuleConstant constant(rule);
        VkComputePipelineCreateInfo pipelineInfo{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
        pipelineInfo.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
        pipelineInfo.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
        pipelineInfo.stage.module = module.get();
        pipelineInfo.stage.pName = "main";
        pipelineInfo.stage.pSpecializationInfo = &constant.info;
        pipelineInfo.layout = pipelineLayout;
        VkPipeline created = VK_NULL_HANDLE;
        vk::check(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &pipelineInfo, nullptr, &created),
                  "vkCreateComputePipelines");
        return vk::UniquePipeline(device, created);
    };
    e->pipelines_[0] = pipeline(evaluate_grid_comp, false);
    e->pipelines_[1] = pipeline(evaluate_grid_comp, true);
    e->seamCopy_ = pipeline(seam_copy_comp, false);
    const vk::UniquePipeline tabulate = pipeline(tabulate_columns_comp, false);

    const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kOutputBindings};
    e->output_ = allocateDescriptorSet(device, layouts[1], std::span(&poolSize, 1));
    const Buffer* output[kOutputBindings] = {&e->vertices_, &e->columns_, &e->parameters_, &e->copies_};
    writeStorageSet(device, e->output_.set, output);

    // The grid columns' v-bases depend on the knots and the grid only, which never change: one
    // tabulation serves every evaluation.
    context.runOnce([&](VkCommandBuffer cmd) {
        GpuModel::recordUploadBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, tabulate.get());
        const VkDescriptorSet sets[2] = {model.descriptorSet(), e->output_.set};
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout, 0, 2, sets, 0, nullptr);
        for (int s = 0; s < model.surfaceCount(); ++s) {
            const PushConstants push =
                pushConstants(e->grid_, model.surface(s), s, e->firstParameters_[static_cast<size_t>(s)]);
            vkCmdPushConstants(cmd, pipelineLayout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
            vkCmdDispatch(cmd, groups(static_cast<size_t>(push.gridU + push.gridV)), 1, 1);
        }
    });
    return e;
}

void ComputeEvaluator::record(VkCommandBuffer cmd, std::span<const char> only) const {
    GpuModel::recordUploadBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
    const VkDescriptorSet sets[2] = {model_.descriptorSet(), output_.set};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout_.get(), 0, 2, sets, 0, nullptr);
    // One dispatch per surface, with the pipeline variant it needs; a workgroup per few grid rows.
    int bound = -1;
    for (int s = 0; s < model_.surfaceCount(); ++s) {
        if (!only.empty() && (size_t(s) >= only.size() || !only[size_t(s)])) continue;
        const int rule = needsDegenerateRule(model_.surface(s)) ? 1 : 0;
        if (rule != bound) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines_[rule].get());
        bound = rule;
        const PushConstants push = pushConstants(grid_, model_.surface(s), s, firstParameters_[static_cast<size_t>(s)]);
        vkCmdPushConstants(cmd, pipelineLayout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
        vkCmdDispatch(cmd, static_cast<uint32_t>((push.gridU + push.rowsPerGroup - 1) / push.rowsPerGroup), 1, 1);
    }
    // Then the seams: every copy, whichever surfaces were evaluated (a few thousand vertices).
    if (!grid_.seamCopies.empty()) {
        VkMemoryBarrier evaluated{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        evaluated.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
        evaluated.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1,
                             &evaluated, 0, nullptr, 0, nullptr);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, seamCopy_.get());
        const int count = static_cast<int>(grid_.seamCopies.size());
        vkCmdPushConstants(cmd, pipelineLayout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof count, &count);
        vkCmdDispatch(cmd, groups(grid_.seamCopies.size()), 1, 1);
    }
    VkMemoryBarrier after{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    after.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    after.dstAccessMask = VK_ACCESS_VERTEX_ATTRIBUTE_READ_BIT | VK_ACCESS_SHADER_READ_BIT |
                          VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                         VK_PIPELINE_STAGE_VERTEX_INPUT_BIT | VK_PIPELINE_STAGE_VERTEX_SHADER_BIT |
                             VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_HOST_BIT,
                         0, 1, &after, 0, nullptr, 0, nullptr);
}

void ComputeEvaluator::evaluate() {
    context_.runOnce([this](VkCommandBuffer cmd) { record(cmd); });
}

std::vector<gpu::GpuVertex> ComputeEvaluator::readVertices() const {
    std::vector<gpu::GpuVertex> out(static_cast<size_t>(vertexCount()));
    vertices_.download(0, std::as_writable_bytes(std::span(out)));
    return out;
}

}  // namespace mf
