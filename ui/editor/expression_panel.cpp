// The editor's expressions panel (issue 7): the expression units of the open face, blended on the
// GPU by the engine's MorphBlender (base + sum w_k delta_k before evaluation), posed by hand with
// sliders or presets, or played from a timeline (keys per unit, Live Link Face captures), and
// authored: "capture as expression" stores the current edits' difference from the generic face
// as a new unit. Control-point edits always act on the neutral face.

#include "ui/editor/editor.h"

#include "core/anim/capture.h"
#include "core/io/expression_file.h"
#include "core/anim/livelink_csv.h"
#include "core/model/expression_pose.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace mf {
namespace {

constexpr float kTimelineRowHeight = 16.0f;

}  // namespace

void Editor::loadExpressions() {
    expressions_.reset();
    morph_.reset();
    weights_.clear();
    if (!document_.surfaces()) return;
    // The units of this face: expressions.zex beside the model, else the generic face's.
    const std::filesystem::path beside =
        std::filesystem::path(document_.surfacePath()).parent_path() / "expressions.zex";
    expressionsPath_ =
        std::filesystem::exists(beside) ? beside.string() : std::string(MIMICFACE_ASSETS_DIR) + "/expressions.zex";
    presetsPath_ = std::string(MIMICFACE_ASSETS_DIR) + "/expression_presets.txt";
    auto set = readExpressions(expressionsPath_, *document_.surfaces());
    if (!set) {
        log("expressions: " + set.error().message + " (expressions are off for this model)");
        expressions_ = ExpressionSet{};
    } else {
        expressions_ = std::move(*set);
    }
    if (auto presets = readPresets(presetsPath_); presets && checkPresets(*presets, *expressions_, presetsPath_))
        presets_ = std::move(*presets);
    weights_.assign(expressions_->units.size(), 0.0);
    binding_ = TimelineBinding::bind(timeline_, *expressions_);
    if (Status s = createMorphBlender(); !s) setMessage("expressions: " + s.message(), true);
}

Status Editor::createMorphBlender() {
    morph_.reset();
    if (!gpuModel_ || !expressions_ || expressions_->units.empty()) return {};
    const std::vector<DeltaNet> deltas = concatenatedDeltas(*expressions_);
    auto blender = MorphBlender::create(*context_, *gpuModel_, deltas);
    if (!blender) return blender.error();
    morph_ = std::move(*blender);
    weightsChanged_ = true;
    return {};
}

Status Editor::setExpression(const std::string& name, double weight) {
    if (!expressions_) return Error{"no expressions are loaded"};
    if (!std::isfinite(weight) || weight < 0 || weight > 1)
        return Error{"weight " + std::to_string(weight) + " is outside [0, 1]"};
    const std::vector<int> units = resolveExpression(*expressions_, name);
    if (units.empty()) return Error{"no expression unit '" + name + "'"};
    playback_.pause();
    for (int u : units) weights_[size_t(u)] = weight;
    weightsChanged_ = true;
    return {};
}

Status Editor::play(const std::string& path) {
    if (!expressions_) return Error{"no expressions are loaded"};
    if (!path.empty())
        if (Status s = importLiveLink(path); !s) return s;
    playback_.play();
    return {};
}

void Editor::advancePlayback(double seconds) {
    if (!expressions_ || !playback_.playing()) return;
    playback_.advance(seconds);
    if (binding_.evaluate(timeline_, playback_.time(), playback_.endMode(), weights_)) weightsChanged_ = true;
}

Status Editor::importLiveLink(const std::string& path) {
    auto capture = readLiveLinkCsv(path);
    if (!capture) return capture.error();
    timeline_ = std::move(capture->timeline);
    binding_ = TimelineBinding::bind(timeline_, *expressions_);
    playback_.setDuration(timeline_.duration());
    playback_.stop();
    playback_.setLoop(true);
    playback_.play();
    setMessage(path + ": " + std::to_string(capture->frames) + " frames at " + std::to_string(int(capture->frameRate)) +
               " fps, " + std::to_string(capture->clampedValues) + " values clamped, " +
               std::to_string(capture->unknownColumns.size()) + " unknown columns, " +
               std::to_string(binding_.unboundTracks().size()) + " tracks without a unit");
    log(message_);
    return {};
}

