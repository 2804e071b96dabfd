#pragma once
// The expressions of the face open in the editor, without a window: its units (an ExpressionSet),
// the presets, a timeline of keys per unit, playback, and the weight of every unit now. Posing by
// hand (a unit's weight, a preset, zero all) pauses playback; playing, stopping and scrubbing
// evaluate the timeline into the weights. Whatever draws the face reads weights() each frame.

#include "core/anim/livelink_csv.h"
#include "core/anim/playback.h"
#include "core/anim/presets.h"
#include "core/anim/timeline.h"
#include "core/model/expression_set.h"
#include "core/util/result.h"

#include <span>
#include <string>
#include <vector>

namespace mf {

class ExpressionSession {
public:
    // The units of `face` from unitsPath (.zex) and the presets from presetsPath; what cannot be
    // read is described in `problems` and left out (no units, no presets), so that an editor opens
    // anyway. The timeline is kept, bound to the new units; the weights become 0.
    void load(const SurfaceModel& face, const std::string& unitsPath, const std::string& presetsPath,
              std::vector<std::string>& problems);
    void setUnits(ExpressionSet units, std::string path = {});
    void setPresets(PresetLibrary presets, std::string path = {});
    // No expressions at all (a face without surfaces).
    void clear();

    bool loaded() const { return loaded_; }
    const ExpressionSet& units() const { return units_; }
    const std::string& unitsPath() const { return unitsPath_; }
    const PresetLibrary& presets() const { return presets_; }
    const std::string& presetsPath() const { return presetsPath_; }
    const Timeline& timeline() const { return timeline_; }
    const TimelineBinding& binding() const { return binding_; }
    const Playback& playback() const { return playback_; }
    std::span<const double> weights() const { return weights_; }
    bool posed() const;  // some weight is not 0

    // Posing by hand, which pauses playback. setWeight takes a unit or an ARKit name (every unit
    // it drives) and a weight in [0, 1].
    Status setWeight(const std::string& name, double weight);
    void setUnitWeight(int unit, double weight);
    Status pose(const Preset& preset);
    void zeroAll();

    // Transport. stop() rewinds and shows the timeline at 0; scrub() moves the playhead and shows
    // the timeline there.
    void play() { playback_.play(); }
    void togglePlay() { playback_.toggle(); }
    void stop();
    void setLoop(bool loop) { playback_.setLoop(loop); }
    Status setSpeed(double speed) { return playback_.setSpeed(speed); }
    void scrub(double seconds);
    // Moves the playhead by wall-clock seconds while playing; true when the weights were evaluated.
    bool advance(double seconds);

    // Authoring at the playhead: a key of its weight for every unit posed or with a track; a
    // preset's weights (every other track keyed 0); one track's unit's weight.
    Status keyPosedUnits();
    Status keyPreset(const Preset& preset);
    Status keyTrack(int track);
    // Replaces the timeline with a Live Link Face capture's and plays it looping from 0; the
    // capture's report comes back (its timeline moved out).
    Result<LiveLinkCapture> importLiveLink(const std::string& path);

    // A unit captured from the face: added, or replacing the unit of its name, and posed at 1.
    // Returns its index.
    int capture(ExpressionUnit unit);

private:
    void evaluateAtPlayhead();
    void timelineChanged();  // rebinds and extends the playback to the timeline's duration

    bool loaded_ = false;
    ExpressionSet units_;
    std::string unitsPath_, presetsPath_;
    PresetLibrary presets_;
    Timeline timeline_;
    TimelineBinding binding_;
    Playback playback_;
    std::vector<double> weights_;  // per unit
};

}  // namespace mf
