#include "ui/editor/panels.h"

#include "ui/editor/shape_panel.h"

#include <imgui.h>

#include "core/model/feature_ids.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace mf {
namespace {

constexpr float kSidePanelWidth = 300.0f;
constexpr ImGuiWindowFlags kPanelFlags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                         ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings;

std::string lowerExtension(const std::filesystem::path& p) {
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return e;
}

void drawMenuBar(EditorState& state, EditorCommands& commands) {
    if (!ImGui::BeginMainMenuBar()) return;
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("Open face model...", "Ctrl+O"))
            state.panels.showFileDialog = true, state.panels.fileAction = PanelState::FileAction::Open;
        if (ImGui::MenuItem("Save surface model", "Ctrl+S", false, state.document.has(ModelKind::Surfaces)))
            commands.save(ModelKind::Surfaces, {});
        if (ImGui::MenuItem("Save curve model", nullptr, false, state.document.has(ModelKind::Curves)))
            commands.save(ModelKind::Curves, {});
        if (ImGui::MenuItem("Save surface model as...", nullptr, false, state.document.has(ModelKind::Surfaces)))
            state.panels.showFileDialog = true, state.panels.fileAction = PanelState::FileAction::SaveSurfaces;
        if (ImGui::MenuItem("Save curve model as...", nullptr, false, state.document.has(ModelKind::Curves)))
            state.panels.showFileDialog = true, state.panels.fileAction = PanelState::FileAction::SaveCurves;
        ImGui::Separator();
        if (ImGui::MenuItem("Exit", "Ctrl+Q")) commands.requestExit();
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        const std::string undoLabel = "Undo " + state.history.undoDescription();
        const std::string redoLabel = "Redo " + state.history.redoDescription();
        if (ImGui::MenuItem(undoLabel.c_str(), "Ctrl+Z", false, state.history.canUndo())) commands.undo();
        if (ImGui::MenuItem(redoLabel.c_str(), "Ctrl+Y", false, state.history.canRedo())) commands.redo();
        bool mirror = state.history.mirrorEnabled();
        if (ImGui::MenuItem("Mirror editing", "M", &mirror)) state.history.setMirrorEnabled(mirror);
        ImGui::Separator();
        if (ImGui::MenuItem("Reset selected points to generic", nullptr, false, !state.selection.empty()))
            report(commands, state.history.resetToGeneric(state.selection.logicalPoints()));
        if (ImGui::MenuItem("Reset selected feature to generic", nullptr, false,
                            state.selectedSurface >= 0 || state.selectedCurve >= 0)) {
            auto c = state.selectedSurface >= 0
                         ? state.history.resetFeatureToGeneric(ModelKind::Surfaces, state.selectedSurface)
                         : state.history.resetFeatureToGeneric(ModelKind::Curves, state.selectedCurve);
            report(commands, c);
        }
        if (ImGui::MenuItem("Reset whole face to generic")) report(commands, state.history.resetAllToGeneric());
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
        const struct {
            const char* label;
            const char* key;
            StandardView view;
        } views[] = {{"Front", "1", StandardView::Front},
                     {"Left", "2", StandardView::Left},
                     {"Right", "3", StandardView::Right},
                     {"Top", "4", StandardView::Top},
                     {"Three-quarter", "5", StandardView::ThreeQuarter}};
        for (const auto& v : views)
            if (ImGui::MenuItem(v.label, v.key)) state.viewport.setView(state, v.view);
        if (ImGui::MenuItem("Frame selection / all", "F")) state.viewport.frameSelection(state);
        ImGui::Separator();
        ImGui::MenuItem("Surface model", nullptr, &state.settings.showSurfaces);
        ImGui::MenuItem("Curve model", nullptr, &state.settings.showCurves);
        ImGui::MenuItem("Control net", nullptr, &state.settings.showControlNet);
        ImGui::MenuItem("Control points", nullptr, &state.settings.showControlPoints);
        ImGui::MenuItem("Axes", nullptr, &state.settings.showAxes);
        ImGui::MenuItem("Wireframe", nullptr, &state.settings.wireframe);
        ImGui::MenuItem("Lighting", nullptr, &state.settings.lighting);
        ImGui::MenuItem("2D view", nullptr, &state.settings.showInset);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Move")) {
        ImGui::DragFloat3("offset", &state.viewport.modelOffset.x, 0.05f);
        ImGui::DragFloat("scale", &state.viewport.modelScale, 0.005f, 0.1f, 10.0f);
        if (ImGui::MenuItem("Reset move")) state.viewport.modelOffset = glm::vec3(0), state.viewport.modelScale = 1.0f;
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Help")) {
        if (ImGui::MenuItem("About")) state.panels.showAbout = true;
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
}