void Editor::captureExpression(const std::string& name) {
    if (!document_.surfaces() || !document_.genericSurfaces()) return;
    CaptureReport report;
    auto unit = mf::captureExpression(*document_.genericSurfaces(), *document_.surfaces(), name, &report);
    if (!unit) {
        setMessage(unit.error().message, true);
        return;
    }
    vkDeviceWaitIdle(context_->device());
    const int existing = expressions_->findUnit(name);
    if (existing >= 0)
        expressions_->units[size_t(existing)] = std::move(*unit);
    else
        expressions_->units.push_back(std::move(*unit)), weights_.push_back(0.0);
    binding_ = TimelineBinding::bind(timeline_, *expressions_);
    if (Status s = createMorphBlender(); !s) setMessage(s.message(), true);
    // The pose is now the unit: the face goes back to neutral (one undo step) and shows the unit at 1.
    if (auto c = history_.resetAllToGeneric()) applyChanges(*c);
    weights_[size_t(expressions_->findUnit(name))] = 1.0;
    weightsChanged_ = true;
    setMessage("captured '" + name + "': " + std::to_string(report.moved) + " control points moved");
}

void Editor::drawExpressionsPanel() {
    if (!expressions_) return;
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
    if (expressions_->units.empty()) {
        ImGui::TextDisabled("No expression units for this model (%s).", expressionsPath_.c_str());
        ImGui::End();
        return;
    }
    // Transport.
    if (ImGui::Button(playback_.playing() ? "Pause" : "Play")) playback_.toggle();
    ImGui::SameLine();
    if (ImGui::Button("Stop")) {
        playback_.stop();
        weightsChanged_ = binding_.evaluate(timeline_, 0, playback_.endMode(), weights_).ok();
    }
    ImGui::SameLine();
    bool loop = playback_.loop();
    if (ImGui::Checkbox("Loop", &loop)) playback_.setLoop(loop);
    ImGui::SameLine();
    float speed = float(playback_.speed());
    ImGui::SetNextItemWidth(90);
    if (ImGui::SliderFloat("speed", &speed, -4.0f, 4.0f, "%.2fx")) (void)playback_.setSpeed(speed);
    ImGui::SameLine();
    float t = float(playback_.time());
    ImGui::SetNextItemWidth(220);
    if (ImGui::SliderFloat("time", &t, 0.0f, float(std::max(playback_.duration(), 1e-3)), "%.2f s")) {
        playback_.scrub(t);
        weightsChanged_ = binding_.evaluate(timeline_, playback_.time(), playback_.endMode(), weights_).ok();
    }
    ImGui::SameLine();
    if (ImGui::Button("Zero all")) {
        playback_.pause();
        std::fill(weights_.begin(), weights_.end(), 0.0);
        weightsChanged_ = true;
    }

    if (ImGui::BeginTabBar("expression tabs")) {
        if (ImGui::BeginTabItem("Units")) {
            // Sliders pose the face by hand (and pause playback).
            if (ImGui::Button("Key posed units at playhead")) {
                for (size_t u = 0; u < expressions_->units.size(); ++u) {
                    const std::string& name = expressions_->units[u].name;
                    if (weights_[u] > 0 || timeline_.findTrack(name) >= 0)
                        if (auto key = timeline_.track(name).setKey(playback_.time(), weights_[u]); !key)
                            setMessage(key.error().message, true);
                }
                binding_ = TimelineBinding::bind(timeline_, *expressions_);
                playback_.setDuration(timeline_.duration());
            }
            ImGui::BeginChild("units", ImVec2(0, 0));
            ImGui::Columns(3, nullptr, false);
            for (size_t u = 0; u < expressions_->units.size(); ++u) {
                float w = float(weights_[u]);
                ImGui::SetNextItemWidth(110);
                if (ImGui::SliderFloat(expressions_->units[u].name.c_str(), &w, 0.0f, 1.0f, "%.2f")) {
                    playback_.pause();
                    weights_[u] = w;
                    weightsChanged_ = true;
                }
                ImGui::NextColumn();
            }
            ImGui::Columns(1);
            ImGui::EndChild();
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("Presets")) {
            std::vector<const char*> names;
            for (const Preset& p : presets_.presets) names.push_back(p.name.c_str());
            if (names.empty()) {
                ImGui::TextDisabled("No presets (%s).", presetsPath_.c_str());
            } else {
                presetIndex_ = std::clamp(presetIndex_, 0, int(names.size()) - 1);
                ImGui::SetNextItemWidth(200);
                ImGui::Combo("preset", &presetIndex_, names.data(), int(names.size()));
                const Preset& preset = presets_.presets[size_t(presetIndex_)];
                ImGui::SameLine();
                if (ImGui::Button("Pose")) {
                    if (auto w = presetWeights(preset, *expressions_)) {
                        playback_.pause();
                        weights_ = *w;
                        weightsChanged_ = true;
                    }
                }
                ImGui::SameLine();
                if (ImGui::Button("Key at playhead")) {
                    if (Status s = keyPreset(timeline_, preset, playback_.time(), true); !s)
                        setMessage(s.message(), true);
                    binding_ = TimelineBinding::bind(timeline_, *expressions_);
                    playback_.setDuration(timeline_.duration());
                }
            }
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("Timeline")) {
            drawTimeline();
            ImGui::EndTabItem();
        }
        if (ImGui::BeginTabItem("Capture")) {
            char path[1024];
            std::snprintf(path, sizeof path, "%s", liveLinkPath_.c_str());
            ImGui::SetNextItemWidth(360);
            if (ImGui::InputText("Live Link CSV", path, sizeof path)) liveLinkPath_ = path;
            ImGui::SameLine();
            if (ImGui::Button("Import"))
                if (Status s = importLiveLink(liveLinkPath_); !s) setMessage(s.message(), true);
            ImGui::Separator();
            ImGui::TextWrapped(
                "Pose the face with control-point edits, then store the difference from the generic face "
                "as an expression unit (the face returns to neutral and shows the unit at weight 1).");
            char name[128];
            std::snprintf(name, sizeof name, "%s", captureName_.c_str());
            ImGui::SetNextItemWidth(200);
            if (ImGui::InputText("name", name, sizeof name)) captureName_ = name;
            ImGui::SameLine();
            if (ImGui::Button("Capture as expression")) captureExpression(captureName_);
            ImGui::SameLine();
            if (ImGui::Button("Save expressions")) {
                if (Status s = writeExpressions(expressionsPath_, *expressions_, *document_.surfaces()); !s)
                    setMessage(s.message(), true);
                else
                    setMessage("saved " + expressionsPath_);
            }
            ImGui::EndTabItem();
        }
        ImGui::EndTabBar();
    }
    ImGui::End();
}

