#pragma once
// The editor (the source document's chapter 6 and Appendix D): a GLFW window with Dear ImGui
// panels over the face, viewport interaction, and a scripted mode that drives the same code
// paths. Editor composes its parts and is the ScriptView that scripts drive and the
// EditorCommands that panels and the viewport call:
//   the window (glfw_window.h), its frame loop (frame_loop.h: a frame only when something changed)
//   and ImGui on it (imgui_layer.h);
//   the scene (engine/scene.h), which owns everything on the GPU and the frames in flight;
//   the editor's state (editor_state.h): the document and its history, the selection, the view
//   options, the expression session (core/anim/expression_session.h) and the viewport
//   (viewport.h: camera, picking, box select, drag), which the panels (panels.h) show and change;
//   the frame statistics (frame_stats.h).

#include "core/edit/script_runner.h"
#include "engine/scene.h"
#include "ui/editor/editor_commands.h"
#include "ui/editor/editor_state.h"
#include "ui/editor/frame_loop.h"
#include "ui/editor/frame_stats.h"
#include "ui/editor/glfw_window.h"
#include "ui/editor/imgui_layer.h"

#include <memory>
#include <optional>
#include <string>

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

class Editor final : public ScriptView, public EditorCommands {
public:
    static Result<std::unique_ptr<Editor>> create(const EditorOptions& options);
    ~Editor() override;
    int run();

    // ScriptView: the scripted mode's window-side commands.
    ViewTransform viewTransform() const override { return state_.viewport.viewTransform(); }
    Status setView(StandardView view) override;
    Status zoom(double factor) override;
    Status resize(int width, int height) override;
    Status screenshot(const std::string& path) override;
    double pickRadius() const override { return ViewportController::kPickRadius; }
    bool pickable(int logical) const override { return state_.viewport.pickable(state_, logical); }
    void modelChanged(const ChangedRanges& changes) override { changed(changes); }
    void log(const std::string& line) override;
    Status setExpression(const std::string& name, double weight) override;
    Status play(const std::string& path) override;
    ShapeEditor* shapeEditor() override { return state_.shape.editor ? &*state_.shape.editor : nullptr; }

    // EditorCommands: what the panels and the viewport ask for.
    void changed(const ChangedRanges& changes) override;
    void undo() override;
    void redo() override;
    void open(const std::string& path) override;
    void save(ModelKind kind, const std::string& path) override;
    void requestExit() override { window_->setShouldClose(true); }
    void quit() override { quitRequested_ = true; }
    void captureExpression(const std::string& name) override;
    void importLiveLink(const std::string& path) override;
    void saveExpressions() override;
    void pickSurface(const glm::dvec2& pixel) override { depthPick_ = pixel; }
    void message(std::string text, bool error = false) override;

private:
    using Clock = FrameStats::Clock;

    Editor(EditorOptions options, FaceDocument document) : options_(std::move(options)), state_(std::move(document)) {}
    Status initialise();
    // The document's surfaces and expression units into the scene, the expressions loaded, the view framed.
    Status loadFace();
    // Frames every iteration: a running script (its wait-frames counts frames) or playback.
    bool drawsContinuously() const { return script_ || state_.expressions.playback().playing(); }
    // One frame: playback, panels, input, then the scene's frame; capture: its pixels into captured_.
    Status drawFrame(bool capture = false);
    void updateComputeGrid();
    Status resizeTarget();  // to the window's framebuffer size
    Status importCapture(const std::string& path);
    // Runs script commands up to the next wait-frames; false when the script quits or fails.
    bool stepScript();
    int finish();  // saves the settings and the statistics; the exit code

    EditorOptions options_;
    EditorState state_;
    // Destroyed in reverse: ImGui (which hands the loop's callbacks back) and the scene (its
    // swapchain) before the loop and the window's surface, the window before the Vulkan instance.
    std::unique_ptr<Context> context_;
    std::unique_ptr<GlfwWindow> window_;
    std::unique_ptr<FrameLoop> loop_;
    std::unique_ptr<Scene> scene_;
    std::unique_ptr<ImGuiLayer> imgui_;
    std::optional<ScriptRunner> script_;
    int scriptWaitFrames_ = 0;
    int exitCode_ = 0;
    bool quitRequested_ = false;
    std::optional<glm::dvec2> depthPick_;        // the pixel the next frame reads the depth of
    std::optional<Clock::time_point> editTime_;  // of the latest edit, which the next frame shows
    Clock::time_point lastAdvance_{};
    FrameStats stats_;
    RenderedImage captured_;
};

}  // namespace mf