// Soft selection (O toggles it; PageUp/PageDown and the wheel while dragging change the radius).
void drawSoftSelection(EditorState& state) {
    SoftSelection soft = state.history.softSelection();
    bool changed = ImGui::Checkbox("Soft selection (O)", &soft.enabled);
    if (!soft.enabled) {
        if (changed) (void)state.history.setSoftSelection(soft);
        return;
    }
    changed |= ImGui::InputDouble("Radius cm", &soft.radius, 0.1, 1.0, "%.2f");
    soft.radius = std::max(soft.radius, 0.05);
    int falloff = static_cast<int>(soft.falloff);
    const char* names[std::size(kFalloffs)];
    for (size_t k = 0; k < std::size(kFalloffs); ++k) names[k] = falloffName(kFalloffs[k]);
    if (ImGui::Combo("Falloff", &falloff, names, int(std::size(names)))) changed = true;
    soft.falloff = kFalloffs[size_t(falloff)];
    changed |= ImGui::Checkbox("Cross the mouth line and eye openings", &soft.crossesCreases);
    if (changed) (void)state.history.setSoftSelection(soft);
}

void drawInspectorPanel(EditorState& state, EditorCommands& commands) {
    ImGui::TextUnformatted("Inspector");
    ImGui::Separator();
    const SelectedPoint* active = state.selection.active();
    if (!active) {
        ImGui::TextDisabled("Click a control point to edit it.");
        drawSoftSelection(state);
        return;
    }
    ImGui::Text("%s", describe(active->ref).c_str());
    const int copies = static_cast<int>(state.document.copies(active->logical).size());
    if (copies > 1) ImGui::TextDisabled("shared by %d features (one logical point)", copies);
    if (state.selection.size() > 1) ImGui::Text("%d points selected", state.selection.size());
    const int mirror = state.document.mirrorMap().mirrorOf(active->logical);
    ImGui::TextDisabled("mirror: %s", mirror < 0 ? "none" : mirror == active->logical ? "on the plane" : "paired");

    // The document's up-down boxes: drag fields with step buttons; each change is one undo step.
    glm::dvec3 p = state.document.position(active->logical);
    double weight = state.document.weight(active->logical);
    const double step = 0.01, fastStep = 0.1;
    bool moved = false;
    moved |= ImGui::InputScalar("X", ImGuiDataType_Double, &p.x, &step, &fastStep, "%.5f");
    moved |= ImGui::InputScalar("Y", ImGuiDataType_Double, &p.y, &step, &fastStep, "%.5f");
    moved |= ImGui::InputScalar("Z", ImGuiDataType_Double, &p.z, &step, &fastStep, "%.5f");
    if (moved) report(commands, state.history.setPosition(active->logical, p));
    const double weightStep = 0.05;
    if (ImGui::InputScalar("Weight", ImGuiDataType_Double, &weight, &weightStep, &weightStep, "%.5f")) {
        const int points[1] = {active->logical};
        report(commands, state.history.setWeight(points, weight));
    }
    if (ImGui::Button("Reset point to generic"))
        report(commands, state.history.resetToGeneric(state.selection.logicalPoints()));
    drawSoftSelection(state);
}

void drawFeaturesPanel(EditorState& state, EditorCommands& commands) {
    const ImGuiIO& io = ImGui::GetIO();
    const float top = ImGui::GetFrameHeight();
    ImGui::SetNextWindowPos(ImVec2(0, top));
    ImGui::SetNextWindowSize(ImVec2(kSidePanelWidth, io.DisplaySize.y - top - ImGui::GetFrameHeight()));
    if (!ImGui::Begin("Features", nullptr, kPanelFlags)) {
        ImGui::End();
        return;
    }
    auto select = [&state](ModelKind kind, int id) {
        state.selectedSurface = kind == ModelKind::Surfaces ? id : -1;
        state.selectedCurve = kind == ModelKind::Curves ? id : -1;
        state.selection.clear();
        state.viewport.frameSelection(state);  // on the feature
    };
    ImGui::BeginChild("tree", ImVec2(0, ImGui::GetContentRegionAvail().y * 0.55f), true);
    if (state.document.surfaces() && ImGui::TreeNodeEx("Surfaces", ImGuiTreeNodeFlags_DefaultOpen)) {
        for (const SurfaceFeature& f : state.document.surfaces()->features) {
            const std::string label = std::to_string(f.id) + " " + std::string(featureName(f.id));
            if (ImGui::Selectable(label.c_str(), state.selectedSurface == f.id)) select(ModelKind::Surfaces, f.id);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", f.description.c_str());
        }
        ImGui::TreePop();
    }
    if (state.document.curves() && ImGui::TreeNodeEx("Curves", ImGuiTreeNodeFlags_DefaultOpen)) {
        for (const CurveFeature& f : state.document.curves()->features) {
            const std::string label = std::to_string(f.id) + " " + std::string(featureName(f.id));
            if (ImGui::Selectable(label.c_str(), state.selectedCurve == f.id)) select(ModelKind::Curves, f.id);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", f.description.c_str());
        }
        ImGui::TreePop();
    }
    ImGui::EndChild();
    drawInspectorPanel(state, commands);
    ImGui::End();
}

