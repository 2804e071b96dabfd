#include "engine/headless_render.h"

#include "engine/mesh_renderer.h"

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
    std::unique_ptr<ComputeEvaluator> evaluator;
    std::unique_ptr<MeshRenderer> mesh;
    if (request.computePath) {
        auto e = ComputeEvaluator::create(context, **model, request.computeGrid);
        if (!e) return e.error();
        evaluator = std::move(*e);
        auto m = MeshRenderer::create(context, *evaluator, (*target)->renderPass(), (*target)->samples());
        if (!m) return m.error();
        mesh = std::move(*m);
        mesh->update(frame);
    }
    std::unique_ptr<LineRenderer> lines;
    if (!request.lines.empty() || !request.points.empty()) {
        auto created = LineRenderer::create(context, (*target)->renderPass(), (*target)->samples());
        if (!created) return created.error();
        lines = std::move(*created);
        lines->update(0, request.lines, request.points);
    }
    context.runOnce([&](VkCommandBuffer cmd) {
        GpuModel::recordUploadBarrier(cmd, VK_PIPELINE_STAGE_TESSELLATION_CONTROL_SHADER_BIT |
                                               VK_PIPELINE_STAGE_TESSELLATION_EVALUATION_SHADER_BIT);
        if (evaluator) evaluator->record(cmd);
        (*target)->begin(cmd, request.background);
        if (request.drawSurfaces && mesh)
            mesh->record(cmd);
        else if (request.drawSurfaces)
            (*renderer)->record(cmd);
        if (lines) lines->record(cmd, 0, frame.camera.viewProjection(), request.lineStyle);
        (*target)->endAndCopy(cmd);
    });
    return RenderedImage{request.width, request.height, (*target)->pixels()};
}

}  // namespace mf
