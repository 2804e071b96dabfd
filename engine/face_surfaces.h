#pragma once
// The face's NURBS surfaces as a scene drawable: the GPU model (an edit is staged and uploaded by
// the next frame's command buffer), its morph targets blended with the scene's weights when they
// or the base change, and the surfaces drawn by either path: the tessellation renderer, or the
// compute evaluator's grid (re-evaluated for the surfaces that changed) drawn by the mesh
// renderer. The renderers are created at the first frame that draws with them; a re-planned grid
// retires the old grid's buffers and renderer to the frame pacer instead of waiting for the device.

#include "core/model/morph.h"
#include "engine/compute_evaluator.h"
#include "engine/drawable.h"
#include "engine/frame_pacer.h"
#include "engine/mesh_renderer.h"
#include "engine/morph_blender.h"
#include "engine/surface_renderer.h"

#include <memory>
#include <span>
#include <vector>

namespace mf {

struct DrawTarget {
    VkRenderPass renderPass = VK_NULL_HANDLE;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    int frameSlots = 1;
};

class FaceSurfaces final : public Drawable {
public:
    static constexpr int kDefaultComputeGrid = 25;

    static Result<std::unique_ptr<FaceSurfaces>> create(Context& context, FramePacer& pacer,
                                                        std::span<const Surface<double>> surfaces,
                                                        const DrawTarget& target);

    // One delta net per target over every control point in surface order (empty: none).
    Status setMorphTargets(std::span<const DeltaNet> deltas);
    int morphTargetCount() const { return blender_ ? blender_->targetCount() : 0; }
    Status updateControlPoints(int surface, int first, std::span<const Vec4<double>> points);
    // Re-plans the compute path for `grid` (the same grid: nothing to do).
    Status setComputeGrid(int grid);
    int computeGrid() const { return grid_; }
    int computeVertexCount() const { return evaluator_ ? evaluator_->vertexCount() : 0; }
    // The grid of the adaptive ladder (engine/compute_grid.h) for samples edgePixels apart where a
    // model unit spans pixelsPerUnit pixels, keeping the current grid over small zooms.
    int adaptiveComputeGrid(double pixelsPerUnit, double edgePixels) const;
    // The next evaluation evaluates every surface (benchmarks: a frame after a morph).
    void reevaluateAll() { allStale_ = true; }
    const std::vector<Surface<double>>& createdSurfaces() const { return model_->createdSurfaces(); }
    int patchCount() const { return model_->patchCount(); }
    const ComputeEvaluator* evaluator() const { return evaluator_.get(); }

    Status prepare(const FrameContext& frame) override;
    void draw(const FrameContext& frame) override;
    // What a frame records before the surfaces are read: staged uploads, the blend when the
    // weights or the base changed and, with evaluateGrid, the compute evaluation of what changed.
    Status recordCompute(VkCommandBuffer cmd, int slot, std::span<const double> weights, bool evaluateGrid);

private:
    FaceSurfaces(Context& context, FramePacer& pacer, const DrawTarget& target)
        : context_(context), pacer_(pacer), target_(target) {}
    bool posed() const;

    Context& context_;
    FramePacer& pacer_;
    DrawTarget target_;
    std::unique_ptr<GpuModel> model_;
    std::unique_ptr<MorphBlender> blender_;
    std::vector<double> blended_;  // the weights of the last blend
    bool blendNeeded_ = false;     // the targets or, while posed, the base changed
    std::unique_ptr<SurfaceRenderer> tessellation_;
    std::unique_ptr<ComputeEvaluator> evaluator_;
    std::unique_ptr<MeshRenderer> mesh_;
    int grid_ = kDefaultComputeGrid;
    std::vector<double> ladder_;  // ladderSpacings of the model
    bool allStale_ = true;        // every surface's grid vertices need evaluating
    std::vector<char> stale_;     // else these surfaces'
};

}  // namespace mf
