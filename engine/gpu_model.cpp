#include "engine/gpu_model.h"

#include "engine/patch_seams.h"
#include "engine/vk/check.h"

#include <algorithm>

namespace mf {

vk::UniquePipelineLayout createPipelineLayout(VkDevice device, std::span<const VkDescriptorSetLayout> sets,
                                              std::span<const VkPushConstantRange> pushConstants) {
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = static_cast<uint32_t>(sets.size());
    info.pSetLayouts = sets.data();
    info.pushConstantRangeCount = static_cast<uint32_t>(pushConstants.size());
    info.pPushConstantRanges = pushConstants.data();
    VkPipelineLayout layout = VK_NULL_HANDLE;
    vk::check(vkCreatePipelineLayout(device, &info, nullptr, &layout), "vkCreatePipelineLayout");
    return vk::UniquePipelineLayout(device, layout);
}

vk::UniqueShaderModule createShaderModule(VkDevice device, std::span<const uint32_t> code) {
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = code.size_bytes();
    info.pCode = code.data();
    VkShaderModule module = VK_NULL_HANDLE;
    vk::check(vkCreateShaderModule(device, &info, nullptr, &module), "vkCreateShaderModule");
    return vk::UniqueShaderModule(device, module);
}

vk::UniqueDescriptorSetLayout createStorageSetLayout(VkDevice device, uint32_t count, VkShaderStageFlags stages) {
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (uint32_t b = 0; b < count; ++b) bindings.push_back({b, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, stages, nullptr});
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = count;
    info.pBindings = bindings.data();
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    vk::check(vkCreateDescriptorSetLayout(device, &info, nullptr, &layout), "vkCreateDescriptorSetLayout");
    return vk::UniqueDescriptorSetLayout(device, layout);
}

void writeStorageSet(VkDevice device, VkDescriptorSet set, std::span<const Buffer* const> buffers) {
    std::vector<VkDescriptorBufferInfo> infos(buffers.size());
    std::vector<VkWriteDescriptorSet> writes(buffers.size());
    for (size_t b = 0; b < buffers.size(); ++b) {
        infos[b] = {buffers[b]->get(), 0, VK_WHOLE_SIZE};
        writes[b] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        writes[b].dstSet = set;
        writes[b].dstBinding = static_cast<uint32_t>(b);
        writes[b].descriptorCount = 1;
        writes[b].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        writes[b].pBufferInfo = &infos[b];
    }
    vkUpdateDescriptorSets(device, static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);
}

OwnedDescriptorSet allocateDescriptorSet(VkDevice device, VkDescriptorSetLayout layout,
                                         std::span<const VkDescriptorPoolSize> sizes) {
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = 1;
    poolInfo.poolSizeCount = static_cast<uint32_t>(sizes.size());
    poolInfo.pPoolSizes = sizes.data();
    VkDescriptorPool pool = VK_NULL_HANDLE;
    vk::check(vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool), "vkCreateDescriptorPool");
    OwnedDescriptorSet owned{vk::UniqueDescriptorPool(device, pool)};
    VkDescriptorSetAllocateInfo allocate{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    allocate.descriptorPool = pool;
    allocate.descriptorSetCount = 1;
    allocate.pSetLayouts = &layout;
    vk::check(vkAllocateDescriptorSets(device, &allocate, &owned.set), "vkAllocateDescriptorSets");
    return owned;
}

namespace {

// Whether two neighbouring control points (along u or v) coincide: collapsed edges and corners.
bool mayDegenerate(const Surface<double>& s) {
    for (int i = 0; i < s.rows; ++i)
        for (int j = 0; j < s.cols; ++j) {
            const Vec3<double> p = cartesian(s.at(i, j));
            if (i + 1 < s.rows && p == cartesian(s.at(i + 1, j))) return true;
            if (j + 1 < s.cols && p == cartesian(s.at(i, j + 1))) return true;
        }
    return false;
}

}  // namespace

Result<std::unique_ptr<GpuModel>> GpuModel::create(Context& context, std::span<const Surface<double>> surfaces) {
    if (surfaces.empty()) return Error{"no surfaces to put on the GPU"};
    std::unique_ptr<GpuModel> m(new GpuModel(context));
    std::vector<glm::vec4>& controls = m->controls_;
    std::vector<glm::vec4>& base = m->base_;
    std::vector<double> knots;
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
        for (const auto& p : s.controlPoints) {
            controls.emplace_back(p);
            base.emplace_back(glm::vec3(cartesian(p)), float(p.w));
        }
        g.flags = mayDegenerate(s) ? gpu::kSurfaceMayDegenerate : 0;
        g.diagonal = static_cast<float>(controlNetDiagonal(s));
        g.firstPatch = static_cast<int>(m->patches_.size());
        for (int su = s.degreeU; su < s.rows; ++su) {
            if (!(s.knotsU[static_cast<size_t>(su)] < s.knotsU[static_cast<size_t>(su + 1)])) continue;
            ++g.patchesU;
            g.patchesV = 0;
            for (int sv = s.degreeV; sv < s.cols; ++sv) {
                if (!(s.knotsV[static_cast<size_t>(sv)] < s.knotsV[static_cast<size_t>(sv + 1)])) continue;
                ++g.patchesV;
                m->patches_.push_back({static_cast<int>(i), su, sv, 0});
            }
        }
        m->surfaces_.push_back(g);
    }
    constexpr VkBufferUsageFlags storage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    m->surfaceBuffer_ = Buffer(context, m->surfaces_.size() * sizeof(gpu::GpuSurface), storage, MemoryUse::GpuOnly);
    m->controlPointCount_ = static_cast<int>(controls.size());
    m->baseBuffer_ = Buffer(context, base.size() * sizeof(glm::vec4), storage, MemoryUse::GpuOnly);
    m->controlBuffer_ = Buffer(context, controls.size() * sizeof(glm::vec4), storage, MemoryUse::GpuOnly);
    m->baseBuffer_.upload(0, std::as_bytes(std::span(base)));
    const std::vector<float> knotValues(knots.begin(), knots.end());
    m->knotBuffer_ = Buffer(context, knotValues.size() * sizeof(float), storage, MemoryUse::GpuOnly);
    m->patchBuffer_ = Buffer(context, m->patches_.size() * sizeof(gpu::GpuPatch), storage, MemoryUse::GpuOnly);
    m->surfaceBuffer_.upload(0, std::as_bytes(std::span(m->surfaces_)));
    m->controlBuffer_.upload(0, std::as_bytes(std::span(controls)));
    m->knotBuffer_.upload(0, std::as_bytes(std::span(knotValues)));
    m->patchBuffer_.upload(0, std::as_bytes(std::span(m->patches_)));
    m->created_.assign(surfaces.begin(), surfaces.end());
    m->seams_ = findPatchSeams(surfaces, m->patches_);
    m->seamBuffer_ = Buffer(context, m->seams_.size() * sizeof(gpu::GpuPatchSeams), storage, MemoryUse::GpuOnly);
    m->seamBuffer_.upload(0, std::as_bytes(std::span(m->seams_)));

