#include "ui/editor/viewport.h"

#include "ui/editor/editor_state.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "core/nurbs/surface.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <limits>

namespace mf {
namespace {

constexpr float kOrbitDegreesPerPixel = 0.3f;
constexpr double kDragThresholdPixels = 3.0;
constexpr int kSurfacePickSamples = 24;  // per direction, for the nearest surface to a picked point
constexpr double kRadiusStep = 1.1;      // the soft selection radius per wheel notch or key press

View engineView(StandardView view) {
    switch (view) {
        case StandardView::Front:
            return View::Front;
        case StandardView::Left:
            return View::Left;
        case StandardView::Right:
            return View::Right;
        case StandardView::Top:
            return View::Top;
        case StandardView::ThreeQuarter:
            return View::ThreeQuarter;
    }
    return View::Front;
}

AxisConstraint axisFromKeys(const ImGuiIO& io) {
    if (io.KeysDown[GLFW_KEY_X]) return AxisConstraint::X;
    if (io.KeysDown[GLFW_KEY_Y]) return AxisConstraint::Y;
    if (io.KeysDown[GLFW_KEY_Z]) return AxisConstraint::Z;
    return AxisConstraint::None;
}

glm::dvec2 cursorPixels(const ImGuiIO& io) {
    return glm::dvec2(io.MousePos.x * io.DisplayFramebufferScale.x, io.MousePos.y * io.DisplayFramebufferScale.y);
}

}  // namespace

void ViewportController::reset() {
    drag_.reset();
    hoveredPoint_ = pressPoint_ = -1;
    boxSelecting_ = false;
}

float ViewportController::aspect() const {
    return float(extent_.width) / float(std::max(extent_.height, 1u));
}

glm::mat4 ViewportController::modelMatrix() const {
    return glm::scale(glm::translate(glm::mat4(1.0f), modelOffset), glm::vec3(modelScale));
}

ViewTransform ViewportController::viewTransform() const {
    const glm::dmat4 viewProjection(camera_.camera(aspect()).viewProjection() * modelMatrix());
    return ViewTransform(viewProjection, Viewport{0, 0, double(extent_.width), double(extent_.height)});
}

Camera ViewportController::sceneCamera() const {
    Camera c = camera_.camera(aspect());
    c.view = c.view * modelMatrix();
    c.eye = glm::vec3(glm::inverse(c.view)[3]);
    return c;
}

double ViewportController::pixelsPerModelUnit() const {
    return pixelsPerUnit(camera_.camera(aspect()), camera_.target(), float(extent_.height)) * modelScale;
}

bool ViewportController::pickable(const EditorState& state, int logical) const {
    return state.settings.showControlPoints && logical >= 0 && size_t(logical) < visiblePoints_.size() &&
           visiblePoints_[size_t(logical)];
}

void ViewportController::refreshVisiblePoints(const EditorState& state) {
    // Edits act on the neutral face: while expressions pose it, its control points would float
    // off the drawn surface, so they are hidden and cannot be picked.
    // With no feature selected, the curve model's points are shown: with the generic face's
    // harmonised knots they are every seam's points, the handles that move curves and both
    // neighbours together; all of the surfaces' thousands of points would hide the face. A model
    // without curves shows every point.
    const FaceDocument& document = state.document;
    const bool posed = state.expressions.posed();
    const bool none = state.selectedSurface < 0 && state.selectedCurve < 0;
    const bool curvesOnly = none && document.curves() && !document.curves()->features.empty();
    visiblePoints_.assign(size_t(document.logicalCount()), none && !curvesOnly && !posed);
    if ((none && !curvesOnly) || posed) return;
    auto show = [&](ModelKind kind, int feature) {
        for (int l : document.logicalPointsOf(kind, feature)) visiblePoints_[size_t(l)] = 1;
    };
    if (curvesOnly)
        for (const CurveFeature& f : document.curves()->features) show(ModelKind::Curves, f.id);
    else
        show(state.selectedSurface >= 0 ? ModelKind::Surfaces : ModelKind::Curves,
             state.selectedSurface >= 0 ? state.selectedSurface : state.selectedCurve);
}

std::optional<int> ViewportController::pointUnderCursor(const EditorState& state, const glm::dvec2& cursor) const {
    const auto all = state.document.logicalPositions();
    std::vector<int> indices;
    std::vector<glm::dvec3> positions;
    for (int l = 0; l < int(all.size()); ++l)
        if (pickable(state, l)) indices.push_back(l), positions.push_back(all[size_t(l)]);
    const std::optional<int> picked = pickNearestPoint(viewTransform(), cursor, positions, kPickRadius);
    if (!picked) return std::nullopt;
    return indices[size_t(*picked)];
}

// A drag owns the mouse until the button is released, panels or not.
void ViewportController::dragInput(EditorState& state, EditorCommands& commands, const glm::dvec2& cursor) {
    ImGuiIO& io = ImGui::GetIO();
    if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) {
        commands.changed(drag_->cancel());
        drag_.reset();
        commands.message("drag cancelled");
        return;
    }
    if (const AxisConstraint axis = axisFromKeys(io); axis != drag_->axis())
        if (auto changes = drag_->setAxis(axis)) commands.changed(*changes);
    // The soft selection's radius: the wheel, and PageUp/PageDown, while dragging.
    if (io.MouseWheel != 0.0f) scaleSoftRadius(state, commands, std::pow(kRadiusStep, double(io.MouseWheel)));
    if (ImGui::IsKeyPressed(GLFW_KEY_PAGE_UP)) scaleSoftRadius(state, commands, kRadiusStep);
    if (ImGui::IsKeyPressed(GLFW_KEY_PAGE_DOWN)) scaleSoftRadius(state, commands, 1 / kRadiusStep);
    report(commands, drag_->moveTo(cursor));
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        commands.changed(drag_->end());
        drag_.reset();
        commands.message(state.history.undoDescription());
    }
}

