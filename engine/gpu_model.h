#pragma once
// The surfaces on the GPU: one table of surfaces, their homogeneous control points (as float)
// and knots, the patch table (one entry per non-empty knot span) and which patch evaluates the
// vertices on seams between surfaces (engine/patch_seams.h), in storage buffers that every GPU
// evaluator binds as descriptor set 0:
//   binding 0 GpuSurface[]   binding 1 vec4 control points[]   binding 2 float knots[]
//   binding 3 GpuPatch[]     binding 4 GpuPatchSeams[]
// An edit uploads only the changed range of control points, at once or recorded into the next
// frame's command buffer (staged), which keeps frames in flight reading the values they started with.

#include "core/nurbs/surface.h"
#include "engine/buffer.h"
#include "engine/gpu_types.h"

#include <memory>
#include <utility>
#include <span>
#include <vector>

namespace mf {

// One descriptor set of `layout` from a pool of its own, sized by `sizes`.
struct OwnedDescriptorSet {
    vk::UniqueDescriptorPool pool;
    VkDescriptorSet set = VK_NULL_HANDLE;
};

class GpuModel {
public:
    static constexpr uint32_t kBindings = 5;

    // Refuses invalid surfaces and degrees above 3, naming the surface.
    static Result<std::unique_ptr<GpuModel>> create(Context& context, std::span<const Surface<double>> surfaces);
    ~GpuModel();

    // Replaces control points [first, first + points.size()) (row-major) of one surface at once;
    // no submitted work may still read them. With morph targets in use, the edit reaches the
    // shaders at the next MorphBlender::record.
    Status updateControlPoints(int surface, int first, std::span<const Vec4<double>> points);
    // The same, written by the GPU where the next recordStagedUploads records it: frames submitted
    // before keep reading the old values, so an edit waits for nothing.
    Status stageControlPoints(int surface, int first, std::span<const Vec4<double>> points);
    bool hasStagedUploads() const { return !staged_.empty(); }
    // Records the staged control points' upload (vkCmdUpdateBuffer, outside a render pass) after
    // every earlier read of them, and before this command buffer's shader reads and writes at `stages`.
    void recordStagedUploads(VkCommandBuffer cmd, VkPipelineStageFlags stages);

    // Every surface's control points in surface order, row-major: as Cartesian (x, y, z, w), the
    // base that morphs blend from, and as homogeneous (w x, w y, w z, w), what shaders evaluate.
    int controlPointCount() const { return controlPointCount_; }
    const Buffer& baseControlPoints() const { return baseBuffer_; }
    const Buffer& controlPoints() const { return controlBuffer_; }

    int surfaceCount() const { return static_cast<int>(surfaces_.size()); }
    int patchCount() const { return static_cast<int>(patches_.size()); }
    const gpu::GpuSurface& surface(int index) const { return surfaces_[static_cast<size_t>(index)]; }
    const std::vector<gpu::GpuPatch>& patches() const { return patches_; }
    const std::vector<gpu::GpuPatchSeams>& seams() const { return seams_; }
    // The surfaces as created (edits since then reach only the GPU buffers): what seams and
    // compute grids are planned from.
    const std::vector<Surface<double>>& createdSurfaces() const { return created_; }

    VkDescriptorSetLayout setLayout() const { return setLayout_.get(); }
    VkDescriptorSet descriptorSet() const { return descriptors_.set; }
    // A barrier making uploads visible to shader reads at `stages`; record before using the model.
    static void recordUploadBarrier(VkCommandBuffer cmd, VkPipelineStageFlags stages);

private:
    explicit GpuModel(Context& context) : context_(context) {}
    // Checks the points and writes them into controls_ and base_; returns their first index there.
    Result<int> write(int surface, int first, std::span<const Vec4<double>> points);

    Context& context_;
    std::vector<glm::vec4> controls_, base_;  // what the buffers below hold, once uploads are done
    std::vector<std::pair<int, int>> staged_;  // [begin, end) of control points to upload, one per surface
    std::vector<gpu::GpuSurface> surfaces_;
    std::vector<gpu::GpuPatch> patches_;
    std::vector<gpu::GpuPatchSeams> seams_;
    std::vector<Surface<double>> created_;
    Buffer surfaceBuffer_, baseBuffer_, controlBuffer_, knotBuffer_, patchBuffer_, seamBuffer_;
    int controlPointCount_ = 0;
    vk::UniqueDescriptorSetLayout setLayout_;
    OwnedDescriptorSet descriptors_;
};

// Shared by the evaluators: a shader module from embedded SPIR-V, and a descriptor-set layout of
// `count` storage buffers at bindings 0..count-1 visible to `stages`.
vk::UniqueShaderModule createShaderModule(VkDevice device, std::span<const uint32_t> code);

// A pipeline layout of these descriptor set layouts and push-constant ranges.
vk::UniquePipelineLayout createPipelineLayout(VkDevice device, std::span<const VkDescriptorSetLayout> sets,
                                              std::span<const VkPushConstantRange> pushConstants = {});
vk::UniqueDescriptorSetLayout createStorageSetLayout(VkDevice device, uint32_t count, VkShaderStageFlags stages);
// Points binding b of `set` at buffers[b], b = 0..count-1.
void writeStorageSet(VkDevice device, VkDescriptorSet set, std::span<const Buffer* const> buffers);
// The specialisation of shaders/surface_eval.glsl's kApplyDegenerateRule (constant 0): pipelines
// come in two variants, and only surfaces flagged kSurfaceMayDegenerate use the slower one.
struct DegenerateRuleConstant {
    explicit DegenerateRuleConstant(bool apply) : value(apply ? VK_TRUE : VK_FALSE) {}
    DegenerateRuleConstant(const DegenerateRuleConstant&) = delete;  // info points into this
    VkBool32 value;
    VkSpecializationMapEntry entry{0, 0, sizeof(VkBool32)};
    VkSpecializationInfo info{1, &entry, sizeof(VkBool32), &value};
};
inline bool needsDegenerateRule(const gpu::GpuSurface& s) {
    return (s.flags & gpu::kSurfaceMayDegenerate) != 0;
}

// One descriptor set of `layout` from a pool of its own, sized by `sizes`.
OwnedDescriptorSet allocateDescriptorSet(VkDevice device, VkDescriptorSetLayout layout,
                                         std::span<const VkDescriptorPoolSize> sizes);

}  // namespace mf
