// The editor's Dear ImGui panels (Appendix D's menus, extended): menu bar, features tree,
// inspector, view options, the 2D inset, status bar, the file dialog and the quit confirmation.

#include "ui/editor/editor.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "core/model/feature_ids.h"

#include <algorithm>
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

}  // namespace

void Editor::drawPanels() {
    drawMenuBar();
    drawFeaturesPanel();
    drawViewPanel();
    drawStatusBar();
    drawExpressionsPanel();
    if (settings_.showInset) drawInset();
    drawFileDialog();
    drawQuitDialog();
    if (showAbout_) {
        ImGui::OpenPopup("About MimicFace");
        showAbout_ = false;
    }
    if (ImGui::BeginPopupModal("About MimicFace", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::TextUnformatted("MimicFace 0.1.0: a generic 3D human face of 34 NURBS curves and 21 bicubic surfaces.");
        ImGui::TextUnformatted("Mouse: left click/drag points, drag empty space to box-select, shift adds;");
        ImGui::TextUnformatted("right drag orbits, middle or shift+right drag pans, wheel zooms, shift+wheel weights.");
        ImGui::TextUnformatted("Keys: 1-5 views, F frame, M mirror, X/Y/Z held: axis, [ ] weight, Ctrl+Z/Y undo/redo.");
        if (ImGui::Button("Close")) ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
    }
}

void Editor::drawMenuBar() {
    if (!ImGui::BeginMainMenuBar()) return;
    if (ImGui::BeginMenu("File")) {
        if (ImGui::MenuItem("Open face model...", "Ctrl+O")) showFileDialog_ = true, fileAction_ = FileAction::Open;
        if (ImGui::MenuItem("Save surface model", "Ctrl+S", false, document_.has(ModelKind::Surfaces)))
            saveModel(ModelKind::Surfaces, {});
        if (ImGui::MenuItem("Save curve model", nullptr, false, document_.has(ModelKind::Curves)))
            saveModel(ModelKind::Curves, {});
        if (ImGui::MenuItem("Save surface model as...", nullptr, false, document_.has(ModelKind::Surfaces)))
            showFileDialog_ = true, fileAction_ = FileAction::SaveSurfaces;
        if (ImGui::MenuItem("Save curve model as...", nullptr, false, document_.has(ModelKind::Curves)))
            showFileDialog_ = true, fileAction_ = FileAction::SaveCurves;
        ImGui::Separator();
        if (ImGui::MenuItem("Exit", "Ctrl+Q")) window_->setShouldClose(true);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
        const std::string undoLabel = "Undo " + history_.undoDescription();
        const std::string redoLabel = "Redo " + history_.redoDescription();
        if (ImGui::MenuItem(undoLabel.c_str(), "Ctrl+Z", false, history_.canUndo())) undo();
        if (ImGui::MenuItem(redoLabel.c_str(), "Ctrl+Y", false, history_.canRedo())) redo();
        bool mirror = history_.mirrorEnabled();
        if (ImGui::MenuItem("Mirror editing", "M", &mirror)) history_.setMirrorEnabled(mirror);
        ImGui::Separator();
        if (ImGui::MenuItem("Reset selected points to generic", nullptr, false, !selection_.empty()))
            if (auto c = history_.resetToGeneric(selection_.logicalPoints())) applyChanges(*c);
        if (ImGui::MenuItem("Reset selected feature to generic", nullptr, false,
                            selectedSurface_ >= 0 || selectedCurve_ >= 0)) {
            auto c = selectedSurface_ >= 0 ? history_.resetFeatureToGeneric(ModelKind::Surfaces, selectedSurface_)
                                           : history_.resetFeatureToGeneric(ModelKind::Curves, selectedCurve_);
            if (c) applyChanges(*c);
        }
        if (ImGui::MenuItem("Reset whole face to generic"))
            if (auto c = history_.resetAllToGeneric()) applyChanges(*c);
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
            if (ImGui::MenuItem(v.label, v.key)) (void)setView(v.view);
        if (ImGui::MenuItem("Frame selection / all", "F")) frameSelection();
        ImGui::Separator();
        ImGui::MenuItem("Surface model", nullptr, &settings_.showSurfaces);
        ImGui::MenuItem("Curve model", nullptr, &settings_.showCurves);
        ImGui::MenuItem("Control net", nullptr, &settings_.showControlNet);
        ImGui::MenuItem("Control points", nullptr, &settings_.showControlPoints);
        ImGui::MenuItem("Axes", nullptr, &settings_.showAxes);
        ImGui::MenuItem("Wireframe", nullptr, &settings_.wireframe);
        ImGui::MenuItem("Lighting", nullptr, &settings_.lighting);
        ImGui::MenuItem("2D view", nullptr, &settings_.showInset);
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Move")) {
        ImGui::DragFloat3("offset", &modelOffset_.x, 0.05f);
        ImGui::DragFloat("scale", &modelScale_, 0.005f, 0.1f, 10.0f);
        if (ImGui::MenuItem("Reset move")) modelOffset_ = glm::vec3(0), modelScale_ = 1.0f;
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Help")) {
        if (ImGui::MenuItem("About")) showAbout_ = true;
        ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
}

void Editor::drawFeaturesPanel() {
    const ImGuiIO& io = ImGui::GetIO();
    const float top = ImGui::GetFrameHeight();
    ImGui::SetNextWindowPos(ImVec2(0, top));
    ImGui::SetNextWindowSize(ImVec2(kSidePanelWidth, io.DisplaySize.y - top - ImGui::GetFrameHeight()));
    if (!ImGui::Begin("Features", nullptr, kPanelFlags)) {
        ImGui::End();
        return;
    }
    auto select = [this](ModelKind kind, int id) {
        selectedSurface_ = kind == ModelKind::Surfaces ? id : -1;
        selectedCurve_ = kind == ModelKind::Curves ? id : -1;
        selection_.clear();
        frameSelection();  // on the feature
    };
    ImGui::BeginChild("tree", ImVec2(0, ImGui::GetContentRegionAvail().y * 0.55f), true);
    if (document_.surfaces() && ImGui::TreeNodeEx("Surfaces", ImGuiTreeNodeFlags_DefaultOpen)) {
        for (const SurfaceFeature& f : document_.surfaces()->features) {
            const std::string label = std::to_string(f.id) + " " + std::string(featureName(f.id));
            if (ImGui::Selectable(label.c_str(), selectedSurface_ == f.id)) select(ModelKind::Surfaces, f.id);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", f.description.c_str());
        }
        ImGui::TreePop();
    }
    if (document_.curves() && ImGui::TreeNodeEx("Curves", ImGuiTreeNodeFlags_DefaultOpen)) {
        for (const CurveFeature& f : document_.curves()->features) {
            const std::string label = std::to_string(f.id) + " " + std::string(featureName(f.id));
            if (ImGui::Selectable(label.c_str(), selectedCurve_ == f.id)) select(ModelKind::Curves, f.id);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", f.description.c_str());
        }
        ImGui::TreePop();
    }
    ImGui::EndChild();
    drawInspectorPanel();
    ImGui::End();
}

void Editor::drawInspectorPanel() {
    ImGui::TextUnformatted("Inspector");
    ImGui::Separator();
    const SelectedPoint* active = selection_.active();
    if (!active) {
        ImGui::TextDisabled("Click a control point to edit it.");
        return;
    }
    ImGui::Text("%s", describe(active->ref).c_str());
    const int copies = static_cast<int>(document_.copies(active->logical).size());
    if (copies > 1) ImGui::TextDisabled("shared by %d features (one logical point)", copies);
    if (selection_.size() > 1) ImGui::Text("%d points selected", selection_.size());
    const int mirror = document_.mirrorMap().mirrorOf(active->logical);
    ImGui::TextDisabled("mirror: %s", mirror < 0 ? "none" : mirror == active->logical ? "on the plane" : "paired");

    // The document's up-down boxes: drag fields with step buttons; each change is one undo step.
    glm::dvec3 p = document_.position(active->logical);
    double weight = document_.weight(active->logical);
    const double step = 0.01, fastStep = 0.1;
    bool moved = false;
    moved |= ImGui::InputScalar("X", ImGuiDataType_Double, &p.x, &step, &fastStep, "%.5f");
    moved |= ImGui::InputScalar("Y", ImGuiDataType_Double, &p.y, &step, &fastStep, "%.5f");
    moved |= ImGui::InputScalar("Z", ImGuiDataType_Double, &p.z, &step, &fastStep, "%.5f");
    if (moved) {
        if (auto c = history_.setPosition(active->logical, p))
            applyChanges(*c);
        else
            setMessage(c.error().message, true);
    }
    const double weightStep = 0.05;
    if (ImGui::InputScalar("Weight", ImGuiDataType_Double, &weight, &weightStep, &weightStep, "%.5f")) {
        const int points[1] = {active->logical};
        if (auto c = history_.setWeight(points, weight))
            applyChanges(*c);
        else
            setMessage(c.error().message, true);
    }
    if (ImGui::Button("Reset point to generic"))
        if (auto c = history_.resetToGeneric(selection_.logicalPoints())) applyChanges(*c);
}

void Editor::drawViewPanel() {
    const ImGuiIO& io = ImGui::GetIO();
    const float top = ImGui::GetFrameHeight();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - kSidePanelWidth, top));
    ImGui::SetNextWindowSize(ImVec2(kSidePanelWidth, 0));
    if (!ImGui::Begin("View options", nullptr, kPanelFlags | ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::End();
        return;
    }
    ViewSettings& s = settings_;
    ImGui::Checkbox("Surfaces", &s.showSurfaces);
    ImGui::SameLine();
    ImGui::Checkbox("Curves", &s.showCurves);
    ImGui::Checkbox("Control net", &s.showControlNet);
    ImGui::SameLine();
    ImGui::Checkbox("Points", &s.showControlPoints);
    ImGui::Checkbox("Axes", &s.showAxes);
    ImGui::SameLine();
    ImGui::Checkbox("Wireframe", &s.wireframe);
    bool mirror = history_.mirrorEnabled();
    if (ImGui::Checkbox("Mirror editing (M)", &mirror)) history_.setMirrorEnabled(mirror);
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
            ImGui::Text("grid %d: about %d x %d vertices per surface", meshGrid_, meshGrid_, meshGrid_);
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
    ImGui::End();
}

void Editor::drawStatusBar() {
    const ImGuiIO& io = ImGui::GetIO();
    const float height = ImGui::GetFrameHeight();
    ImGui::SetNextWindowPos(ImVec2(0, io.DisplaySize.y - height));
    ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x, height));
    ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6, 2));
    if (ImGui::Begin("Status", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar)) {
        const std::string selection =
            selection_.active() ? describe(selection_.active()->ref) +
                                      (selection_.size() > 1 ? " +" + std::to_string(selection_.size() - 1) : "")
            : selectedSurface_ >= 0 ? "surface " + std::to_string(selectedSurface_)
            : selectedCurve_ >= 0   ? "curve " + std::to_string(selectedCurve_)
                                    : "nothing selected";
        ImGui::Text("%s | %.1f ms | %llu triangles | %s%s | %s%s", context_->deviceName().c_str(), lastFrameMs_,
                    static_cast<unsigned long long>(trianglesDrawn_), selection.c_str(),
                    document_.dirty() ? " | modified" : "", history_.mirrorEnabled() ? "mirror on" : "mirror off",
                    posed() ? " | posed: points hidden, zero the expressions to edit" : "");
        if (!message_.empty()) {
            ImGui::SameLine();
            ImGui::TextColored(messageIsError_ ? ImVec4(1, 0.4f, 0.4f, 1) : ImVec4(0.7f, 0.9f, 0.7f, 1), "| %s",
                               message_.c_str());
        }
    }
    ImGui::End();
    ImGui::PopStyleVar();
}