void ViewportController::handleMouse(EditorState& state, EditorCommands& commands) {
    ImGuiIO& io = ImGui::GetIO();
    const glm::dvec2 cursor = cursorPixels(io);
    if (drag_) return dragInput(state, commands, cursor);
    if (io.WantCaptureMouse) {
        hoveredPoint_ = -1;
        boxSelecting_ = false;
        return;
    }
    FaceDocument& document = state.document;
    Selection& selection = state.selection;
    const std::optional<int> hovered = pointUnderCursor(state, cursor);
    hoveredPoint_ = hovered.value_or(-1);

    if (io.MouseWheel != 0.0f) {
        if (io.KeyShift && hovered)
            adjustWeight(state, commands, *hovered, std::pow(1.1, double(io.MouseWheel)));
        else
            camera_.zoom(std::pow(1.15f, io.MouseWheel));
    }
    const glm::vec2 delta(io.MouseDelta.x * io.DisplayFramebufferScale.x,
                          io.MouseDelta.y * io.DisplayFramebufferScale.y);
    if (ImGui::IsMouseDown(ImGuiMouseButton_Right) && !io.KeyShift)
        camera_.orbit(-delta.x * kOrbitDegreesPerPixel, delta.y * kOrbitDegreesPerPixel);
    if (ImGui::IsMouseDown(ImGuiMouseButton_Middle) || (ImGui::IsMouseDown(ImGuiMouseButton_Right) && io.KeyShift))
        camera_.pan(delta, float(extent_.height));

    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        pressCursor_ = cursor;
        pressPoint_ = hovered.value_or(-1);
        boxSelecting_ = !hovered;
        boxStart_ = cursor;
        if (hovered) {
            if (io.KeyShift)
                (void)selection.toggleLogical(document, *hovered);
            else if (!selection.containsLogical(*hovered))
                (void)selection.selectLogical(document, *hovered);
        }
    }
    if (ImGui::IsMouseDown(ImGuiMouseButton_Left) && pressPoint_ >= 0 && selection.containsLogical(pressPoint_) &&
        glm::length(cursor - pressCursor_) > kDragThresholdPixels) {
        auto drag = PointDrag::begin(state.history, selection.logicalPoints(), pressPoint_, viewTransform(),
                                     pressCursor_, axisFromKeys(io));
        pressPoint_ = -1;
        if (!drag) {
            commands.message(drag.error().message, true);
            return;
        }
        drag_.emplace(std::move(*drag));
        if (auto changes = drag_->moveTo(cursor)) commands.changed(*changes);
        return;
    }
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left)) {
        if (boxSelecting_ && glm::length(cursor - boxStart_) > kDragThresholdPixels) {
            const auto positions = document.logicalPositions();
            if (!io.KeyShift) selection.clear();
            for (int l : pointsInRectangle(viewTransform(), boxStart_, cursor, positions))
                if (pickable(state, l)) (void)selection.addLogical(document, l);
            commands.message(std::to_string(selection.size()) + " control points selected");
        } else if (boxSelecting_) {
            if (!io.KeyShift) selection.clear();
            commands.pickSurface(cursor);  // the surface under the cursor, from this frame's depth buffer
        }
        boxSelecting_ = false;
        pressPoint_ = -1;
    }
    if (boxSelecting_ && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        const ImVec2 a(float(boxStart_.x / io.DisplayFramebufferScale.x),
                       float(boxStart_.y / io.DisplayFramebufferScale.y));
        ImGui::GetForegroundDrawList()->AddRect(a, io.MousePos, IM_COL32(255, 220, 0, 255));
    }
}