void Editor::drawTimeline() {
    // One row per track: its keys as dots on a bar spanning the duration, the playhead as a line;
    // a click on a bar scrubs there, "Key" keys the unit's current weight at the playhead.
    const double duration = std::max(timeline_.duration(), 1e-3);
    ImGui::BeginChild("tracks", ImVec2(0, 0));
    if (timeline_.trackCount() == 0)
        ImGui::TextDisabled("No tracks: key units or presets, or import a Live Link capture.");
    const float nameWidth = 130.0f, keyButton = 40.0f;
    for (int k = 0; k < timeline_.trackCount(); ++k) {
        Track& track = timeline_.tracks()[size_t(k)];
        ImGui::PushID(k);
        ImGui::TextUnformatted(track.unit().c_str());
        ImGui::SameLine(nameWidth);
        const ImVec2 origin = ImGui::GetCursorScreenPos();
        const float width = std::max(ImGui::GetContentRegionAvail().x - keyButton - 8, 50.0f);
        ImGui::InvisibleButton("bar", ImVec2(width, kTimelineRowHeight));
        if (ImGui::IsItemActive()) {
            playback_.scrub((ImGui::GetIO().MousePos.x - origin.x) / width * duration);
            weightsChanged_ = binding_.evaluate(timeline_, playback_.time(), playback_.endMode(), weights_).ok();
        }
        ImDrawList* draw = ImGui::GetWindowDrawList();
        draw->AddRectFilled(origin, ImVec2(origin.x + width, origin.y + kTimelineRowHeight), IM_COL32(45, 48, 55, 255));
        for (const Key& key : track.keys()) {
            const float x = origin.x + float(key.time / duration) * width;
            const float y = origin.y + kTimelineRowHeight * (1.0f - float(key.weight) * 0.8f - 0.1f);
            draw->AddCircleFilled(ImVec2(x, y), 2.5f, IM_COL32(255, 200, 60, 255));
        }
        const float playhead = origin.x + float(playback_.time() / duration) * width;
        draw->AddLine(ImVec2(playhead, origin.y), ImVec2(playhead, origin.y + kTimelineRowHeight),
                      IM_COL32(255, 80, 80, 255));
        ImGui::SameLine();
        if (ImGui::SmallButton("Key")) {
            const int unit = expressions_->findUnit(track.unit());
            if (unit >= 0)
                if (auto key = track.setKey(playback_.time(), weights_[size_t(unit)]); !key)
                    setMessage(key.error().message, true);
            playback_.setDuration(timeline_.duration());
        }
        ImGui::PopID();
    }
    ImGui::EndChild();
}

}  // namespace mf
