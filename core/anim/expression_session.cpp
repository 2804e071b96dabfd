#include "core/anim/expression_session.h"

#include "core/io/expression_file.h"
#include "core/model/expression_pose.h"

#include <algorithm>
#include <cmath>

namespace mf {

void ExpressionSession::load(const SurfaceModel& face, const std::string& unitsPath, const std::string& presetsPath,
                             std::vector<std::string>& problems) {
    auto set = readExpressions(unitsPath, face);
    if (!set) problems.push_back("expressions: " + set.error().message + " (expressions are off for this model)");
    setUnits(set ? std::move(*set) : ExpressionSet{}, unitsPath);
    auto presets = readPresets(presetsPath);
    Status usable = presets ? checkPresets(*presets, units_, presetsPath) : Status(presets.error());
    if (!usable) problems.push_back("presets: " + usable.message());
    setPresets(usable ? std::move(*presets) : PresetLibrary{}, presetsPath);
}

void ExpressionSession::setUnits(ExpressionSet units, std::string path) {
    loaded_ = true;
    units_ = std::move(units);
    unitsPath_ = std::move(path);
    weights_.assign(units_.units.size(), 0.0);
    timelineChanged();
}

void ExpressionSession::setPresets(PresetLibrary presets, std::string path) {
    presets_ = std::move(presets);
    presetsPath_ = std::move(path);
}

void ExpressionSession::clear() {
    *this = ExpressionSession();
}

bool ExpressionSession::posed() const {
    return std::any_of(weights_.begin(), weights_.end(), [](double w) { return w != 0.0; });
}

Status ExpressionSession::setWeight(const std::string& name, double weight) {
    if (!loaded_) return Error{"no expressions are loaded"};
    if (!std::isfinite(weight) || weight < 0 || weight > 1)
        return Error{"weight " + std::to_string(weight) + " is outside [0, 1]"};
    const std::vector<int> units = resolveExpression(units_, name);
    if (units.empty()) return Error{"no expression unit '" + name + "'"};
    playback_.pause();
    for (int u : units) weights_[size_t(u)] = weight;
    return {};
}

void ExpressionSession::setUnitWeight(int unit, double weight) {
    playback_.pause();
    weights_[size_t(unit)] = weight;
}

Status ExpressionSession::pose(const Preset& preset) {
    auto weights = presetWeights(preset, units_);
    if (!weights) return weights.error();
    playback_.pause();
    weights_ = std::move(*weights);
    return {};
}

void ExpressionSession::zeroAll() {
    playback_.pause();
    std::fill(weights_.begin(), weights_.end(), 0.0);
}

void ExpressionSession::evaluateAtPlayhead() {
    (void)binding_.evaluate(timeline_, playback_.time(), playback_.endMode(), weights_);
}

void ExpressionSession::stop() {
    playback_.stop();
    evaluateAtPlayhead();
}

void ExpressionSession::scrub(double seconds) {
    playback_.scrub(seconds);
    evaluateAtPlayhead();
}

bool ExpressionSession::advance(double seconds) {
    if (!loaded_ || !playback_.playing()) return false;
    playback_.advance(seconds);
    evaluateAtPlayhead();
    return true;
}

void ExpressionSession::timelineChanged() {
    binding_ = TimelineBinding::bind(timeline_, units_);
    playback_.setDuration(timeline_.duration());
}

Status ExpressionSession::keyPosedUnits() {
    Status first;
    for (size_t u = 0; u < units_.units.size(); ++u) {
        const std::string& name = units_.units[u].name;
        if (weights_[u] > 0 || timeline_.findTrack(name) >= 0)
            if (auto key = timeline_.track(name).setKey(playback_.time(), weights_[u]); !key && first)
                first = key.error();
    }
    timelineChanged();
    return first;
}

Status ExpressionSession::keyPreset(const Preset& preset) {
    const Status keyed = mf::keyPreset(timeline_, preset, playback_.time(), true);
    timelineChanged();
    return keyed;
}

Status ExpressionSession::keyTrack(int track) {
    Track& t = timeline_.tracks()[size_t(track)];
    const int unit = units_.findUnit(t.unit());
    Status keyed;
    if (unit >= 0)
        if (auto key = t.setKey(playback_.time(), weights_[size_t(unit)]); !key) keyed = key.error();
    playback_.setDuration(timeline_.duration());
    return keyed;
}

Result<LiveLinkCapture> ExpressionSession::importLiveLink(const std::string& path) {
    auto capture = readLiveLinkCsv(path);
    if (!capture) return capture.error();
    timeline_ = std::move(capture->timeline);
    timelineChanged();
    playback_.stop();
    playback_.setLoop(true);
    playback_.play();
    return capture;
}

int ExpressionSession::capture(ExpressionUnit unit) {
    int index = units_.findUnit(unit.name);
    if (index >= 0) {
        units_.units[size_t(index)] = std::move(unit);
    } else {
        index = static_cast<int>(units_.units.size());
        units_.units.push_back(std::move(unit));
        weights_.push_back(0.0);
    }
    binding_ = TimelineBinding::bind(timeline_, units_);
    weights_[size_t(index)] = 1.0;
    return index;
}

}  // namespace mf
