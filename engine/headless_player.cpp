#include "engine/headless_player.h"

namespace mf {

Result<std::unique_ptr<HeadlessPlayer>> HeadlessPlayer::create(Context& context,
                                                               std::span<const Surface<double>> surfaces,
                                                               std::span<const DeltaNet> deltas,
                                                               const PlayerSettings& settings) {
    std::unique_ptr<HeadlessPlayer> p(new HeadlessPlayer(context, settings));
    auto model = GpuModel::create(context, surfaces);
    if (!model) return model.error();
    p->model_ = std::move(*model);
    if (!deltas.empty()) {
        auto blender = MorphBlender::create(context, *p->model_, deltas);
        if (!blender) return blender.error();
        p->blender_ = std::move(*blender);
    }
    auto target = OffscreenTarget::create(context, settings.width, settings.height, settings.samples);
    if (!target) return target.error();
    p->target_ = std::move(*target);
    auto renderer = SurfaceRenderer::create(context, *p->model_, p->target_->renderPass(), p->target_->samples());
    if (!renderer) return renderer.error();
    p->renderer_ = std::move(*renderer);

    glm::vec3 lo, hi;
    controlBox(surfaces, lo, hi);
    FrameSettings frame;
    frame.camera = frameBox(lo, hi, settings.view, float(settings.width) / float(settings.height));
    frame.viewport = p->target_->extent();
    frame.tessellation = settings.tessellation;
    frame.lighting = settings.lighting;
    p->renderer_->update(frame);
    if (settings.computeGrid > 0) {
        p->grid_ = settings.computeGrid;
        if (settings.computeEdgePixels > 0)
            p->grid_ = adaptiveComputeGrid(ladderSpacings(surfaces, p->model_->patches(), p->model_->seams()),
                                           pixelsPerUnit(frame.camera, (lo + hi) * 0.5f, float(settings.height)),
                                           settings.computeEdgePixels);
        auto evaluator = ComputeEvaluator::create(context, *p->model_, p->grid_);
        if (!evaluator) return evaluator.error();
        p->evaluator_ = std::move(*evaluator);
        auto mesh = MeshRenderer::create(context, *p->evaluator_, p->target_->renderPass(), p->target_->samples());
        if (!mesh) return mesh.error();
        p->mesh_ = std::move(*mesh);
        p->mesh_->update(frame);
    }
    return p;
}

Status HeadlessPlayer::setWeights(std::span<const double> weights) {
    if (!blender_) {
        if (weights.empty()) return {};
        return Error{std::to_string(weights.size()) + " weights for a face without expression units"};
    }
    return blender_->setWeights(weights);
}

Result<RenderedImage> HeadlessPlayer::render(bool readBack) {
    context_.runOnce([&](VkCommandBuffer cmd) {
        // The model's tables (knots, patches) are read by the tessellation or compute stages; the
        // blend's own barriers order the weight upload before it and its output before either.
        GpuModel::recordUploadBarrier(cmd, VK_PIPELINE_STAGE_TESSELLATION_CONTROL_SHADER_BIT |
                                               VK_PIPELINE_STAGE_TESSELLATION_EVALUATION_SHADER_BIT |
                                               VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT);
        if (blender_) blender_->record(cmd);
        if (evaluator_) evaluator_->record(cmd);
        target_->begin(cmd, settings_.background);
        if (mesh_)
            mesh_->record(cmd);
        else
            renderer_->record(cmd);
        if (readBack)
            target_->endAndCopy(cmd);
        else
            vkCmdEndRenderPass(cmd);
    });
    if (!readBack) return RenderedImage{settings_.width, settings_.height, {}};
    return RenderedImage{settings_.width, settings_.height, target_->pixels()};
}

}  // namespace mf
