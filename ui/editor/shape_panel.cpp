#include "ui/editor/shape_panel.h"

#include "ui/editor/editor_state.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace mf {
namespace {

constexpr int kFirstModes = 10;       // sliders shown before "all 100"
constexpr float kWeightRange = 3.0f;  // identity sliders span +-3 standard deviations
constexpr float kPanelWidth = 300.0f, kInsetHeight = 260.0f;
const ImVec4 kWarning{1.0f, 0.55f, 0.2f, 1.0f};

// A slider's drag through the shape editor: begun on activation, on every change `to`, one undo
// step when released.
template <class To>
void slider(EditorState& state, EditorCommands& commands, bool edited, double value, To to) {
    ShapeEditor& editor = *state.shape.editor;
    if (ImGui::IsItemActivated() && !state.history.dragging()) {
        if (Status s = editor.beginDrag(state.history); !s) return commands.message(s.message(), true);
        state.shape.dragStart = value;
    }
    if (edited && editor.dragging()) report(commands, to(editor));
    if (ImGui::IsItemDeactivated() && editor.dragging()) {
        commands.changed(editor.endDrag(state.history));
        commands.message(state.history.undoDescription());
    }
}

void identitySliders(EditorState& state, EditorCommands& commands) {
    ShapeState& shape = state.shape;
    const int modes = shape.space->identity.modes();
    ImGui::Checkbox("all 100 modes", &shape.allModes);
    const int shown = shape.allModes ? modes : std::min(kFirstModes, modes);
    for (int i = 0; i < shown; ++i) {
        float w = static_cast<float>(shape.editor->projection(state.document).weights[static_cast<size_t>(i)]);
        char label[32];
        std::snprintf(label, sizeof label, "mode %d", i);
        const bool edited = ImGui::SliderFloat(label, &w, -kWeightRange, kWeightRange, "%.2f");
        slider(state, commands, edited, w, [&](ShapeEditor& editor) {
            std::vector<double> to = editor.dragStartWeights();
            to[static_cast<size_t>(i)] = w;
            return editor.dragWeights(state.history, to);
        });
    }
}

void proportionSliders(EditorState& state, EditorCommands& commands, const FaceProportions& now) {
    ShapeState& shape = state.shape;
    const Proportions& proportions = shape.space->proportions;
    ImGui::Checkbox("hold the other proportions", &shape.holdOthers);
    for (size_t m = 0; m < proportions.measurements.size(); ++m) {
        const Measurement& measurement = proportions.measurements[m];
        float value = static_cast<float>(now.measurements[m]);
        const bool edited = ImGui::DragFloat(measurement.name.c_str(), &value, 0.01f, 0.1f, 50.0f, "%.2f cm");
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", measurement.description.c_str());
        slider(state, commands, edited, now.measurements[m], [&](ShapeEditor& editor) {
            return editor.dragProportion(state.history, static_cast<int>(m), value - shape.dragStart, shape.holdOthers);
        });
    }
}

void readouts(EditorState& state, const FaceProportions& now) {
    const ShapeState& shape = state.shape;
    const Proportions& proportions = shape.space->proportions;
    if (ImGui::BeginTable("ratios", 3, ImGuiTableFlags_SizingFixedFit)) {
        for (size_t r = 0; r < proportions.ratios.size(); ++r) {
            const ProportionRatio& ratio = proportions.ratios[r];
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(ratio.name.c_str());
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", ratio.description.c_str());
            ImGui::TableNextColumn();
            ImGui::Text("%.3f", now.ratios[r]);
            ImGui::TableNextColumn();
            if (ratio.ideal) ImGui::TextDisabled("canon %.2f", *ratio.ideal);
        }
        ImGui::EndTable();
    }
    const IdentitySpace::Projection& p = state.shape.editor->projection(state.document);
    const double threshold = implausibleMahalanobis(shape.space->identity.modes());
    const bool implausible = p.mahalanobis > threshold;
    ImGui::TextColored(implausible ? kWarning : ImGui::GetStyle().Colors[ImGuiCol_Text],
                       "identity: Mahalanobis %.2f (implausible past %.1f)", p.mahalanobis, threshold);
    if (implausible) ImGui::TextColored(kWarning, "an unlikely face: fewer than 1 in 1,000 are this far out");
    ImGui::TextDisabled("outside the identity space: %.3f cm RMS, %.3f max", p.residualRms, p.residualMax);
}

}  // namespace

void openShape(EditorState& state, const std::string& assetsDir) {
    ShapeState& shape = state.shape;
    shape.editor.reset();
    if (!shape.space) {
        if (!shape.unavailable.empty()) return;  // the assets failed to load once: not again
        auto loaded = loadShapeSpace(assetsDir);
        if (!loaded) {
            shape.unavailable = loaded.error().message;
            return;
        }
        shape.space = std::move(*loaded);
    }
    auto editor = ShapeEditor::create(*shape.space, state.document);
    if (!editor) {
        shape.unavailable = editor.error().message;
        return;
    }
    shape.unavailable.clear();
    shape.editor = std::move(*editor);
}

void drawShapePanel(EditorState& state, EditorCommands& commands) {
    ShapeState& shape = state.shape;
    // On the right, below the view options and above the 2D view (or the status bar).
    const ImGuiIO& io = ImGui::GetIO();
    const float top = state.panels.rightColumnBottom;
    const float bottom = io.DisplaySize.y - ImGui::GetFrameHeight() - (state.settings.showInset ? kInsetHeight : 0.0f);
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - kPanelWidth, top), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(kPanelWidth, std::max(bottom - top, ImGui::GetFrameHeight())), ImGuiCond_Always);
    ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Shape", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize)) return ImGui::End();
    if (!shape.editor) {
        ImGui::TextWrapped("Shaping needs a face with the generic face's nets: %s", shape.unavailable.c_str());
        return ImGui::End();
    }
    const FaceProportions now = shape.editor->measure(state.document);
    if (ImGui::Button("Random face")) {
        report(commands, shape.editor->randomFace(state.history, static_cast<unsigned long long>(shape.seed), shape.sigma));
        ++shape.seed;  // the next press, another face
    }
    ImGui::SameLine();
    if (ImGui::Button("Reset identity"))
        report(commands, shape.editor->setWeights(
                             state.history, std::vector<double>(static_cast<size_t>(shape.space->identity.modes()), 0.0)));
    ImGui::SetNextItemWidth(100);
    ImGui::InputInt("seed", &shape.seed);
    shape.seed = std::max(shape.seed, 0);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(70);
    ImGui::SliderFloat("sigma", &shape.sigma, 0.0f, kWeightRange, "%.1f");
    if (ImGui::CollapsingHeader("Proportions", ImGuiTreeNodeFlags_DefaultOpen)) proportionSliders(state, commands, now);
    if (ImGui::CollapsingHeader("Identity modes")) identitySliders(state, commands);
    if (ImGui::CollapsingHeader("Ratios and plausibility", ImGuiTreeNodeFlags_DefaultOpen)) readouts(state, now);
    ImGui::End();
}

}  // namespace mf
