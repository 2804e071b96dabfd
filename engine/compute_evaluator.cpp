#include "engine/compute_evaluator.h"

#include "engine/vk/check.h"

#include <cstdint>

#include "shaders/evaluate_grid_comp.h"

namespace mf {
namespace {

constexpr uint32_t kGroupSize = 64;  // local_size_x of evaluate_grid.comp
constexpr int kBindings = 4;         // surfaces, control points, knots, vertices

vk::UniqueShaderModule createShaderModule(VkDevice device, std::span<const uint32_t> code) {
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = code.size_bytes();
    info.pCode = code.data();
    VkShaderModule module = VK_NULL_HANDLE;
    vk::check(vkCreateShaderModule(device, &info, nullptr, &module), "vkCreateShaderModule");
    return vk::UniqueShaderModule(device, module);
}

}  // namespace

Result<std::unique_ptr<ComputeEvaluator>> ComputeEvaluator::create(Context& context) {
    std::unique_ptr<ComputeEvaluator> e(new ComputeEvaluator(context));
    const VkDevice device = context.device();

    VkDescriptorSetLayoutBinding bindings[kBindings];
    for (int b = 0; b < kBindings; ++b)
        bindings[b] = {static_cast<uint32_t>(b), VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT,
                       nullptr};
    VkDescriptorSetLayoutCreateInfo setInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    setInfo.bindingCount = kBindings;
    setInfo.pBindings = bindings;
    VkDescriptorSetLayout setLayout = VK_NULL_HANDLE;
    vk::check(vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &setLayout), "vkCreateDescriptorSetLayout");
    e->setLayout_ = vk::UniqueDescriptorSetLayout(device, setLayout);

    VkPipelineLayoutCreateInfo layoutInfo{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout;
    VkPipelineLayout pipelineLayout = VK_NULL_HANDLE;
    vk::check(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &pipelineLayout), "vkCreatePipelineLayout");
    e->pipelineLayout_ = vk::UniquePipelineLayout(device, pipelineLayout);

    const vk::UniqueShaderModule module = createShaderModule(device, evaluate_grid_comp);
    VkComputePipelineCreateInfo pipelineInfo{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    pipelineInfo.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
    pipelineInfo.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    pipelineInfo.stage.module = module.get();
    pipelineInfo.stage.pName = "main";
    pipelineInfo.layout = pipelineLayout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    vk::check(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &pipelineInfo, nullptr, &pipeline),
              "vkCreateComputePipelines");
    e->pipeline_ = vk::UniquePipeline(device, pipeline);

    const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kBindings};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = &poolSize;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    vk::check(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool), "vkCreateDescriptorPool");
    e->descriptorPool_ = vk::UniqueDescriptorPool(device, pool);
    VkDescriptorSetAllocateInfo allocate{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    allocate.descriptorPool = pool;
    allocate.descriptorSetCount = 1;
    allocate.pSetLayouts = &setLayout;
    vk::check(vkAllocateDescriptorSets(device, &allocate, &e->descriptorSet_), "vkAllocateDescriptorSets");
    return e;
}

