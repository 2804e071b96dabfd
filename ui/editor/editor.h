#pragma once
// The editor (issue 5; the source document's chapter 6 and Appendix D): a GLFW window with a
// Vulkan swapchain, the face's surfaces tessellated on the GPU, its curves, control nets and
// control points as lines and points, Dear ImGui panels, viewport interaction (orbit, pan, zoom,
// picking, dragging control points) and a scripted mode that drives the same code paths.
//
// Frames: two in flight, each with its own command buffer, fence, acquire semaphore and uniform
// slot; presentation waits on a semaphore per swapchain image. An edit writes control points that
// the other frame in flight may still read, so before uploading an edit the editor waits for both
// frames (on lavapipe the CPU is the GPU, and this costs nothing measurable).

#include "core/anim/playback.h"
#include "core/anim/presets.h"
#include "core/anim/timeline.h"
#include "core/edit/edit_history.h"
#include "core/edit/face_document.h"
#include "core/edit/point_drag.h"
#include "core/edit/script_runner.h"
#include "core/edit/selection.h"
#include "engine/compute_evaluator.h"
#include "engine/context.h"
#include "engine/gpu_model.h"
#include "engine/line_renderer.h"
#include "engine/mesh_renderer.h"
#include "engine/morph_blender.h"
#include "engine/surface_renderer.h"
#include "engine/swapchain.h"
#include "ui/editor/glfw_window.h"
#include "ui/editor/orbit_camera.h"
#include "ui/editor/view_settings.h"

#include <glm/mat4x4.hpp>

#include <array>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace mf {

struct EditorOptions {
    std::string modelPath;     // .zsm or .zcm
    std::string scriptPath;    // scripted mode; empty: interactive
    std::string settingsPath;  // view options file; empty: defaultSettingsPath()
    std::string statsPath;     // JSON frame statistics written at exit; empty: none
    std::string device;
    int width = 1280, height = 720;
    bool validate = false;
    std::optional<bool> vsync;  // overrides the saved setting
};

// Runs the editor until the window closes or the script quits; returns the process exit code.
int runEditor(const EditorOptions& options);

class Editor final : public ScriptView {
public:
    static constexpr int kFramesInFlight = 2;

    static Result<std::unique_ptr<Editor>> create(const EditorOptions& options);
    ~Editor() override;
    int run();

    // ScriptView: the scripted mode's window-side commands.
    ViewTransform viewTransform() const override;
    Status setView(StandardView view) override;
    Status zoom(double factor) override;
    Status resize(int width, int height) override;
    Status screenshot(const std::string& path) override;
    double pickRadius() const override { return kPickRadius; }
    bool pickable(int logical) const override;
    void modelChanged(const ChangedRanges& changes) override { applyChanges(changes); }
    void selectionChanged() override {}
    void log(const std::string& line) override;
    Status setExpression(const std::string& name, double weight) override;
    Status play(const std::string& path) override;

private:
    static constexpr double kPickRadius = 8.0;

    struct Frame {
        vk::UniqueCommandPool pool;
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        vk::UniqueFence done;
        vk::UniqueSemaphore imageAcquired;
        Buffer screenshot, depthTexel;
        vk::UniqueQueryPool statistics;  // primitives the surfaces' draws produced (when supported)
        bool depthPending = false, statisticsPending = false;
        std::optional<std::chrono::steady_clock::time_point> editTime;  // of an edit this frame shows
    };
    struct FrameStats {
        std::vector<double> idleMs, editMs, latencyMs;
        std::chrono::steady_clock::time_point lastFrame{};
    };

    explicit Editor(EditorOptions options, FaceDocument document)
        : options_(std::move(options)), document_(std::move(document)), history_(document_) {}
    Status initialise();
    Status createGpuModel();
    // The compute path is created at the first frame that draws it, at wantedComputeGrid().
    void resetComputePath();
    Status setComputeGrid(int grid);  // creates or re-plans the compute path (waits for the device)
    Status createMeshRenderer();
    // settings_.computeGrid, or with the adaptive grid the ladder's grid for the current zoom.
    int wantedComputeGrid() const;
    Status recreateSwapchain();
    void initImGui();
    void shutdownImGui();

    // One iteration of the loop: input, panels, uploads, record, submit, present. capture: the
    // frame's image is read back into `capturedPixels_`.
    Status drawFrame(bool capture);
    void recordFrame(Frame& frame, uint32_t image, bool capture);
    void waitForFramesInFlight();
    void applyChanges(const ChangedRanges& changes);
    void reloadDocument(FaceDocument document);

