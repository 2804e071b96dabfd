#pragma once
// Expression playback without a window (mimicface play, bench playback, tests): the neutral face
// on the GPU, its expression units as morph targets (MorphBlender), and an offscreen target that
// is rendered again and again with new weights. Per frame: the weights are written to the
// blender's host-visible buffer, then one submission blends the control nets (compute), draws the
// surfaces (compute path by default, else tessellation) and, when asked, copies the image back. The camera frames the
// neutral face's control box once, so that the face does not move as it expresses.

#include "engine/compute_evaluator.h"
#include "engine/headless_render.h"
#include "engine/mesh_renderer.h"
#include "engine/morph_blender.h"

#include <memory>
#include <span>

namespace mf {

struct PlayerSettings {
    int width = 1280;
    int height = 720;
    int samples = 4;
    View view = View::Front;
    // > 0: the compute path, each surface on a computeGrid x computeGrid grid (25: the editing
    // default); 0: the tessellation path with `tessellation`.
    int computeGrid = 25;
    // > 0 (with computeGrid > 0): the grid the editor's adaptive density picks for this view, its
    // samples about this many pixels apart (engine/compute_grid.h's adaptiveComputeGrid).
    float computeEdgePixels = 0;
    Tessellation tessellation{0, 16.0f, 64};  // adaptive, 16 px edges
    Lighting lighting;
    float background[4] = {0.03f, 0.035f, 0.045f, 1.0f};
};

class HeadlessPlayer {
public:
    // deltas: one net per unit over all surfaces' control points in order (concatenatedDeltas of
    // core/model/expression_pose.h); may be empty (then every frame is the neutral face).
    static Result<std::unique_ptr<HeadlessPlayer>> create(Context& context, std::span<const Surface<double>> surfaces,
                                                          std::span<const DeltaNet> deltas,
                                                          const PlayerSettings& settings);

    int unitCount() const { return blender_ ? blender_->targetCount() : 0; }
    int width() const { return settings_.width; }
    int height() const { return settings_.height; }
    int computeGrid() const { return grid_; }  // 0: the tessellation path

    // One weight per unit. Writes them for the next frame (the previous frame has finished: every
    // frame waits for its submission).
    Status setWeights(std::span<const double> weights);
    // Blends and draws one frame with the weights set; with readBack, returns its pixels.
    Result<RenderedImage> render(bool readBack = true);

private:
    HeadlessPlayer(Context& context, const PlayerSettings& settings) : context_(context), settings_(settings) {}

    Context& context_;
    PlayerSettings settings_;
    std::unique_ptr<GpuModel> model_;
    std::unique_ptr<MorphBlender> blender_;
    std::unique_ptr<OffscreenTarget> target_;
    std::unique_ptr<SurfaceRenderer> renderer_;
    std::unique_ptr<ComputeEvaluator> evaluator_;  // the compute path (computeGrid > 0)
    std::unique_ptr<MeshRenderer> mesh_;
    int grid_ = 0;
};

}  // namespace mf
