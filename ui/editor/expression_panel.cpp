// The expressions panel: the expression units of the open face (ExpressionSession), blended on the
// GPU by the scene, posed by hand with sliders or presets, or played from a timeline (keys per
// unit, Live Link Face captures), and authored: "capture as expression" stores the current edits'
// difference from the generic face as a new unit. Control-point edits always act on the neutral face.

#include "ui/editor/panels.h"

#include <imgui.h>

#include <algorithm>

namespace mf {
namespace {

constexpr float kTimelineRowHeight = 16.0f;

void failed(EditorCommands& commands, const Status& status) {
    if (!status) commands.message(status.message(), true);
}

void drawTimeline(ExpressionSession& session, EditorCommands& commands) {
    // One row per track: its keys as dots on a bar spanning the duration, the playhead as a line;
    // a click on a bar scrubs there, "Key" keys the unit's current weight at the playhead.
    const Timeline& timeline = session.timeline();
    const double duration = std::max(timeline.duration(), 1e-3), playhead = session.playback().time();
    ImGui::BeginChild("tracks", ImVec2(0, 0));
    if (timeline.trackCount() == 0)
        ImGui::TextDisabled("No tracks: key units or presets, or import a Live Link capture.");
    const float nameWidth = 130.0f, keyButton = 40.0f;
    for (int k = 0; k < timeline.trackCount(); ++k) {
        const Track& track = timeline.tracks()[size_t(k)];
        ImGui::PushID(k);
        ImGui::TextUnformatted(track.unit().c_str());
        ImGui::SameLine(nameWidth);
        const ImVec2 origin = ImGui::GetCursorScreenPos();
        const float width = std::max(ImGui::GetContentRegionAvail().x - keyButton - 8, 50.0f);
        ImGui::InvisibleButton("bar", ImVec2(width, kTimelineRowHeight));
        if (ImGui::IsItemActive()) session.scrub((ImGui::GetIO().MousePos.x - origin.x) / width * duration);
        ImDrawList* draw = ImGui::GetWindowDrawList();
        draw->AddRectFilled(origin, ImVec2(origin.x + width, origin.y + kTimelineRowHeight), IM_COL32(45, 48, 55, 255));
        for (const Key& key : track.keys()) {
            const float x = origin.x + float(key.time / duration) * width;
            const float y = origin.y + kTimelineRowHeight * (1.0f - float(key.weight) * 0.8f - 0.1f);
            draw->AddCircleFilled(ImVec2(x, y), 2.5f, IM_COL32(255, 200, 60, 255));
        }
        const float x = origin.x + float(playhead / duration) * width;
        draw->AddLine(ImVec2(x, origin.y), ImVec2(x, origin.y + kTimelineRowHeight), IM_COL32(255, 80, 80, 255));
        ImGui::SameLine();
        if (ImGui::SmallButton("Key")) failed(commands, session.keyTrack(k));
        ImGui::PopID();
    }
    ImGui::EndChild();
}

void drawTransport(ExpressionSession& session) {
    const Playback& playback = session.playback();
    if (ImGui::Button(playback.playing() ? "Pause" : "Play")) session.togglePlay();
    ImGui::SameLine();
    if (ImGui::Button("Stop")) session.stop();
    ImGui::SameLine();
    bool loop = playback.loop();
    if (ImGui::Checkbox("Loop", &loop)) session.setLoop(loop);
    ImGui::SameLine();
    float speed = float(playback.speed());
    ImGui::SetNextItemWidth(90);
    if (ImGui::SliderFloat("speed", &speed, -4.0f, 4.0f, "%.2fx")) (void)session.setSpeed(speed);
    ImGui::SameLine();
    float t = float(playback.time());
    ImGui::SetNextItemWidth(220);
    if (ImGui::SliderFloat("time", &t, 0.0f, float(std::max(playback.duration(), 1e-3)), "%.2f s")) session.scrub(t);
    ImGui::SameLine();
    if (ImGui::Button("Zero all")) session.zeroAll();
}

// Sliders pose the face by hand (and pause playback).
void drawUnits(ExpressionSession& session, EditorCommands& commands) {
    if (ImGui::Button("Key posed units at playhead")) failed(commands, session.keyPosedUnits());
    ImGui::BeginChild("units", ImVec2(0, 0));
    ImGui::Columns(3, nullptr, false);
    const ExpressionSet& units = session.units();
    for (size_t u = 0; u < units.units.size(); ++u) {
        float w = float(session.weights()[u]);
        ImGui::SetNextItemWidth(110);
        if (ImGui::SliderFloat(units.units[u].name.c_str(), &w, 0.0f, 1.0f, "%.2f")) session.setUnitWeight(int(u), w);
        ImGui::NextColumn();
    }
    ImGui::Columns(1);
    ImGui::EndChild();
}

void drawPresets(ExpressionSession& session, EditorCommands& commands, int& presetIndex) {
    const PresetLibrary& presets = session.presets();
    std::vector<const char*> names;
    for (const Preset& p : presets.presets) names.push_back(p.name.c_str());
    if (names.empty()) {
        ImGui::TextDisabled("No presets (%s).", session.presetsPath().c_str());
        return;
    }
    presetIndex = std::clamp(presetIndex, 0, int(names.size()) - 1);
    ImGui::SetNextItemWidth(200);
    ImGui::Combo("preset", &presetIndex, names.data(), int(names.size()));
    const Preset& preset = presets.presets[size_t(presetIndex)];
    ImGui::SameLine();
    if (ImGui::Button("Pose")) failed(commands, session.pose(preset));
    ImGui::SameLine();
    if (ImGui::Button("Key at playhead")) failed(commands, session.keyPreset(preset));
}

void drawCapture(PanelState& panels, EditorCommands& commands) {
    inputText("Live Link CSV", panels.liveLinkPath, 360);
    ImGui::SameLine();
    if (ImGui::Button("Import")) commands.importLiveLink(panels.liveLinkPath);
    ImGui::Separator();
    ImGui::TextWrapped(
        "Pose the face with control-point edits, then store the difference from the generic face "
        "as an expression unit (the face returns to neutral and shows the unit at weight 1).");
    inputText("name", panels.captureName, 200);
    ImGui::SameLine();
    if (ImGui::Button("Capture as expression")) commands.captureExpression(panels.captureName);
    ImGui::SameLine();
    if (ImGui::Button("Save expressions")) commands.saveExpressions();
}

}  // namespace

void drawExpressionsPanel(EditorState& state, EditorCommands& commands) {
    ExpressionSession& session = state.expressions;
    if (!session.loaded()) return;
    const ImGuiIO& io = ImGui::GetIO();
    const float left = 300.0f, right = 300.0f, height = 230.0f;
    // Anchored at its bottom edge, above the status bar, so that collapsed it is only a title bar there.
    ImGui::SetNextWindowPos(ImVec2(left, io.DisplaySize.y - ImGui::GetFrameHeight()), ImGuiCond_Always, ImVec2(0, 1));
    ImGui::SetNextWindowSize(ImVec2(io.DisplaySize.x - left - right, height), ImGuiCond_Always);
    ImGui::SetNextWindowCollapsed(true, ImGuiCond_FirstUseEver);
    if (!ImGui::Begin("Expressions", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize)) {
        ImGui::End();
        return;
    }
    if (session.units().units.empty()) {
        ImGui::TextDisabled("No expression units for this model (%s).", session.unitsPath().c_str());
        ImGui::End();
        return;
    }
    drawTransport(session);
    if (ImGui::BeginTabBar("expression tabs")) {
        if (ImGui::BeginTabItem("Units")) {
            drawUnits(session, commands);
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("Presets")) {
            drawPresets(session, commands, state.panels.presetIndex);
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("Timeline")) {
            drawTimeline(session, commands);
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("Capture")) {
            drawCapture(state.panels, commands);
            ImGui::EndTabItem();
        }
        ImGui::EndTabBar();
    }
    ImGui::End();
}

}  // namespace mf
