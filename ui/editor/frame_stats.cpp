#include "ui/editor/frame_stats.h"

#include "core/util/atomic_file.h"
#include "core/util/statistics.h"
#include "ui/cli/json.h"

#include <algorithm>

namespace mf {

void FrameStats::frameDrawn(double ms, uint64_t frame, const Clock::time_point* editTime) {
    (editTime ? editMs_ : idleMs_).push_back(ms);
    if (editTime && frame > 0) pending_.push_back({frame, *editTime});
}

void FrameStats::collect(const FramePacer& pacer) {
    std::erase_if(pending_, [&](const PendingEdit& edit) {
        if (edit.frame > pacer.finished()) return false;
        if (const auto finished = pacer.finishedAt(edit.frame))
            latencyMs_.push_back(std::chrono::duration<double, std::milli>(*finished - edit.at).count());
        return true;
    });
}

Status FrameStats::write(const std::string& path, const Run& run) const {
    cli::JsonWriter out;
    out.beginObject().key("device").value(run.device);
    out.key("width").value(static_cast<long long>(run.width)).key("height").value(static_cast<long long>(run.height));
    out.key("frames_drawn").value(framesDrawn());
    out.key("idle_frames").value(int(idleMs_.size())).key("idle_frame_ms_median").value(median(idleMs_));
    out.key("edit_frames").value(int(editMs_.size())).key("edit_frame_ms_median").value(median(editMs_));
    out.key("edit_to_done_ms_median_upper_bound").value(median(latencyMs_));
    out.key("edit_to_displayed_frames").value(1).key("compute_grid").value(run.computeGrid);
    out.endObject();
    return writeFileAtomically(path, out.str() + "\n");
}

}  // namespace mf