void drawViewPanel(EditorState& state) {
    const ImGuiIO& io = ImGui::GetIO();
    const float top = ImGui::GetFrameHeight();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - kSidePanelWidth, top));
    ImGui::SetNextWindowSize(ImVec2(kSidePanelWidth, 0));
    if (!ImGui::Begin("View options", nullptr, kPanelFlags | ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        return;
    }
    ViewSettings& s = state.settings;
    ImGui::Checkbox("Surfaces", &s.showSurfaces);
    ImGui::SameLine();
    ImGui::Checkbox("Curves", &s.showCurves);
    ImGui::Checkbox("Control net", &s.showControlNet);
    ImGui::SameLine();
    ImGui::Checkbox("Points", &s.showControlPoints);
    ImGui::Checkbox("Axes", &s.showAxes);
    ImGui::SameLine();
    ImGui::Checkbox("Wireframe", &s.wireframe);
    bool mirror = state.history.mirrorEnabled();
    if (ImGui::Checkbox("Mirror editing (M)", &mirror)) state.history.setMirrorEnabled(mirror);
    if (ImGui::CollapsingHeader("Lighting")) {
        ImGui::Checkbox("Lighting on", &s.lighting);
        ImGui::SliderFloat("Ambient", &s.ambient, 0.0f, 1.0f);
        ImGui::SliderFloat("Diffuse", &s.diffuse, 0.0f, 1.0f);
        ImGui::SliderFloat("Specular", &s.specular, 0.0f, 1.0f);
    }
    if (ImGui::CollapsingHeader("Tessellation")) {
        ImGui::Checkbox("Compute path (evaluated grid)", &s.computePath);
        if (s.computePath) {
            ImGui::Checkbox("Adaptive grid", &s.adaptiveComputeGrid);
            if (s.adaptiveComputeGrid)
                ImGui::SliderFloat("Sample pixels", &s.computeEdgePixels, 2.0f, 32.0f);
            else
                ImGui::SliderInt("Grid", &s.computeGrid, 9, 129);
            const int grid = state.figures.computeGrid;
            ImGui::Text("grid %d: about %d x %d vertices per surface", grid, grid, grid);
        }
        ImGui::Checkbox("Adaptive", &s.adaptiveTessellation);
        if (s.adaptiveTessellation)
            ImGui::SliderFloat("Edge pixels", &s.targetEdgePixels, 2.0f, 64.0f);
        else
            ImGui::SliderInt("Level", &s.fixedLevel, 1, 64);
    }
    if (ImGui::CollapsingHeader("Style")) {
        ImGui::SliderFloat("Point size", &s.pointSize, 1.0f, 16.0f);
        ImGui::SliderFloat("Line width", &s.lineWidth, 1.0f, 8.0f);
        ImGui::ColorEdit3("Surface", &s.surfaceColour.x);
        ImGui::ColorEdit3("Curves", &s.curveColour.x);
        ImGui::ColorEdit3("Net", &s.netColour.x);
        ImGui::ColorEdit3("Points", &s.pointColour.x);
    }
    state.panels.rightColumnBottom = ImGui::GetWindowPos().y + ImGui::GetWindowSize().y;
    ImGui::End();
}