void Editor::drawInset() {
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
    ImGui::Combo("plane", &settings_.insetPlane, "XOY\0YOZ\0ZOX\0");
    const int plane = std::clamp(settings_.insetPlane, 0, 2);
    auto project = [plane](const glm::dvec3& p) {
        return plane == 0 ? glm::dvec2(p.x, -p.y) : plane == 1 ? glm::dvec2(p.z, -p.y) : glm::dvec2(p.x, p.z);
    };
    const auto positions = document_.logicalPositions();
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
    if (document_.surfaces())
        for (const SurfaceFeature& f : document_.surfaces()->features) {
            const Surface<double>& s = f.surface;
            const bool selected = f.id == selectedSurface_;
            const ImU32 colour = selected ? IM_COL32(80, 140, 255, 255) : IM_COL32(170, 170, 170, 200);
            const int rows = selected ? s.rows : 2, cols = selected ? s.cols : 2;
            for (int r = 0; r < rows; ++r)
                polyline(s, r * (s.rows - 1) / std::max(rows - 1, 1), 0, 0, 1, s.cols, colour);
            for (int c = 0; c < cols; ++c)
                polyline(s, 0, c * (s.cols - 1) / std::max(cols - 1, 1), 1, 0, s.rows, colour);
        }
    for (int l : selection_.logicalPoints())
        draw->AddCircleFilled(toScreen(document_.position(l)), 3.0f, IM_COL32(255, 220, 0, 255));
    ImGui::End();
}

