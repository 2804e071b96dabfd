#include "engine/scene.h"

#include <cmath>

namespace mf {

Result<std::unique_ptr<Scene>> Scene::createForWindow(Context& context, VkSurfaceKHR surface, VkExtent2D size,
                                                      bool vsync) {
    auto target = createWindowTarget(context, surface, size, vsync);
    if (!target) return target.error();
    return std::unique_ptr<Scene>(new Scene(context, std::move(*target), FramePacer::kMaxFramesInFlight));
}

Result<std::unique_ptr<Scene>> Scene::createOffscreen(Context& context, int width, int height, int samples,
                                                      int framesInFlight) {
    auto target = createOffscreenTarget(context, width, height, samples);
    if (!target) return target.error();
    return std::unique_ptr<Scene>(new Scene(context, std::move(*target), framesInFlight));
}

Scene::~Scene() {
    pacer_.waitAll();
}

Status Scene::setSurfaces(std::span<const Surface<double>> surfaces) {
    if (surfaces.empty()) {
        if (face_) pacer_.retire(std::move(drawables_.front())), drawables_.erase(drawables_.begin());
        face_ = nullptr;
        weights_.clear();
        return {};
    }
    auto face = FaceSurfaces::create(context_, pacer_, surfaces, drawTarget());
    if (!face) return face.error();
    if (face_) {
        pacer_.retire(std::move(drawables_.front()));
        drawables_.front() = std::move(*face);
    } else {
        drawables_.insert(drawables_.begin(), std::move(*face));
    }
    face_ = static_cast<FaceSurfaces*>(drawables_.front().get());
    weights_.clear();
    return {};
}

Status Scene::setMorphTargets(std::span<const DeltaNet> deltas) {
    if (!face_) return Error{"no surfaces to morph"};
    if (Status s = face_->setMorphTargets(deltas); !s) return s;
    weights_.assign(size_t(face_->morphTargetCount()), 0.0);
    return {};
}

Status Scene::setWeights(std::span<const double> weights) {
    if (weights.size() != weights_.size())
        return Error{std::to_string(weights.size()) + " weights for " +
                     (weights_.empty() ? std::string("a face without morph targets")
                                       : std::to_string(weights_.size()) + " morph targets")};
    for (size_t k = 0; k < weights.size(); ++k)
        if (!std::isfinite(weights[k])) return Error{"morph weight " + std::to_string(k) + " is not finite"};
    weights_.assign(weights.begin(), weights.end());
    return {};
}

Status Scene::updateControlPoints(int surface, int first, std::span<const Vec4<double>> points) {
    if (!face_) return Error{"no surfaces to edit"};
    return face_->updateControlPoints(surface, first, points);
}

Status Scene::setComputeGrid(int grid) {
    if (!face_) return Error{"no surfaces to evaluate"};
    return face_->setComputeGrid(grid);
}

int Scene::adaptiveComputeGrid(double pixelsPerUnit, double edgePixels) const {
    return face_ ? face_->adaptiveComputeGrid(pixelsPerUnit, edgePixels) : 0;
}

void Scene::reevaluateAll() {
    if (face_) face_->reevaluateAll();
}

void Scene::addDrawable(std::unique_ptr<Drawable> drawable) {
    drawables_.push_back(std::move(drawable));
}

Camera Scene::framing(View view) const {
    glm::vec3 lo(0.0f), hi(0.0f);
    if (face_) {
        const auto [low, high] = controlPointBounds(std::span(face_->createdSurfaces()));
        lo = glm::vec3(low);
        hi = glm::vec3(high);
    }
    const VkExtent2D e = extent();
    return frameBox(lo, hi, view, float(e.width) / float(std::max(e.height, 1u)));
}

Result<FrameResult> Scene::renderFrame(const SceneView& view, const FrameRequest& request) {
    if (request.depthAt && target_->samples() != VK_SAMPLE_COUNT_1_BIT)
        return Error{"reading the depth back needs one sample per pixel"};
    FramePacer::Frame& frame = pacer_.begin();
    const FrameContext context{frame.cmd, frame.slot, view, extent(), weights_};
    // Compute work first: a frame that finds the swapchain out of date still submits it.
    for (const auto& drawable : drawables_)
        if (Status s = drawable->prepare(context); !s) return s.error();
    const bool statistics = face_ && view.drawSurfaces;
    if (statistics) pacer_.resetStatistics(frame);
    if (!view.lines.empty() || !view.points.empty() || lines_) {
        if (!lines_) {
            auto lines = LineRenderer::create(context_, renderPass(), samples(), framesInFlight());
            if (!lines) return lines.error();
            lines_ = std::move(*lines);
        }
        lines_->update(frame.slot, view.lines, view.points);
    }
    FrameResult result;
    auto acquired = target_->acquire(frame.imageAcquired.get());
    if (!acquired) return acquired.error();
    if (!*acquired) {
        pacer_.submit();
        result.outOfDate = true;
        return result;
    }

    target_->begin(frame.cmd, view.background);
    for (const auto& drawable : drawables_) {
        if (drawable.get() == face_ && !view.drawSurfaces) continue;
        if (drawable.get() == face_) pacer_.beginStatistics(frame);
        drawable->draw(context);
        if (drawable.get() == face_) pacer_.endStatistics(frame);
    }
    if (lines_) lines_->record(frame.cmd, frame.slot, view.camera.viewProjection(), view.lineStyle);
    if (request.recordInPass) request.recordInPass(frame.cmd);
    target_->end(frame.cmd, request.readPixels, request.depthAt);
    const VkSemaphore drawn = target_->renderFinished();
    if (drawn != VK_NULL_HANDLE)
        pacer_.submit(frame.imageAcquired.get(), VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, drawn);
    else
        pacer_.submit();
    result.frame = pacer_.submitted();
    auto presented = target_->present(context_.queue());
    if (!presented) return presented.error();
    result.outOfDate = !*presented;

    if (request.readPixels || request.depthAt) pacer_.wait(result.frame);
    if (request.readPixels) result.image = {int(extent().width), int(extent().height), target_->pixels()};
    if (request.depthAt) result.depth = target_->depth();
    return result;
}

Status Scene::evaluate() {
    if (!face_) return Error{"no surfaces to evaluate"};
    FramePacer::Frame& frame = pacer_.begin();
    if (Status s = face_->recordCompute(frame.cmd, frame.slot, weights_, true); !s) return s;
    pacer_.submit();
    pacer_.wait(pacer_.submitted());
    return {};
}

void Scene::finish() {
    pacer_.waitAll();
}

Status Scene::resize(VkExtent2D size) {
    return target_->resize(size);
}

}  // namespace mf
