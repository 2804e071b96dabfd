#include "engine/compute_evaluator.h"

#include "core/nurbs/basis.h"
#include "engine/vk/check.h"

#include <algorithm>
#include <cstdint>

#include "shaders/evaluate_grid_comp.h"
#include "shaders/seam_copy_comp.h"
#include "shaders/tabulate_columns_comp.h"

namespace mf {
namespace {

constexpr uint32_t kGroup = 64;  // local_size_x of tabulate_columns.comp and seam_copy.comp
constexpr uint32_t kOutputBindings = 6;
// Grid points per evaluation workgroup at most: enough to hide lavapipe's cost per workgroup and
// to share each column run's bases over many rows; a surface of the editing grids (up to 129 x
// 129) takes one or two.
constexpr int kPointsPerBlock = 16384;

struct TabulationConstants {  // shaders/tabulate_columns.comp's
    int surface;
    int gridU, gridV;
    int firstU;
};

// The evaluation shader's variant for a surface (specialisation constants 0 and 1): with or
// without the degenerate-normal rule, point by point or through shared memory.
int variantOf(const gpu::GpuSurface& s) {
    const bool shared =
        s.degreeU == gpu::kSharedPathDegree && s.degreeV == gpu::kSharedPathDegree && s.cols <= gpu::kSharedRowCurves;
    return (needsDegenerateRule(s) ? 1 : 0) + (shared ? 0 : 2);
}

struct VariantConstants {
    explicit VariantConstants(int variant) : values{(variant & 1) != 0, (variant & 2) != 0} {}
    VariantConstants(const VariantConstants&) = delete;  // info points into this
    VkBool32 values[2];
    VkSpecializationMapEntry entries[2] = {{0, 0, sizeof(VkBool32)}, {1, sizeof(VkBool32), sizeof(VkBool32)}};
    VkSpecializationInfo info{2, entries, sizeof values, values};
};

uint32_t groups(size_t count) {
    return static_cast<uint32_t>((count + kGroup - 1) / kGroup);
}

}  // namespace

std::vector<gpu::GpuColumnRun> columnRuns(const Surface<double>& surface, std::span<const double> v) {
    const std::vector<float> knots(surface.knotsV.begin(), surface.knotsV.end());
    std::vector<gpu::GpuColumnRun> runs;
    for (int j = 0, previousSpan = -1; j < static_cast<int>(v.size()); ++j) {
        const int span = findSpan<float>(knots, surface.degreeV, static_cast<float>(v[static_cast<size_t>(j)]));
        if (span == previousSpan && runs.back().columns < gpu::kRunColumns)
            ++runs.back().columns;
        else
            runs.push_back({j, 1});
        previousSpan = span;
    }
    return runs;
}

// Each surface's grid rows in blocks of about kPointsPerBlock points, in the order of their
// shader variants, so that each variant takes one dispatch over its blocks.
ComputeEvaluator::Plan ComputeEvaluator::planBlocks(std::span<const int> firstParameters) {
    Plan plan;
    surfaceBlocks_.clear();
    for (int variant = 0; variant < kVariants; ++variant)
        for (int s = 0; s < model_.surfaceCount(); ++s) {
            if (variantOf(model_.surface(s)) != variant) continue;
            const SurfaceGrid& g = grid_.surfaces[static_cast<size_t>(s)];
            const int gridU = static_cast<int>(g.u.size()), gridV = static_cast<int>(g.v.size());
            const int first = firstParameters[static_cast<size_t>(s)];
            const int rows = std::clamp(kPointsPerBlock / gridV, 1, gridU);
            const std::vector<gpu::GpuColumnRun> runs =
                columnRuns(model_.createdSurfaces()[static_cast<size_t>(s)], g.v);
            const int firstRun = static_cast<int>(plan.columnRuns.size());
            plan.columnRuns.insert(plan.columnRuns.end(), runs.begin(), runs.end());
            surfaceBlocks_.push_back({s, static_cast<int>(plan.blocks.size()), 0, variant});
            for (int row = 0; row < gridU; row += rows)
                plan.blocks.push_back({s, row, std::min(rows, gridU - row), gridV, g.firstVertex, first, first + gridU,
                                       firstRun, static_cast<int>(runs.size())});
            surfaceBlocks_.back().blocks = static_cast<int>(plan.blocks.size()) - surfaceBlocks_.back().firstBlock;
        }
    return plan;
}

Result<std::unique_ptr<ComputeEvaluator>> ComputeEvaluator::create(Context& context, const GpuModel& model, int grid) {
    if (grid < 2 || grid > 1024) return Error{"grid " + std::to_string(grid) + " is outside 2..1024"};
    std::unique_ptr<ComputeEvaluator> e(new ComputeEvaluator(context, model));
    const VkDevice device = context.device();
    e->outputLayout_ = createStorageSetLayout(device, kOutputBindings, VK_SHADER_STAGE_COMPUTE_BIT);
    const VkDescriptorSetLayout layouts[2] = {model.setLayout(), e->outputLayout_.get()};
    const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(TabulationConstants)};
    e->pipelineLayout_ = createPipelineLayout(device, layouts, std::span(&push, 1));

