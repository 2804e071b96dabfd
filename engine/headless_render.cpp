#include "engine/headless_render.h"

namespace mf {

void controlBox(std::span<const Surface<double>> surfaces, glm::vec3& lo, glm::vec3& hi) {
    lo = glm::vec3(std::numeric_limits<float>::max());
    hi = -lo;
    for (const auto& s : surfaces)
        for (const auto& p : s.controlPoints) {
            const glm::vec3 c(cartesian(p));
            lo = glm::min(lo, c);
            hi = glm::max(hi, c);
        }
}

Result<RenderedImage> renderHeadless(Context& context, std::span<const Surface<double>> surfaces,
                                     const RenderRequest& request) {
    auto model = GpuModel::create(context, surfaces);
    if (!model) return model.error();
    auto target = OffscreenTarget::create(context, request.width, request.height, request.samples);
    if (!target) return target.error();
    auto renderer = SurfaceRenderer::create(context, **model, (*target)->renderPass(), (*target)->samples());
    if (!renderer) return renderer.error();

    glm::vec3 lo, hi;
    controlBox(surfaces, lo, hi);
    FrameSettings frame;
    frame.camera = frameBox(lo, hi, request.view, float(request.width) / float(request.height));
    frame.viewport = (*target)->extent();
    frame.tessellation = request.tessellation;
    frame.lighting = request.lighting;
    frame.wireframePixels = request.wireframePixels;
    (*renderer)->update(frame);
    context.runOnce([&](VkCommandBuffer cmd) {
        GpuModel::recordUploadBarrier(cmd, VK_PIPELINE_STAGE_TESSELLATION_CONTROL_SHADER_BIT |
                                               VK_PIPELINE_STAGE_TESSELLATION_EVALUATION_SHADER_BIT);
        (*target)->begin(cmd, request.background);
        (*renderer)->record(cmd);
        (*target)->endAndCopy(cmd);
    });
    return RenderedImage{request.width, request.height, (*target)->pixels()};
}

}  // namespace mf