    // Viewport interaction (viewport_input.cpp).
    void handleViewportInput();
    void handleKeyboardShortcuts();
    std::optional<int> pointUnderCursor(const glm::dvec2& cursor) const;
    // The points drawn and pickable: those of the selected feature, or all when none is selected.
    void refreshVisiblePoints();
    bool posed() const;  // any expression weight is not 0
    void pickSurfaceAt(const glm::dvec2& cursor);
    void adjustWeight(int logical, double factor);
    void frameSelection();

    // Panels (panels.cpp).
    void drawPanels();
    void drawMenuBar();
    void drawFeaturesPanel();
    void drawInspectorPanel();
    void drawViewPanel();
    void drawStatusBar();
    void drawInset();
    void drawFileDialog();
    void drawQuitDialog();

    // Expressions (expression_panel.cpp): units blended on the GPU, sliders, presets, the
    // timeline with playback, Live Link import, capture-as-expression.
    void loadExpressions();
    Status createMorphBlender();  // the device must be idle
    void drawExpressionsPanel();
    void drawTimeline();
    void advancePlayback(double seconds);
    Status importLiveLink(const std::string& path);
    void captureExpression(const std::string& name);

    // File actions.
    void openModel(const std::string& path);
    void saveModel(ModelKind kind, const std::string& path);
    void undo();
    void redo();
    void setMessage(std::string message, bool error = false);

    glm::mat4 modelMatrix() const;
    glm::dmat4 viewProjection() const;  // camera x model transform
    float aspect() const;

    EditorOptions options_;
    FaceDocument document_;
    EditHistory history_;
    Selection selection_;
    std::optional<PointDrag> drag_;
    ViewSettings settings_;
    OrbitCamera camera_;
    glm::vec3 modelOffset_{0.0f};
    float modelScale_ = 1.0f;
    int selectedSurface_ = -1, selectedCurve_ = -1, hoveredPoint_ = -1;
    std::vector<char> visiblePoints_;  // per logical point
    std::string message_;
    bool messageIsError_ = false;
    std::vector<std::string> log_;

    // UI state.
    bool showFileDialog_ = false, showQuitDialog_ = false, showAbout_ = false;
    enum class FileAction { Open, SaveSurfaces, SaveCurves } fileAction_ = FileAction::Open;
    std::string filePath_;
    bool discardChanges_ = false;  // the open dialog's confirmation
    bool boxSelecting_ = false;
    glm::dvec2 boxStart_{0.0};
    glm::dvec2 pressCursor_{0.0};  // where the left button went down
    int pressPoint_ = -1;          // the control point it went down on
    bool quitRequested_ = false;

    // Vulkan.
    std::unique_ptr<GlfwWindow> window_;
    std::unique_ptr<Context> context_;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    std::unique_ptr<Swapchain> swapchain_;
    std::array<Frame, kFramesInFlight> frames_;
    int frameIndex_ = 0;
    std::unique_ptr<GpuModel> gpuModel_;
    std::unique_ptr<SurfaceRenderer> surfaceRenderer_;
    // The compute path: evaluated grids drawn as triangles; re-evaluated when points change.
    std::unique_ptr<ComputeEvaluator> evaluator_;
    std::unique_ptr<MeshRenderer> meshRenderer_;
    int meshGrid_ = 0;
    std::vector<double> ladderSpacings_;  // of the compute grids the adaptive density chooses from
    bool meshStale_ = true;
    std::vector<char> staleSurfaces_;  // to re-evaluate on the compute path; empty: all
    std::unique_ptr<LineRenderer> lineRenderer_;
    vk::UniqueDescriptorPool imguiPool_;
    bool imguiReady_ = false;
    std::vector<uint8_t> capturedPixels_;
    std::optional<glm::dvec2> depthPickPixel_;
    float pickedDepth_ = 1.0f;

    // Expressions.
    std::optional<ExpressionSet> expressions_;
    std::string expressionsPath_, presetsPath_;
    PresetLibrary presets_;
    Timeline timeline_;
    TimelineBinding binding_;
    Playback playback_;
    std::vector<double> weights_;  // per unit of expressions_
    bool weightsChanged_ = false, blendNeeded_ = false;
    std::unique_ptr<MorphBlender> morph_;
    std::string liveLinkPath_, captureName_ = "myExpression";
    int presetIndex_ = 0;
    std::chrono::steady_clock::time_point lastAdvance_{};

    // Script and statistics.
    std::optional<ScriptRunner> script_;
    int scriptWaitFrames_ = 0;
    int exitCode_ = 0;
    FrameStats stats_;
    bool editedThisFrame_ = false;
    std::chrono::steady_clock::time_point editTime_{};
    double lastFrameMs_ = 0.0;
    uint64_t trianglesDrawn_ = 0;  // by the last frame whose statistics came back
};

}  // namespace mf