Status ComputeEvaluator::setSurfaces(std::span<const Surface<double>> surfaces, int gridU, int gridV) {
    if (surfaces.empty()) return Error{"no surfaces to evaluate"};
    if (gridU < 2 || gridV < 2 || gridU > 4096 || gridV > 4096)
        return Error{"grid " + std::to_string(gridU) + " x " + std::to_string(gridV) + " is outside 2..4096 per side"};
    std::vector<gpu::GpuSurface> table;
    std::vector<glm::vec4> controls;
    std::vector<float> knots;
    int vertices = 0;
    for (size_t i = 0; i < surfaces.size(); ++i) {
        const Surface<double>& s = surfaces[i];
        if (Status v = validateSurface(s); !v) return Error{"surface " + std::to_string(i) + ": " + v.message()};
        if (s.degreeU > 3 || s.degreeV > 3)
            return Error{"surface " + std::to_string(i) + ": the GPU evaluators support degrees 1 to 3"};
        gpu::GpuSurface g{};
        g.degreeU = s.degreeU;
        g.degreeV = s.degreeV;
        g.rows = s.rows;
        g.cols = s.cols;
        g.controlOffset = static_cast<int>(controls.size());
        g.knotUOffset = static_cast<int>(knots.size());
        knots.insert(knots.end(), s.knotsU.begin(), s.knotsU.end());
        g.knotVOffset = static_cast<int>(knots.size());
        knots.insert(knots.end(), s.knotsV.begin(), s.knotsV.end());
        g.vertexOffset = vertices;
        g.gridU = gridU;
        g.gridV = gridV;
        for (const auto& p : s.controlPoints) controls.emplace_back(p);
        vertices += gridU * gridV;
        table.push_back(g);
    }
    constexpr VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    surfaceBuffer_ = Buffer(context_, table.size() * sizeof(gpu::GpuSurface), storage, MemoryUse::GpuOnly);
    controlBuffer_ = Buffer(context_, controls.size() * sizeof(glm::vec4), storage, MemoryUse::GpuOnly);
    knotBuffer_ = Buffer(context_, knots.size() * sizeof(float), storage, MemoryUse::GpuOnly);
    vertices_ = Buffer(context_, static_cast<VkDeviceSize>(vertices) * sizeof(gpu::GpuVertex),
                       storage | VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, MemoryUse::GpuOnly);
    surfaceBuffer_.upload(0, std::as_bytes(std::span(table)));
    controlBuffer_.upload(0, std::as_bytes(std::span(controls)));
    knotBuffer_.upload(0, std::as_bytes(std::span(knots)));
    surfaces_ = std::move(table);
    vertexCount_ = vertices;
    maxGridPoints_ = gridU * gridV;
    bindBuffers();
    return {};
}

void ComputeEvaluator::bindBuffers() {
    const Buffer* buffers[kBindings] = {&surfaceBuffer_, &controlBuffer_, &knotBuffer_, &vertices_};
    VkDescriptorBufferInfo infos[kBindings];
    VkWriteDescriptorSet writes[kBindings];
    for (int b = 0; b < kBindings; ++b) {
        infos[b] = {buffers[b]->get(), 0, VK_WHOLE_SIZE};
        writes[b] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[b].dstSet = descriptorSet_;
        writes[b].dstBinding = static_cast<uint32_t>(b);
        writes[b].descriptorCount = 1;
        writes[b].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        writes[b].pBufferInfo = &infos[b];
    }
    vkUpdateDescriptorSets(context_.device(), kBindings, writes, 0, nullptr);
}

Status ComputeEvaluator::updateControlPoints(int surface, int first, std::span<const Vec4<double>> points) {
    if (surface < 0 || surface >= surfaceCount())
        return Error{"surface " + std::to_string(surface) + " does not exist"};
    const gpu::GpuSurface& s = surfaces_[static_cast<size_t>(surface)];
    const long count = static_cast<long>(points.size());
    if (first < 0 || first + count > static_cast<long>(s.rows) * s.cols)
        return Error{"control points " + std::to_string(first) + " to " + std::to_string(first + count - 1) +
                     " are outside the " + std::to_string(s.rows) + " x " + std::to_string(s.cols) + " net"};
    std::vector<glm::vec4> values;
    for (size_t i = 0; i < points.size(); ++i) {
        const Vec4<double>& p = points[i];
        if (!(p.w > 0) || !std::isfinite(p.w) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return Error{"control point " + std::to_string(first + static_cast<long>(i)) +
                         " is not finite with a weight > 0"};
        values.emplace_back(p);
    }
    controlBuffer_.upload(static_cast<VkDeviceSize>(s.controlOffset + first) * sizeof(glm::vec4),
                          std::as_bytes(std::span(values)));
    return {};
}

void ComputeEvaluator::record(VkCommandBuffer cmd) const {
    // Uploads (host writes or transfers) before the shader reads them.
    VkMemoryBarrier before{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    before.srcAccessMask = VK_ACCESS_HOST_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    before.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_HOST_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &before, 0, nullptr, 0, nullptr);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout_.get(), 0, 1, &descriptorSet_, 0,
                            nullptr);
    const uint32_t groups = (static_cast<uint32_t>(maxGridPoints_) + kGroupSize - 1) / kGroupSize;
    vkCmdDispatch(cmd, groups, static_cast<uint32_t>(surfaces_.size()), 1);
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
    std::vector<gpu::GpuVertex> out(static_cast<size_t>(vertexCount_));
    vertices_.download(0, std::as_writable_bytes(std::span(out)));
    return out;
}

}  // namespace mf