void Editor::drawFileDialog() {
    if (showFileDialog_) {
        ImGui::OpenPopup("File");
        showFileDialog_ = false;
        if (filePath_.empty())
            filePath_ = fileAction_ == FileAction::SaveCurves ? document_.curvePath() : document_.surfacePath();
    }
    if (!ImGui::BeginPopupModal("File", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    const char* title = fileAction_ == FileAction::Open           ? "Open a face model (.zsm or .zcm)"
                        : fileAction_ == FileAction::SaveSurfaces ? "Save the surface model as (.zsm)"
                                                                  : "Save the curve model as (.zcm)";
    ImGui::TextUnformatted(title);
    char buffer[1024];
    std::snprintf(buffer, sizeof buffer, "%s", filePath_.c_str());
    ImGui::SetNextItemWidth(520);
    if (ImGui::InputText("path", buffer, sizeof buffer)) filePath_ = buffer;
    // The folder's face models, to pick from.
    std::error_code error;
    std::filesystem::path folder = std::filesystem::path(filePath_).parent_path();
    if (folder.empty()) folder = ".";
    ImGui::BeginChild("files", ImVec2(520, 200), true);
    if (std::filesystem::is_directory(folder, error))
        for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
            const std::string ext = lowerExtension(entry.path());
            if (entry.is_directory(error) || ext == ".zsm" || ext == ".zcm") {
                const std::string name = entry.path().filename().string() + (entry.is_directory(error) ? "/" : "");
                if (ImGui::Selectable(name.c_str()))
                    filePath_ = (entry.path() / (entry.is_directory(error) ? "" : "")).string();
            }
        }
    ImGui::EndChild();
    const bool mustConfirm = fileAction_ == FileAction::Open && document_.dirty();
    if (mustConfirm) ImGui::Checkbox("Discard the unsaved changes of the open face", &discardChanges_);
    ImGui::BeginDisabled(mustConfirm && !discardChanges_);
    const bool confirm = ImGui::Button(fileAction_ == FileAction::Open ? "Open" : "Save");
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    if (confirm) {
        discardChanges_ = false;
        if (fileAction_ == FileAction::Open) openModel(filePath_);
        if (fileAction_ == FileAction::SaveSurfaces) saveModel(ModelKind::Surfaces, filePath_);
        if (fileAction_ == FileAction::SaveCurves) saveModel(ModelKind::Curves, filePath_);
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
}

void Editor::drawQuitDialog() {
    if (showQuitDialog_) {
        ImGui::OpenPopup("Unsaved changes");
        showQuitDialog_ = false;
    }
    if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
    ImGui::TextUnformatted("The face has unsaved changes.");
    if (ImGui::Button("Save and exit")) {
        const bool saved = document_.saveAll().ok();
        if (saved)
            quitRequested_ = true;
        else
            setMessage("save failed: nothing was lost, the editor stays open", true);
        ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Exit without saving")) quitRequested_ = true;
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
}

void Editor::openModel(const std::string& path) {
    auto document = FaceDocument::open(path);
    if (!document) {
        setMessage(document.error().message, true);
        return;
    }
    setMessage("opened " + path);
    reloadDocument(std::move(*document));
    window_->setTitle("MimicFace - " + path);
}

void Editor::saveModel(ModelKind kind, const std::string& path) {
    if (Status s = document_.save(kind, path); !s)
        setMessage("not saved: " + s.message(), true);
    else
        setMessage("saved " + (kind == ModelKind::Surfaces ? document_.surfacePath() : document_.curvePath()));
}

void Editor::undo() {
    if (drag_) return;
    if (auto c = history_.undo())
        applyChanges(*c);
    else
        setMessage(c.error().message, true);
}

void Editor::redo() {
    if (drag_) return;
    if (auto c = history_.redo())
        applyChanges(*c);
    else
        setMessage(c.error().message, true);
}

}  // namespace mf
