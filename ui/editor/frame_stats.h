#pragma once
// The editor's frame statistics (`--stats FILE.json`): the time of every frame drawn, without and
// with an edit, and an upper bound of the time from an edit to the GPU finishing the frame that
// shows it (taken when that frame's finish is noticed, which needs no stall). Frames the editor
// does not draw (it draws on change: ui/editor/frame_loop.h) count nowhere.

#include "core/util/result.h"
#include "engine/frame_pacer.h"

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace mf {

class FrameStats {
public:
    using Clock = std::chrono::steady_clock;

    // A frame drawn in `ms`; with an edit made at editTime, which it shows.
    void frameDrawn(double ms, uint64_t frame, const Clock::time_point* editTime);
    // The latencies of edited frames that finished since (the pacer knows when it noticed).
    void collect(const FramePacer& pacer);
    int framesDrawn() const { return int(idleMs_.size() + editMs_.size()); }

    struct Run {  // what the figures are of
        std::string device;
        uint32_t width = 0, height = 0;
        int computeGrid = 0;
    };
    Status write(const std::string& path, const Run& run) const;

private:
    struct PendingEdit {
        uint64_t frame;
        Clock::time_point at;
    };
    std::vector<double> idleMs_, editMs_, latencyMs_;
    std::vector<PendingEdit> pending_;
};

}  // namespace mf