    const VkDevice device = context.device();
    m->setLayout_ = createStorageSetLayout(device, kBindings,
                                           VK_SHADER_STAGE_COMPUTE_BIT | VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT |
                                               VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT);
    const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kBindings};
    m->descriptors_ = allocateDescriptorSet(device, m->setLayout_.get(), std::span(&poolSize, 1));
    const Buffer* buffers[kBindings] = {&m->surfaceBuffer_, &m->controlBuffer_, &m->knotBuffer_, &m->patchBuffer_,
                                        &m->seamBuffer_};
    writeStorageSet(device, m->descriptors_.set, buffers);
    return m;
}

GpuModel::~GpuModel() = default;

Result<int> GpuModel::write(int surface, int first, std::span<const Vec4<double>> points) {
    if (surface < 0 || surface >= surfaceCount())
        return Error{"surface " + std::to_string(surface) + " does not exist"};
    const gpu::GpuSurface& s = surfaces_[static_cast<size_t>(surface)];
    const long count = static_cast<long>(points.size());
    if (first < 0 || first + count > static_cast<long>(s.rows) * s.cols)
        return Error{"control points " + std::to_string(first) + " to " + std::to_string(first + count - 1) +
                     " are outside the " + std::to_string(s.rows) + " x " + std::to_string(s.cols) + " net"};
    for (size_t i = 0; i < points.size(); ++i) {
        const Vec4<double>& p = points[i];
        if (!(p.w > 0) || !std::isfinite(p.w) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return Error{"control point " + std::to_string(first + static_cast<long>(i)) +
                         " is not finite with a weight > 0"};
    }
    const int begin = s.controlOffset + first;
    for (size_t i = 0; i < points.size(); ++i) {
        const Vec4<double>& p = points[i];
        controls_[begin + i] = glm::vec4(p);
        base_[begin + i] = glm::vec4(glm::vec3(cartesian(p)), float(p.w));
    }
    return begin;
}

Status GpuModel::updateControlPoints(int surface, int first, std::span<const Vec4<double>> points) {
    const Result<int> begin = write(surface, first, points);
    if (!begin) return begin.error();
    const auto range = [&](const std::vector<glm::vec4>& v) {
        return std::as_bytes(std::span(v).subspan(static_cast<size_t>(*begin), points.size()));
    };
    const VkDeviceSize offset = static_cast<VkDeviceSize>(*begin) * sizeof(glm::vec4);
    controlBuffer_.upload(offset, range(controls_));
    baseBuffer_.upload(offset, range(base_));
    return {};
}

Status GpuModel::stageControlPoints(int surface, int first, std::span<const Vec4<double>> points) {
    const Result<int> begin = write(surface, first, points);
    if (!begin) return begin.error();
    if (points.empty()) return {};
    // One range per surface, grown to cover every staged edit: uploads never overlap.
    const int end = *begin + static_cast<int>(points.size());
    const gpu::GpuSurface& s = surfaces_[static_cast<size_t>(surface)];
    for (auto& [b, e] : staged_)
        if (b >= s.controlOffset && b < s.controlOffset + s.rows * s.cols) {
            b = std::min(b, *begin);
            e = std::max(e, end);
            return {};
        }
    staged_.push_back({*begin, end});
    return {};
}

void GpuModel::recordStagedUploads(VkCommandBuffer cmd, VkPipelineStageFlags stages) {
    if (staged_.empty()) return;
    // Earlier frames' reads (the blend and the evaluators) before these writes: an execution dependency.
    vkCmdPipelineBarrier(cmd,
                         VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TESSELLATION_CONTROL_SHADER_BIT |
                             VK_PIPELINE_STAGE_TESSELLATION_EVALUATION_SHADER_BIT,
                         VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0, nullptr, 0, nullptr);
    constexpr size_t kMaxUpdate = 65536 / sizeof(glm::vec4);  // vkCmdUpdateBuffer's limit, in points
    for (const auto& [begin, end] : staged_)
        for (int first = begin; first < end; first += static_cast<int>(kMaxUpdate)) {
            const size_t count = std::min(kMaxUpdate, static_cast<size_t>(end - first));
            const VkDeviceSize offset = static_cast<VkDeviceSize>(first) * sizeof(glm::vec4);
            vkCmdUpdateBuffer(cmd, controlBuffer_.get(), offset, count * sizeof(glm::vec4), &controls_[first]);
            vkCmdUpdateBuffer(cmd, baseBuffer_.get(), offset, count * sizeof(glm::vec4), &base_[first]);
        }
    staged_.clear();
    // Then the shaders' reads, and a morph blend's writes of the control points.
    VkMemoryBarrier uploaded{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    uploaded.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    uploaded.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, stages, 0, 1, &uploaded, 0, nullptr, 0, nullptr);
}

void GpuModel::recordUploadBarrier(VkCommandBuffer cmd, VkPipelineStageFlags stages) {
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_HOST_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_HOST_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT, stages, 0, 1, &barrier, 0,
                         nullptr, 0, nullptr);
}

}  // namespace mf