void ViewportController::selectSurfaceAt(EditorState& state, EditorCommands& commands, const glm::dvec2& pixel,
                                         float depth) const {
    const FaceDocument& document = state.document;
    if (depth >= 1.0f || !document.surfaces()) {
        state.selectedSurface = -1;
        return;
    }
    // Eq. 6.3: the picked pixel's centre and depth, mapped back through (projection x model-view)^-1.
    const glm::dvec2 centre = glm::floor(pixel) + 0.5;
    const glm::dvec3 world = viewTransform().unproject(ScreenPoint{centre, double(depth)});
    double best = std::numeric_limits<double>::infinity();
    for (const SurfaceFeature& f : document.surfaces()->features) {
        const Surface<double>& s = f.surface;
        const double u0 = s.knotsU[size_t(s.degreeU)], u1 = s.uEnd();
        const double v0 = s.knotsV[size_t(s.degreeV)], v1 = s.vEnd();
        for (int i = 0; i <= kSurfacePickSamples; ++i)
            for (int j = 0; j <= kSurfacePickSamples; ++j) {
                const double u = u0 + (u1 - u0) * i / kSurfacePickSamples, v = v0 + (v1 - v0) * j / kSurfacePickSamples;
                const double d = glm::length(surfacePoint(s, u, v) - world);
                if (d < best) best = d, state.selectedSurface = f.id;
            }
    }
    state.selectedCurve = -1;
    commands.message("surface " + std::to_string(state.selectedSurface) + " " +
                     document.surfaces()->features[size_t(state.selectedSurface)].description);
}

void ViewportController::scaleSoftRadius(EditorState& state, EditorCommands& commands, double factor) const {
    const double radius = state.history.softSelection().radius * factor;
    report(commands, state.history.setDragRadius(radius));
    commands.message("soft selection radius " + std::to_string(state.history.softSelection().radius).substr(0, 5) +
                     " cm");
}

void ViewportController::adjustWeight(EditorState& state, EditorCommands& commands, int logical, double factor) const {
    const double weight = state.document.weight(logical) * factor;
    const int points[1] = {logical};
    if (auto changes = state.history.setWeight(points, weight)) {
        commands.changed(*changes);
        commands.message("weight " + std::to_string(weight));
    } else {
        commands.message(changes.error().message, true);
    }
}

void ViewportController::setView(const EditorState& state, StandardView view) {
    glm::vec3 lo, hi;
    boundingBox(state.document.logicalPositions(), lo, hi);
    camera_.frame(lo, hi, engineView(view));
}

void ViewportController::frameSelection(const EditorState& state) {
    const FaceDocument& document = state.document;
    std::vector<glm::dvec3> points;
    if (!state.selection.empty())
        for (int l : state.selection.logicalPoints()) points.push_back(document.position(l));
    else if (state.selectedSurface >= 0 || state.selectedCurve >= 0)
        for (int l : state.selectedSurface >= 0 ? document.logicalPointsOf(ModelKind::Surfaces, state.selectedSurface)
                                                : document.logicalPointsOf(ModelKind::Curves, state.selectedCurve))
            points.push_back(document.position(l));
    if (points.size() < 2) points = document.logicalPositions();
    glm::vec3 lo, hi;
    if (boundingBox(points, lo, hi)) camera_.frameAll(lo, hi);
}

