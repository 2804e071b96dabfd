#pragma once
// The GPU compute evaluator: the surfaces' homogeneous control points and knots live in storage
// buffers; one dispatch evaluates every surface on its parameter grid into a vertex buffer of
// positions and unit normals (shaders/evaluate_grid.comp), which an indexed draw can render.
// Edits upload only the changed range of control points.

#include "core/nurbs/surface.h"
#include "engine/buffer.h"
#include "engine/gpu_types.h"

#include <memory>
#include <span>
#include <vector>

namespace mf {

class ComputeEvaluator {
public:
    static Result<std::unique_ptr<ComputeEvaluator>> create(Context& context);

    // Uploads the surfaces (as float) and sizes the output for each on a gridU x gridV grid,
    // uniform over its parameter domain. Surfaces of degree above 3 are refused.
    Status setSurfaces(std::span<const Surface<double>> surfaces, int gridU, int gridV);
    // Replaces control points [first, first + points.size()) (row-major) of one surface, uploading
    // only that range.
    Status updateControlPoints(int surface, int first, std::span<const Vec4<double>> points);

    // Records the dispatch and a barrier that makes the vertices visible to vertex input,
    // storage reads and transfers.
    void record(VkCommandBuffer cmd) const;
    // Records, submits and waits.
    void evaluate();

    const Buffer& vertices() const { return vertices_; }
    std::vector<gpu::GpuVertex> readVertices() const;
    int vertexOffset(int surface) const { return surfaces_[static_cast<size_t>(surface)].vertexOffset; }
    int vertexCount() const { return vertexCount_; }
    int surfaceCount() const { return static_cast<int>(surfaces_.size()); }

private:
    explicit ComputeEvaluator(Context& context) : context_(context) {}
    void bindBuffers();

    Context& context_;
    vk::UniqueDescriptorSetLayout setLayout_;
    vk::UniquePipelineLayout pipelineLayout_;
    vk::UniquePipeline pipeline_;
    vk::UniqueDescriptorPool descriptorPool_;
    VkDescriptorSet descriptorSet_ = VK_NULL_HANDLE;
    std::vector<gpu::GpuSurface> surfaces_;
    Buffer surfaceBuffer_, controlBuffer_, knotBuffer_, vertices_;
    int vertexCount_ = 0;
    int maxGridPoints_ = 0;
};

}  // namespace mf