    auto pipeline = [&](std::span<const uint32_t> code, int variant) {
        const vk::UniqueShaderModule module = createShaderModule(device, code);
        const VariantConstants constant(variant);
        VkComputePipelineCreateInfo pipelineInfo{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
        pipelineInfo.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
        pipelineInfo.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
        pipelineInfo.stage.module = module.get();
        pipelineInfo.stage.pName = "main";
        pipelineInfo.stage.pSpecializationInfo = &constant.info;
        pipelineInfo.layout = e->pipelineLayout_.get();
        VkPipeline created = VK_NULL_HANDLE;
        vk::check(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &pipelineInfo, nullptr, &created),
                  "vkCreateComputePipelines");
        return vk::UniquePipeline(device, created);
    };
    // Only the variants this model's surfaces need: each costs lavapipe a quarter to half a second.
    for (int s = 0; s < model.surfaceCount(); ++s) {
        const int variant = variantOf(model.surface(s));
        if (!e->pipelines_[variant]) e->pipelines_[variant] = pipeline(evaluate_grid_comp, variant);
    }
    e->seamCopy_ = pipeline(seam_copy_comp, 0);
    e->tabulate_ = pipeline(tabulate_columns_comp, 0);
    if (auto planned = e->setGrid(grid); !planned) return planned.error();
    return e;
}

Result<std::unique_ptr<ComputeEvaluator::GridBuffers>> ComputeEvaluator::setGrid(int grid) {
    if (grid < 2 || grid > 1024) return Error{"grid " + std::to_string(grid) + " is outside 2..1024"};
    grid_ = planComputeGrid(model_.createdSurfaces(), model_.patches(), model_.seams(), grid);
    std::vector<float> parameters;
    firstParameters_.clear();
    for (const SurfaceGrid& g : grid_.surfaces) {
        firstParameters_.push_back(static_cast<int>(parameters.size()));
        parameters.insert(parameters.end(), g.u.begin(), g.u.end());
        parameters.insert(parameters.end(), g.v.begin(), g.v.end());
    }
    const Plan plan = planBlocks(firstParameters_);
    const auto& copies = grid_.seamCopies;
    static_assert(sizeof(copies[0]) == 2 * sizeof(int));  // seam_copy.comp's ivec2
    constexpr VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    auto b = std::make_unique<GridBuffers>();
    b->vertices = Buffer(context_, static_cast<VkDeviceSize>(vertexCount()) * sizeof(gpu::GpuVertex),
                         storage | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, MemoryUse::GpuOnly);
    // Row and column bases, indexed like the parameter table.
    b->columns = Buffer(context_, parameters.size() * sizeof(gpu::GpuBasisColumn), storage, MemoryUse::GpuOnly);
    b->parameters = Buffer(context_, parameters.size() * sizeof(float), storage, MemoryUse::GpuOnly);
    b->parameters.upload(0, std::as_bytes(std::span(parameters)));
    b->copies = Buffer(context_, std::max<size_t>(copies.size(), 1) * sizeof(copies[0]), storage, MemoryUse::GpuOnly);
    if (!copies.empty()) b->copies.upload(0, std::as_bytes(std::span(copies)));
    b->blockTable = Buffer(context_, plan.blocks.size() * sizeof(gpu::GpuGridBlock), storage, MemoryUse::GpuOnly);
    b->blockTable.upload(0, std::as_bytes(std::span(plan.blocks)));
    b->runTable = Buffer(context_, plan.columnRuns.size() * sizeof(gpu::GpuColumnRun), storage, MemoryUse::GpuOnly);
    b->runTable.upload(0, std::as_bytes(std::span(plan.columnRuns)));

    const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kOutputBindings};
    b->output = allocateDescriptorSet(context_.device(), outputLayout_.get(), std::span(&poolSize, 1));
    const Buffer* output[kOutputBindings] = {&b->vertices,   &b->columns,    &b->parameters,
                                             &b->copies,     &b->blockTable, &b->runTable};
    writeStorageSet(context_.device(), b->output.set, output);
    tabulated_ = false;
    std::swap(b, buffers_);
    return b;
}

