// The editor draws only when something changed: left alone it draws the frames that show its
// window and no more, input draws, and playback draws frame after frame (run under Xvfb by the idle probe,
// which closes the window as a user does).

#include "tests/ui/editor/editor_run.h"

#include <catch2/catch.hpp>

using namespace mf::test;

TEST_CASE("left alone the editor draws a few frames, and pointer motion over it draws", "[editor][xvfb][idle]") {
    const auto dir = editorScratch("idle");
    auto framesDrawn = [&](double idleSeconds, bool move) {
        const EditorRun run = runIdleEditor(dir / "face.zsm", idleSeconds, move);
        INFO(run.output);
        REQUIRE(run.exitCode == 0);
        return statsField(dir / "stats.json", "frames_drawn");
    };
    // The frames that show the window (a few per event of its start: expose, focus, size), however
    // long it idles after: drawing in a loop, 4 s more would be tens of frames on lavapipe.
    const long long shortIdle = framesDrawn(1.0, false), longIdle = framesDrawn(5.0, false);
    CHECK(shortIdle > 0);
    CHECK(longIdle <= shortIdle + 2);
    // 21 pointer moves 50 ms apart, each followed by the frames that show it.
    CHECK(framesDrawn(1.0, true) >= shortIdle + 5);
}

TEST_CASE("playback draws frame after frame while the editor is otherwise idle", "[editor][xvfb][idle]") {
    const auto dir = editorScratch("idle-playback");
    const std::string capture = std::string(MIMICFACE_ASSETS_DIR) + "/samples/livelink_all_blendshapes_sweep.csv";
    // The script starts playback and ends: the editor goes on interactively, playing.
    const EditorRun run = runIdleEditor(dir / "face.zsm", 4.0, false, "play " + capture + "\n");
    INFO(run.output);
    REQUIRE(run.exitCode == 0);
    CHECK(run.output.find("3660 frames") != std::string::npos);
    // Over 6 s of playback (the probe's 2 s of start-up, then 4 s), even at two frames a second.
    CHECK(statsField(dir / "stats.json", "frames_drawn") >= 12);
}