void drawStatusBar(const EditorState& state) {
    const ImGuiIO& io = ImGui::GetIO();
    const float height = ImGui::GetFrameHeight();
    ImGui::SetNextWindowPos(ImVec2(0, io.DisplaySize.y - height));
    ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, height));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6, 2));
    if (ImGui::Begin("Status", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar)) {
        const std::string selection =
            state.selection.active()
                ? describe(state.selection.active()->ref) +
                      (state.selection.size() > 1 ? " +" + std::to_string(state.selection.size() - 1) : "")
            : state.selectedSurface >= 0 ? "surface " + std::to_string(state.selectedSurface)
            : state.selectedCurve >= 0   ? "curve " + std::to_string(state.selectedCurve)
                                         : "nothing selected";
        ImGui::Text("%s | %.1f ms | %llu triangles | %s%s | %s%s", state.figures.device.c_str(), state.figures.frameMs,
                    static_cast<unsigned long long>(state.figures.triangles), selection.c_str(),
                    state.document.dirty() ? " | modified" : "",
                    state.history.mirrorEnabled() ? "mirror on" : "mirror off",
                    state.expressions.posed() ? " | posed: points hidden, zero the expressions to edit" : "");
        if (!state.message.empty()) {
            ImGui::SameLine();
            ImGui::TextColored(state.messageIsError ? ImVec4(1, 0.4f, 0.4f, 1) : ImVec4(0.7f, 0.9f, 0.7f, 1), "| %s",
                               state.message.c_str());
        }
    }
    ImGui::End();
    ImGui::PopStyleVar();
}

void drawInset(EditorState& state) {
    // The document's small 2D window: the control nets projected on XOY, YOZ or ZOX.
    const ImGuiIO& io = ImGui::GetIO();
    const ImVec2 size(kSidePanelWidth, 260);
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - size.x, io.DisplaySize.y - size.y - ImGui::GetFrameHeight()),
                            ImGuiCond_Always);
    ImGui::SetNextWindowSize(size);
    if (!ImGui::Begin("2D view", nullptr, kPanelFlags)) {
        ImGui::End();
        return;
    }
    ImGui::Combo("plane", &state.settings.insetPlane, "XOY\0YOZ\0ZOX\0");
    const int plane = std::clamp(state.settings.insetPlane, 0, 2);
    auto project = [plane](const glm::dvec3& p) {
        return plane == 0 ? glm::dvec2(p.x, -p.y) : plane == 1 ? glm::dvec2(p.z, -p.y) : glm::dvec2(p.x, p.z);
    };
    const auto positions = state.document.logicalPositions();
    glm::dvec2 lo(1e300), hi(-1e300);
    for (const glm::dvec3& p : positions) lo = glm::min(lo, project(p)), hi = glm::max(hi, project(p));
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 area = ImGui::GetContentRegionAvail();
    const double scale = std::min(area.x / std::max(hi.x - lo.x, 1e-9), area.y / std::max(hi.y - lo.y, 1e-9)) * 0.95;
    auto toScreen = [&](const glm::dvec3& p) {
        const glm::dvec2 q = (project(p) - lo) * scale;
        return ImVec2(origin.x + float(q.x), origin.y + float(q.y));
    };
    // Each surface's outline (its boundary rows and columns of control points), and the selected
    // surface's whole net: a few hundred lines, cheap enough to draw every frame.
    ImDrawList* draw = ImGui::GetWindowDrawList();
    auto polyline = [&](const Surface<double>& s, int i0, int j0, int di, int dj, int count, ImU32 colour) {
        for (int k = 0; k + 1 < count; ++k)
            draw->AddLine(toScreen(cartesian(s.at(i0 + k * di, j0 + k * dj))),
                          toScreen(cartesian(s.at(i0 + (k + 1) * di, j0 + (k + 1) * dj))), colour);
    };
    if (state.document.surfaces())
        for (const SurfaceFeature& f : state.document.surfaces()->features) {
            const Surface<double>& s = f.surface;
            const bool selected = f.id == state.selectedSurface;
            const ImU32 colour = selected ? IM_COL32(80, 140, 255, 255) : IM_COL32(170, 170, 170, 200);
            const int rows = selected ? s.rows : 2, cols = selected ? s.cols : 2;
            for (int r = 0; r < rows; ++r)
                polyline(s, r * (s.rows - 1) / std::max(rows - 1, 1), 0, 0, 1, s.cols, colour);
            for (int c = 0; c < cols; ++c)
                polyline(s, 0, c * (s.cols - 1) / std::max(cols - 1, 1), 1, 0, s.rows, colour);
        }
    for (int l : state.selection.logicalPoints())
        draw->AddCircleFilled(toScreen(state.document.position(l)), 3.0f, IM_COL32(255, 220, 0, 255));
    ImGui::End();
}