void ViewportController::handleShortcuts(EditorState& state, EditorCommands& commands) {
    ImGuiIO& io = ImGui::GetIO();
    if (io.WantCaptureKeyboard || drag_) return;
    auto pressed = [](int key) { return ImGui::IsKeyPressed(key); };
    const FaceDocument& document = state.document;
    if (io.KeyCtrl) {
        if (pressed(GLFW_KEY_Z) && !io.KeyShift) commands.undo();
        if (pressed(GLFW_KEY_Y) || (pressed(GLFW_KEY_Z) && io.KeyShift)) commands.redo();
        if (pressed(GLFW_KEY_S)) {
            if (document.has(ModelKind::Surfaces)) commands.save(ModelKind::Surfaces, {});
            if (document.has(ModelKind::Curves) && document.dirty(ModelKind::Curves))
                commands.save(ModelKind::Curves, {});
        }
        if (pressed(GLFW_KEY_O))
            state.panels.showFileDialog = true, state.panels.fileAction = PanelState::FileAction::Open;
        if (pressed(GLFW_KEY_Q)) commands.requestExit();
        return;
    }
    const struct {
        int key;
        StandardView view;
    } views[] = {{GLFW_KEY_1, StandardView::Front},
                 {GLFW_KEY_2, StandardView::Left},
                 {GLFW_KEY_3, StandardView::Right},
                 {GLFW_KEY_4, StandardView::Top},
                 {GLFW_KEY_5, StandardView::ThreeQuarter}};
    for (const auto& v : views)
        if (pressed(v.key)) setView(state, v.view);
    if (pressed(GLFW_KEY_F)) frameSelection(state);
    if (pressed(GLFW_KEY_M)) state.history.setMirrorEnabled(!state.history.mirrorEnabled());
    if (pressed(GLFW_KEY_O)) {
        SoftSelection soft = state.history.softSelection();
        soft.enabled = !soft.enabled;
        (void)state.history.setSoftSelection(soft);
        commands.message(soft.enabled ? "soft selection on" : "soft selection off");
    }
    if (pressed(GLFW_KEY_PAGE_UP) || pressed(GLFW_KEY_PAGE_DOWN))
        scaleSoftRadius(state, commands, pressed(GLFW_KEY_PAGE_UP) ? kRadiusStep : 1 / kRadiusStep);
    if (pressed(GLFW_KEY_ESCAPE)) state.selection.clear(), state.selectedSurface = state.selectedCurve = -1;
    const float step = io.KeyShift ? 1.0f : 5.0f;
    if (io.KeyShift) {
        const float pan = 20.0f, height = float(extent_.height);
        if (pressed(GLFW_KEY_LEFT)) camera_.pan({-pan, 0}, height);
        if (pressed(GLFW_KEY_RIGHT)) camera_.pan({pan, 0}, height);
        if (pressed(GLFW_KEY_UP)) camera_.pan({0, -pan}, height);
        if (pressed(GLFW_KEY_DOWN)) camera_.pan({0, pan}, height);
    } else {
        if (pressed(GLFW_KEY_LEFT)) camera_.orbit(step, 0);
        if (pressed(GLFW_KEY_RIGHT)) camera_.orbit(-step, 0);
        if (pressed(GLFW_KEY_UP)) camera_.orbit(0, step);
        if (pressed(GLFW_KEY_DOWN)) camera_.orbit(0, -step);
    }
    if (pressed(GLFW_KEY_EQUAL) || pressed(GLFW_KEY_KP_ADD)) camera_.zoom(1.15f);
    if (pressed(GLFW_KEY_MINUS) || pressed(GLFW_KEY_KP_SUBTRACT)) camera_.zoom(1 / 1.15f);
    // [ and ]: the weight of the point under the cursor, else of the active selected point.
    const Selection& selection = state.selection;
    const int target = hoveredPoint_ >= 0 ? hoveredPoint_ : selection.active() ? selection.active()->logical : -1;
    if (target >= 0 && pressed(GLFW_KEY_RIGHT_BRACKET)) adjustWeight(state, commands, target, 1.1);
    if (target >= 0 && pressed(GLFW_KEY_LEFT_BRACKET)) adjustWeight(state, commands, target, 1 / 1.1);
}

}  // namespace mf
