#include "ui/editor/editor.h"

#include "core/anim/capture.h"
#include "core/io/expression_file.h"
#include "core/io/png_writer.h"
#include "core/model/expression_pose.h"
#include "ui/editor/panels.h"
#include "ui/editor/scene_overlay.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace mf {
namespace {

double millisecondsSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

int runEditor(const EditorOptions& options) {
    auto editor = Editor::create(options);
    if (!editor) {
        std::fprintf(stderr, "mimicface edit: %s\n", editor.error().message.c_str());
        return 1;
    }
    return (*editor)->run();
}

Result<std::unique_ptr<Editor>> Editor::create(const EditorOptions& options) {
    auto document = FaceDocument::open(options.modelPath);
    if (!document) return document.error();
    std::unique_ptr<Editor> e(new Editor(options, std::move(*document)));
    if (Status s = e->initialise(); !s) return s.error();
    return e;
}

Status Editor::initialise() {
    std::vector<std::string> skipped;
    if (options_.settingsPath.empty()) options_.settingsPath = defaultSettingsPath();
    state_.settings = loadViewSettings(options_.settingsPath, skipped);
    for (const std::string& s : skipped) log("settings: " + s);
    if (options_.vsync) state_.settings.vsync = *options_.vsync;
    if (!options_.scriptPath.empty()) {
        auto script = readEditScript(options_.scriptPath);
        if (!script) return script.error();
        script_.emplace(std::move(*script), state_.history, state_.selection, *this);
    }

    auto window = GlfwWindow::create(options_.width, options_.height, "MimicFace");
    if (!window) return window.error();
    window_ = std::move(*window);
    loop_ = std::make_unique<FrameLoop>(window_->get());
    ContextOptions contextOptions;
    contextOptions.validation = options_.validate;
    contextOptions.device = options_.device;
    contextOptions.instanceExtensions = GlfwWindow::requiredInstanceExtensions();
    contextOptions.canPresent = GlfwWindow::canPresent;
    auto context = Context::create(contextOptions);
    if (!context) return context.error();
    context_ = std::move(*context);
    state_.figures.device = context_->deviceName();
    std::printf("mimicface edit: device %s%s\n", context_->deviceName().c_str(),
                context_->validationEnabled() ? " (validation on)" : "");
    auto surface = window_->createSurface(context_->instance());
    if (!surface) return surface.error();
    auto scene = Scene::createForWindow(*context_, *surface, window_->framebufferSize(), state_.settings.vsync);
    if (!scene) return scene.error();
    scene_ = std::move(*scene);
    state_.viewport.setExtent(scene_->extent());
    auto imgui = ImGuiLayer::create(window_->get(), *context_, scene_->target());
    if (!imgui) return imgui.error();
    imgui_ = std::move(*imgui);
    if (Status s = loadFace(); !s) return s;
    window_->setTitle("MimicFace - " + options_.modelPath);
    return {};
}

Editor::~Editor() {
    if (scene_) scene_->finish();  // before ImGui's buffers go
}

Status Editor::loadFace() {
    state_.viewport.reset();
    state_.selection.clear();
    state_.selectedSurface = state_.selectedCurve = -1;
    state_.figures.computeGrid = 0;
    const SurfaceModel* surfaces = state_.document.surfaces();
    if (Status s = scene_->setSurfaces(surfaces ? surfacesOf(*surfaces) : std::vector<Surface<double>>{}); !s) return s;
    if (!surfaces) {
        state_.expressions.clear();
    } else {
        // The units of this face: expressions.zex beside the model, else the generic face's.
        const std::filesystem::path beside =
            std::filesystem::path(state_.document.surfacePath()).parent_path() / "expressions.zex";
        const std::string assets = MIMICFACE_ASSETS_DIR;
        std::vector<std::string> problems;
        state_.expressions.load(*surfaces,
                                std::filesystem::exists(beside) ? beside.string() : assets + "/expressions.zex",
                                assets + "/expression_presets.txt", problems);
        for (const std::string& p : problems) log(p);
        if (Status s = scene_->setMorphTargets(concatenatedDeltas(state_.expressions.units())); !s)
            message("expressions: " + s.message(), true);
    }
    openShape(state_, MIMICFACE_ASSETS_DIR);
    state_.viewport.frameSelection(state_);  // nothing is selected: the whole face
    return {};
}

int Editor::run() {
    while (!quitRequested_) {
        loop_->waitForEvents(drawsContinuously());
        if (window_->shouldClose()) {
            if (!state_.document.dirty() || script_) break;
            window_->setShouldClose(false);
            state_.panels.showQuitDialog = true;
        }
        if (script_ && scriptWaitFrames_ == 0 && !stepScript()) break;
        const VkExtent2D size = window_->framebufferSize();
        if (size.width == 0 || size.height == 0) {  // minimised: nothing to draw until it comes back
            glfwWaitEvents();
            continue;
        }
        if (!loop_->frameDue(drawsContinuously())) continue;
        if (Status s = drawFrame(); !s) {
            std::fprintf(stderr, "mimicface edit: %s\n", s.message().c_str());
            exitCode_ = 1;
            break;
        }
        loop_->frameDrawn();
        if (scriptWaitFrames_ > 0) --scriptWaitFrames_;
    }
    return finish();
}

bool Editor::stepScript() {
    auto step = script_->step();
    if (!step) {
        std::fprintf(stderr, "mimicface edit: %s\n", step.error().message.c_str());
        exitCode_ = 1;
        return false;
    }
    if (step->state == ScriptState::Quit) return false;
    if (step->state == ScriptState::WaitFrames) scriptWaitFrames_ = step->frames;
    if (step->state == ScriptState::Finished) script_.reset();  // interactive from here
    return true;
}

int Editor::finish() {
    scene_->finish();
    if (Status s = saveViewSettings(options_.settingsPath, state_.settings); !s && !options_.settingsPath.empty())
        std::fprintf(stderr, "mimicface edit: cannot save the view options: %s\n", s.message().c_str());
    if (!options_.statsPath.empty()) {
        const VkExtent2D e = scene_->extent();
        if (Status s = stats_.write(options_.statsPath,
                                    {state_.figures.device, e.width, e.height, state_.figures.computeGrid});
            !s)
            std::fprintf(stderr, "mimicface edit: cannot write the statistics: %s\n", s.message().c_str());
    }
    if (context_->validationEnabled() && context_->validation().errors > 0) {
        std::fprintf(stderr, "mimicface edit: %d validation errors; the first: %s\n", context_->validation().errors,
                     context_->validation().messages.front().c_str());
        return 1;
    }
    return exitCode_;
}

Status Editor::drawFrame(bool capture) {
    const auto start = Clock::now();
    ViewportController& viewport = state_.viewport;
    viewport.setExtent(scene_->extent());
    viewport.refreshVisiblePoints(state_);
    if (lastAdvance_.time_since_epoch().count() != 0)
        state_.expressions.advance(std::chrono::duration<double>(start - lastAdvance_).count());
    lastAdvance_ = start;
    imgui_->newFrame();
    drawPanels(state_, *this);
    viewport.handleShortcuts(state_, *this);
    viewport.handleMouse(state_, *this);
    imgui_->render();

    const std::span<const double> weights = state_.expressions.weights();
    if (scene_->morphTargetCount() == int(weights.size()))
        if (Status s = scene_->setWeights(weights); !s) message(s.message(), true);
    if (state_.settings.computePath && scene_->hasSurfaces()) updateComputeGrid();
    OverlayGeometry overlay = buildOverlay(state_.document, state_.selection, state_.settings, viewport.visiblePoints(),
                                           state_.selectedSurface, state_.selectedCurve, viewport.hoveredPoint());
    addSoftSelection(overlay, state_.document, state_.history, state_.selection);
    FrameRequest request;
    request.readPixels = capture;
    const std::optional<glm::dvec2> pick = std::exchange(depthPick_, std::nullopt);
    if (pick) request.depthAt = VkOffset2D{int(pick->x), int(pick->y)};
    request.recordInPass = [this](VkCommandBuffer cmd) { imgui_->record(cmd); };
    auto frame =
        scene_->renderFrame(editorSceneView(state_.settings, viewport, state_.selectedSurface, overlay), request);
    if (!frame) return frame.error();
    if (frame->frame == 0) return resizeTarget();  // the swapchain was out of date: nothing drawn
    if (frame->depth) {
        viewport.selectSurfaceAt(state_, *this, *pick, *frame->depth);
        loop_->requestFrames();  // the surface selected shows tinted
    }
    if (capture) captured_ = std::move(frame->image);

    state_.figures.frameMs = millisecondsSince(start);
    state_.figures.triangles = scene_->statistics().triangles;
    stats_.frameDrawn(state_.figures.frameMs, frame->frame, editTime_ ? &*editTime_ : nullptr);
    stats_.collect(scene_->pacer());
    editTime_.reset();
    const VkExtent2D size = window_->framebufferSize(), current = scene_->extent();
    if (frame->outOfDate || size.width != current.width || size.height != current.height) return resizeTarget();
    return {};
}

void Editor::updateComputeGrid() {
    const ViewSettings& s = state_.settings;
    const int grid = s.adaptiveComputeGrid
                         ? scene_->adaptiveComputeGrid(state_.viewport.pixelsPerModelUnit(), s.computeEdgePixels)
                         : std::clamp(s.computeGrid, 2, 257);
    if (grid == state_.figures.computeGrid) return;
    if (Status st = scene_->setComputeGrid(grid); !st) return message(st.message(), true);
    state_.figures.computeGrid = grid;
    log("compute grid " + std::to_string(grid) + " (" + std::to_string(scene_->computeVertexCount()) + " vertices)");
}

Status Editor::resizeTarget() {
    const VkExtent2D size = window_->framebufferSize();
    if (size.width == 0 || size.height == 0) return {};  // minimised: resized when it comes back
    if (Status s = scene_->resize(size); !s) return s;
    imgui_->targetChanged(scene_->target());
    state_.viewport.setExtent(scene_->extent());
    return {};
}

Status Editor::setView(StandardView view) {
    state_.viewport.setView(state_, view);
    return {};
}

Status Editor::zoom(double factor) {
    state_.viewport.zoom(static_cast<float>(factor));
    return {};
}

Status Editor::resize(int width, int height) {
    if (width < 64 || height < 64 || width > 8192 || height > 8192)
        return Error{"window size " + std::to_string(width) + " x " + std::to_string(height) + " is outside 64..8192"};
    window_->setSize(width, height);
    // The window system applies the size asynchronously; wait until the framebuffer follows.
    for (int i = 0; i < 200; ++i) {
        glfwPollEvents();
        const VkExtent2D e = window_->framebufferSize();
        if (int(e.width) == width && int(e.height) == height) break;
        glfwWaitEventsTimeout(0.01);
    }
    return resizeTarget();
}

Status Editor::screenshot(const std::string& path) {
    if (Status s = drawFrame(true); !s) return s;
    return writePng(path, captured_.width, captured_.height, captured_.rgba);
}

void Editor::log(const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
}

Status Editor::setExpression(const std::string& name, double weight) {
    return state_.expressions.setWeight(name, weight);
}

Status Editor::play(const std::string& path) {
    if (!state_.expressions.loaded()) return Error{"no expressions are loaded"};
    if (!path.empty())
        if (Status s = importCapture(path); !s) return s;
    state_.expressions.play();
    return {};
}

void Editor::changed(const ChangedRanges& changes) {
    if (changes.empty()) return;
    editTime_ = Clock::now();
    loop_->requestFrames();
    if (!scene_->hasSurfaces()) return;
    for (const IndexRange& r : changes.surfaces()) {
        const Surface<double>& s = state_.document.surfaces()->features[size_t(r.feature)].surface;
        const auto points = std::span(s.controlPoints).subspan(size_t(r.first), size_t(r.count));
        if (Status st = scene_->updateControlPoints(r.feature, r.first, points); !st) message(st.message(), true);
    }
}

void Editor::undo() {
    if (!state_.viewport.dragging()) report(*this, state_.history.undo());
}

void Editor::redo() {
    if (!state_.viewport.dragging()) report(*this, state_.history.redo());
}

void Editor::open(const std::string& path) {
    auto document = FaceDocument::open(path);
    if (!document) return message(document.error().message, true);
    message("opened " + path);
    state_.document = std::move(*document);
    state_.history = EditHistory(state_.document);
    if (Status s = loadFace(); !s) message(s.message(), true);
    window_->setTitle("MimicFace - " + path);
    loop_->requestFrames(FrameLoop::kFramesAfterInput);
}

void Editor::save(ModelKind kind, const std::string& path) {
    const FaceDocument& d = state_.document;
    if (Status s = state_.document.save(kind, path); !s)
        message("not saved: " + s.message(), true);
    else
        message("saved " + (kind == ModelKind::Surfaces ? d.surfacePath() : d.curvePath()));
}

void Editor::captureExpression(const std::string& name) {
    const FaceDocument& d = state_.document;
    if (!d.surfaces() || !d.genericSurfaces()) return;
    CaptureReport report;
    auto unit = mf::captureExpression(*d.genericSurfaces(), *d.surfaces(), name, &report);
    if (!unit) return message(unit.error().message, true);
    state_.expressions.capture(std::move(*unit));
    if (Status s = scene_->setMorphTargets(concatenatedDeltas(state_.expressions.units())); !s)
        message(s.message(), true);
    // The pose is now the unit: the face goes back to neutral (one undo step) and shows the unit at 1.
    if (auto c = state_.history.resetAllToGeneric()) changed(*c);
    message("captured '" + name + "': " + std::to_string(report.moved) + " control points moved");
}

void Editor::importLiveLink(const std::string& path) {
    if (Status s = importCapture(path); !s) message(s.message(), true);
}

Status Editor::importCapture(const std::string& path) {
    auto capture = state_.expressions.importLiveLink(path);
    if (!capture) return capture.error();
    message(path + ": " + std::to_string(capture->frames) + " frames at " + std::to_string(int(capture->frameRate)) +
            " fps, " + std::to_string(capture->clampedValues) + " values clamped, " +
            std::to_string(capture->unknownColumns.size()) + " unknown columns, " +
            std::to_string(state_.expressions.binding().unboundTracks().size()) + " tracks without a unit");
    log(state_.message);
    return {};
}

void Editor::saveExpressions() {
    const ExpressionSession& e = state_.expressions;
    if (!state_.document.surfaces()) return;
    if (Status s = writeExpressions(e.unitsPath(), e.units(), *state_.document.surfaces()); !s)
        message(s.message(), true);
    else
        message("saved " + e.unitsPath());
}

void Editor::message(std::string text, bool error) {
    state_.message = std::move(text);
    state_.messageIsError = error;
    if (error) std::fprintf(stderr, "mimicface edit: %s\n", state_.message.c_str());
}

}  // namespace mf