void drawFileDialog(EditorState& state, EditorCommands& commands) {
    PanelState& panels = state.panels;
    const PanelState::FileAction action = panels.fileAction;
    if (panels.showFileDialog) {
        ImGui::OpenPopup("File");
        panels.showFileDialog = false;
        if (panels.filePath.empty())
            panels.filePath = action == PanelState::FileAction::SaveCurves ? state.document.curvePath()
                                                                           : state.document.surfacePath();
    }
    if (!ImGui::BeginPopupModal("File", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    const char* title = action == PanelState::FileAction::Open           ? "Open a face model (.zsm or .zcm)"
                        : action == PanelState::FileAction::SaveSurfaces ? "Save the surface model as (.zsm)"
                                                                         : "Save the curve model as (.zcm)";
    ImGui::TextUnformatted(title);
    inputText("path", panels.filePath, 520);
    // The folder's face models, to pick from.
    std::error_code error;
    std::filesystem::path folder = std::filesystem::path(panels.filePath).parent_path();
    if (folder.empty()) folder = ".";
    ImGui::BeginChild("files", ImVec2(520, 200), true);
    if (std::filesystem::is_directory(folder, error))
        for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
            const std::string ext = lowerExtension(entry.path());
            if (entry.is_directory(error) || ext == ".zsm" || ext == ".zcm") {
                const std::string name = entry.path().filename().string() + (entry.is_directory(error) ? "/" : "");
                if (ImGui::Selectable(name.c_str()))
                    panels.filePath = (entry.path() / (entry.is_directory(error) ? "" : "")).string();
            }
        }
    ImGui::EndChild();
    const bool mustConfirm = action == PanelState::FileAction::Open && state.document.dirty();
    if (mustConfirm) ImGui::Checkbox("Discard the unsaved changes of the open face", &panels.discardChanges);
    ImGui::BeginDisabled(mustConfirm && !panels.discardChanges);
    const bool confirm = ImGui::Button(action == PanelState::FileAction::Open ? "Open" : "Save");
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    if (confirm) {
        panels.discardChanges = false;
        if (action == PanelState::FileAction::Open) commands.open(panels.filePath);
        if (action == PanelState::FileAction::SaveSurfaces) commands.save(ModelKind::Surfaces, panels.filePath);
        if (action == PanelState::FileAction::SaveCurves) commands.save(ModelKind::Curves, panels.filePath);
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

void drawQuitDialog(EditorState& state, EditorCommands& commands) {
    if (state.panels.showQuitDialog) {
        ImGui::OpenPopup("Unsaved changes");
        state.panels.showQuitDialog = false;
    }
    if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::TextUnformatted("The face has unsaved changes.");
    if (ImGui::Button("Save and exit")) {
        const bool saved = state.document.saveAll().ok();
        if (saved)
            commands.quit();
        else
            commands.message("save failed: nothing was lost, the editor stays open", true);
        ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Exit without saving")) commands.quit();
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

}  // namespace

bool inputText(const char* label, std::string& text, float width) {
    char buffer[1024];
    std::snprintf(buffer, sizeof buffer, "%s", text.c_str());
    ImGui::SetNextItemWidth(width);
    if (!ImGui::InputText(label, buffer, sizeof buffer)) return false;
    text = buffer;
    return true;
}

void drawPanels(EditorState& state, EditorCommands& commands) {
    drawMenuBar(state, commands);
    drawFeaturesPanel(state, commands);
    drawViewPanel(state);
    drawStatusBar(state);
    drawExpressionsPanel(state, commands);
    drawShapePanel(state, commands);
    if (state.settings.showInset) drawInset(state);
    drawFileDialog(state, commands);
    drawQuitDialog(state, commands);
    if (state.panels.showAbout) {
        ImGui::OpenPopup("About MimicFace");
        state.panels.showAbout = false;
    }
    if (ImGui::BeginPopupModal("About MimicFace", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::TextUnformatted("MimicFace 0.1.0: a generic 3D human face of 34 NURBS curves and 21 bicubic surfaces.");
        ImGui::TextUnformatted("Mouse: left click/drag points, drag empty space to box-select, shift adds;");
        ImGui::TextUnformatted("right drag orbits, middle or shift+right drag pans, wheel zooms, shift+wheel weights.");
        ImGui::TextUnformatted("Keys: 1-5 views, F frame, M mirror, X/Y/Z held: axis, [ ] weight, Ctrl+Z/Y undo/redo.");
        ImGui::TextUnformatted("O soft selection, PageUp/PageDown (or the wheel while dragging) its radius.");
        if (ImGui::Button("Close")) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
}

}  // namespace mf