// The grid rows' and columns' bases depend on the knots and the grid only, which never change:
// one tabulation serves every evaluation of a grid.
void ComputeEvaluator::recordTabulation(VkCommandBuffer cmd) const {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, tabulate_.get());
    for (int s = 0; s < model_.surfaceCount(); ++s) {
        const SurfaceGrid& g = grid_.surfaces[static_cast<size_t>(s)];
        const TabulationConstants push{s, static_cast<int>(g.u.size()), static_cast<int>(g.v.size()),
                                       firstParameters_[static_cast<size_t>(s)]};
        vkCmdPushConstants(cmd, pipelineLayout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
        vkCmdDispatch(cmd, groups(g.u.size() + g.v.size()), 1, 1);
    }
    VkMemoryBarrier tabulated{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    tabulated.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
    tabulated.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1,
                         &tabulated, 0, nullptr, 0, nullptr);
    tabulated_ = true;
}

void ComputeEvaluator::record(VkCommandBuffer cmd, std::span<const char> only) const {
    GpuModel::recordUploadBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
    const VkDescriptorSet sets[2] = {model_.descriptorSet(), buffers_->output.set};
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout_.get(), 0, 2, sets, 0, nullptr);
    if (!tabulated_) recordTabulation(cmd);
    // One dispatch per run of consecutive blocks to evaluate that share a shader variant: one per
    // variant when every surface is evaluated.
    auto evaluated = [&](const SurfaceBlocks& run) {
        return only.empty() || (size_t(run.surface) < only.size() && only[size_t(run.surface)]);
    };
    int bound = -1;
    for (size_t k = 0; k < surfaceBlocks_.size();) {
        if (!evaluated(surfaceBlocks_[k])) {
            ++k;
            continue;
        }
        size_t end = k + 1;
        while (end < surfaceBlocks_.size() && evaluated(surfaceBlocks_[end]) &&
               surfaceBlocks_[end].variant == surfaceBlocks_[k].variant)
            ++end;
        const int variant = surfaceBlocks_[k].variant;
        if (variant != bound) vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelines_[variant].get());
        bound = variant;
        const int firstBlock = surfaceBlocks_[k].firstBlock;
        vkCmdPushConstants(cmd, pipelineLayout_.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof firstBlock, &firstBlock);
        const SurfaceBlocks& last = surfaceBlocks_[end - 1];
        vkCmdDispatch(cmd, static_cast<uint32_t>(last.firstBlock + last.blocks - firstBlock), 1, 1);
        k = end;
    }
    // Then the seams: every copy, whichever surfaces were evaluated (a few thousand vertices).
    if (!grid_.seamCopies.empty()) {
        VkMemoryBarrier written{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
        written.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
        written.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
        vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1,
                             &written, 0, nullptr, 0, nullptr);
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
    buffers_->vertices.download(0, std::as_writable_bytes(std::span(out)));
    return out;
}

}  // namespace mf
