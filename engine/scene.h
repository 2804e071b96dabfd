#pragma once
// The scene: the one place that owns what draws the face on the GPU, for every front end (the
// editor's window, `render`, `play`, the benchmarks): the face's surfaces (GPU model, morph
// blending, the tessellation and compute paths: engine/face_surfaces.h), further drawables, the
// overlay lines, the render target (a window's swapchain or an offscreen image) and the frames in
// flight (engine/frame_pacer.h). A front end hands it data (surfaces, delta nets, weights, edited
// control points, the compute grid) and per frame a SceneView; nothing else steers the GPU.
//
// Nothing here waits for the device but readbacks (the frame that reads back is waited for), a
// window's resize and destruction: edits are uploaded by the next frame's command buffer, weights
// live per frame slot, and what a replacement leaves behind (a grid's buffers, a model's
// renderers) is retired until the frames that may use it have finished.

#include "engine/face_surfaces.h"
#include "engine/line_renderer.h"
#include "engine/render_target.h"
#include "engine/scene_view.h"

#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace mf {

class Scene {
public:
    // Frames for a window: two in flight, presented to `surface`, which must outlive the scene.
    static Result<std::unique_ptr<Scene>> createForWindow(Context& context, VkSurfaceKHR surface, VkExtent2D size,
                                                          bool vsync);
    // Frames offscreen (headless renders, playback, benchmarks, tests): samples 1 or 4, one frame
    // at a time unless asked for two in flight.
    static Result<std::unique_ptr<Scene>> createOffscreen(Context& context, int width, int height, int samples,
                                                          int framesInFlight = 1);
    ~Scene();  // waits for the frames in flight
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    // The face's surfaces, replacing any before (and their morph targets and renderers); none: no face.
    Status setSurfaces(std::span<const Surface<double>> surfaces);
    bool hasSurfaces() const { return face_ != nullptr; }
    int patchCount() const { return face_ ? face_->patchCount() : 0; }  // knot spans: tessellation patches
    // One delta net per morph target (an expression unit) over every control point in surface
    // order (core/model/expression_pose.h concatenatedDeltas); empty: none. The weights become 0.
    Status setMorphTargets(std::span<const DeltaNet> deltas);
    int morphTargetCount() const { return face_ ? face_->morphTargetCount() : 0; }
    // One finite weight per morph target; the face is blended again when they change.
    Status setWeights(std::span<const double> weights);
    std::span<const double> weights() const { return weights_; }
    // An edit: control points [first, first + points.size()) of one surface, shown by the next frame.
    Status updateControlPoints(int surface, int first, std::span<const Vec4<double>> points);
    // The compute path's grid (about grid x grid vertices per surface); the same grid changes nothing.
    Status setComputeGrid(int grid);
    int computeGrid() const { return face_ ? face_->computeGrid() : 0; }
    int computeVertexCount() const { return face_ ? face_->computeVertexCount() : 0; }
    // The grid samples about edgePixels apart need at `camera`'s target for this target's height
    // (engine/compute_grid.h's adaptiveComputeGrid, keeping the current grid over small zooms).
    int adaptiveComputeGrid(double pixelsPerUnit, double edgePixels) const;
    // The next frame (or evaluate()) evaluates every surface again, as after a morph (benchmarks).
    void reevaluateAll();
    // More to draw with the face, e.g. meshes driven by the same weights. Created for
    // renderPass(), samples() and framesInFlight(); drawn after the surfaces, in the order added.
    void addDrawable(std::unique_ptr<Drawable> drawable);

    // Records, submits and (for a window) presents one frame of `view`; waits for it only when
    // it reads back. Not drawn when a window's swapchain is out of date (outOfDate: resize first).
    Result<FrameResult> renderFrame(const SceneView& view, const FrameRequest& request = {});
    // The compute path's uploads, blend and evaluation of what changed, submitted and waited for,
    // without drawing (benchmarks, tests).
    Status evaluate();
    // Waits until every frame submitted has finished.
    void finish();
    // A window's new framebuffer size (waits for the device).
    Status resize(VkExtent2D size);

    const RenderTarget& target() const { return *target_; }
    VkExtent2D extent() const { return target_->extent(); }
    VkRenderPass renderPass() const { return target_->renderPass(); }
    VkSampleCountFlagBits samples() const { return target_->samples(); }
    int framesInFlight() const { return pacer_.framesInFlight(); }
    Context& context() { return context_; }
    // A camera framing the surfaces' control points from `view` at the target's aspect.
    Camera framing(View view) const;
    // The compute evaluator's grid and vertices (tests); null before the compute path ran.
    const ComputeEvaluator* evaluator() const { return face_ ? face_->evaluator() : nullptr; }
    // Of the surfaces' draws in the last frame whose statistics came back.
    const FrameStatistics& statistics() const { return pacer_.statistics(); }
    const FramePacer& pacer() const { return pacer_; }

private:
    Scene(Context& context, std::unique_ptr<RenderTarget> target, int framesInFlight)
        : context_(context), target_(std::move(target)), pacer_(context, framesInFlight) {}
    DrawTarget drawTarget() const { return {target_->renderPass(), target_->samples(), pacer_.framesInFlight()}; }

    Context& context_;
    std::unique_ptr<RenderTarget> target_;
    FramePacer pacer_;
    FaceSurfaces* face_ = nullptr;  // drawables_.front() when there are surfaces
    std::vector<std::unique_ptr<Drawable>> drawables_;
    std::unique_ptr<LineRenderer> lines_;
    std::vector<double> weights_;
};

}  // namespace mf
