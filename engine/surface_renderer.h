#pragma once
// Draws a GpuModel's surfaces with the tessellation pipeline: one patch per knot span
// (shaders/surface.vert, .tesc, .tese, .frag), fixed or adaptive (screen-space edge length)
// levels, Blinn-Phong lighting, optional wireframe in the fragment shader. Draws are split so that
// none produces more than 65,535 evaluation-shader vertices, beyond which lavapipe renders wrongly
// and far slower. With capture on, the evaluation stage also appends its vertices to a buffer,
// for parity and seam tests.

#include "engine/camera.h"
#include "engine/frame_uniforms.h"
#include "engine/gpu_model.h"

#include <glm/vec3.hpp>

#include <vector>

namespace mf {

class SurfaceRenderer {
public:
    static Result<std::unique_ptr<SurfaceRenderer>> create(Context& context, const GpuModel& model,
                                                           VkRenderPass renderPass, VkSampleCountFlagBits samples,
                                                           bool capture = false, int frameSlots = 1);

    // Writes the uniforms of frame slot `slot` (one per frame in flight); call outside the render
    // pass, before record(), with the GPU no longer using that slot's previous frame.
    void update(const FrameSettings& settings, int slot = 0);
    // Records the draws inside the render pass, reading slot `slot`'s uniforms.
    void record(VkCommandBuffer cmd, int slot = 0) const;

    // Vertices captured by the last frame (capture on), in the order the GPU wrote them.
    std::vector<gpu::GpuCapturedVertex> capturedRecords() const;
    // The same at a fixed level L, in order: (L+1)^2 per patch, (i, j) at index i (L+1) + j.
    std::vector<gpu::GpuVertex> capturedVertices() const;
    int patchesPerDraw() const { return patchesPerDraw_; }

private:
    SurfaceRenderer(Context& context, const GpuModel& model) : context_(context), model_(model) {}

    Context& context_;
    const GpuModel& model_;
    bool capture_ = false;
    int patchesPerDraw_ = 1;
    int captureLevel_ = 0;
    std::unique_ptr<FrameUniforms> frames_;
    Buffer captureBuffer_;
    vk::UniquePipelineLayout pipelineLayout_;
    vk::UniquePipeline pipelines_[2];  // without and with the degenerate-normal rule
};

}  // namespace mf
