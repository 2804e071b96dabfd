#include "engine/face_surfaces.h"

#include <algorithm>

namespace mf {
namespace {

FrameSettings frameSettings(const SceneView& view, VkExtent2D extent) {
    FrameSettings fs;
    fs.camera = view.camera;
    fs.viewport = extent;
    fs.tessellation = view.tessellation;
    fs.lighting = view.lighting;
    if (view.shading == Shading::Flat) {
        fs.lighting.ambient = 1.0f;
        fs.lighting.diffuse = fs.lighting.specular = 0.0f;
    }
    fs.wireframePixels = view.wireframePixels;
    fs.highlightSurface = view.highlightSurface;
    return fs;
}

}  // namespace

Result<std::unique_ptr<FaceSurfaces>> FaceSurfaces::create(Context& context, FramePacer& pacer,
                                                           std::span<const Surface<double>> surfaces,
                                                           const DrawTarget& target) {
    std::unique_ptr<FaceSurfaces> f(new FaceSurfaces(context, pacer, target));
    auto model = GpuModel::create(context, surfaces);
    if (!model) return model.error();
    f->model_ = std::move(*model);
    f->ladder_ = ladderSpacings(f->model_->createdSurfaces(), f->model_->patches(), f->model_->seams());
    f->stale_.assign(size_t(f->model_->surfaceCount()), 0);
    return f;
}

Status FaceSurfaces::setMorphTargets(std::span<const DeltaNet> deltas) {
    if (blender_) pacer_.retire(std::move(blender_));
    blended_.clear();
    if (deltas.empty()) return {};
    auto blender = MorphBlender::create(context_, *model_, deltas, target_.frameSlots);
    if (!blender) return blender.error();
    blender_ = std::move(*blender);
    blended_.assign(deltas.size(), 0.0);
    blendNeeded_ = true;  // the targets are new: whatever the weights, blend once
    return {};
}

bool FaceSurfaces::posed() const {
    return std::any_of(blended_.begin(), blended_.end(), [](double w) { return w != 0.0; });
}

Status FaceSurfaces::updateControlPoints(int surface, int first, std::span<const Vec4<double>> points) {
    if (Status s = model_->stageControlPoints(surface, first, points); !s) return s;
    // An edit writes the neutral control points; a posed face is blended again from them.
    if (blender_ && posed()) blendNeeded_ = allStale_ = true;
    if (!allStale_) stale_[size_t(surface)] = 1;
    return {};
}

Status FaceSurfaces::setComputeGrid(int grid) {
    if (evaluator_ && grid == grid_) return {};
    if (!evaluator_) {
        auto evaluator = ComputeEvaluator::create(context_, *model_, grid);
        if (!evaluator) return evaluator.error();
        evaluator_ = std::move(*evaluator);
    } else {
        auto previous = evaluator_->setGrid(grid);
        if (!previous) return previous.error();
        pacer_.retire(std::move(*previous));
        pacer_.retire(std::move(mesh_));
    }
    auto mesh = MeshRenderer::create(context_, *evaluator_, target_.renderPass, target_.samples, target_.frameSlots);
    if (!mesh) return mesh.error();
    mesh_ = std::move(*mesh);
    grid_ = grid;
    allStale_ = true;
    return {};
}

int FaceSurfaces::adaptiveComputeGrid(double pixelsPerUnit, double edgePixels) const {
    return mf::adaptiveComputeGrid(ladder_, pixelsPerUnit, edgePixels, evaluator_ ? grid_ : 0);
}

Status FaceSurfaces::recordCompute(VkCommandBuffer cmd, int slot, std::span<const double> weights, bool evaluateGrid) {
    constexpr VkPipelineStageFlags readers = VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT |
                                             VK_PIPELINE_STAGE_TESSELLATION_CONTROL_SHADER_BIT |
                                             VK_PIPELINE_STAGE_TESSELLATION_EVALUATION_SHADER_BIT;
    GpuModel::recordUploadBarrier(cmd, readers);
    model_->recordStagedUploads(cmd, readers);
    const bool blend =
        blender_ && (blendNeeded_ || !std::equal(weights.begin(), weights.end(), blended_.begin(), blended_.end()));
    if (blend && weights.size() != blended_.size())
        return Error{std::to_string(weights.size()) + " weights for " + std::to_string(blended_.size()) +
                     " morph targets"};
    if (blend) allStale_ = true;  // a blend moves every surface
    const bool evaluate = evaluateGrid && (allStale_ || std::find(stale_.begin(), stale_.end(), 1) != stale_.end());
    if (evaluate && !evaluator_)
        if (Status s = setComputeGrid(grid_); !s) return s;
    if (!blend && !evaluate) return {};
    // Frames submitted before may still read the control points and the grid's vertices that the
    // blend and the evaluation write: an execution dependency orders those reads first.
    vkCmdPipelineBarrier(cmd, readers | VK_PIPELINE_STAGE_VERTEX_SHADER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0,
                         nullptr, 0, nullptr, 0, nullptr);
    if (blend) {
        if (Status s = blender_->setWeights(weights, slot); !s) return s;
        blender_->record(cmd, slot);
        blended_.assign(weights.begin(), weights.end());
        blendNeeded_ = false;
    }
    if (evaluate) {
        evaluator_->record(cmd, allStale_ ? std::span<const char>() : std::span<const char>(stale_));
        allStale_ = false;
        std::fill(stale_.begin(), stale_.end(), 0);
    }
    return {};
}

Status FaceSurfaces::prepare(const FrameContext& frame) {
    // The tessellation shaders read the control points themselves: uploads and a blend only.
    const bool compute = frame.view.path == SurfacePath::Compute;
    if (Status s = recordCompute(frame.cmd, frame.slot, frame.weights, compute); !s) return s;
    if (!frame.view.drawSurfaces) return {};
    const FrameSettings fs = frameSettings(frame.view, frame.extent);
    if (compute) {
        mesh_->update(fs, frame.slot);
        return {};
    }
    if (!tessellation_) {
        auto renderer =
            SurfaceRenderer::create(context_, *model_, target_.renderPass, target_.samples, false, target_.frameSlots);
        if (!renderer) return renderer.error();
        tessellation_ = std::move(*renderer);
    }
    tessellation_->update(fs, frame.slot);
    return {};
}

void FaceSurfaces::draw(const FrameContext& frame) {
    if (frame.view.path == SurfacePath::Compute)
        mesh_->record(frame.cmd, frame.slot);
    else
        tessellation_->record(frame.cmd, frame.slot);
}

}  // namespace mf
