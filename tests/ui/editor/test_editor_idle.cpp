// The editor draws only when something changed: left alone it draws the few frames that show its
// window, input draws, and playback draws frame after frame (run under Xvfb by the idle probe,
// which closes the window as a user does).

#include "tests/ui/editor/editor_run.h"

#include <catch2/catch.hpp>

using namespace mf::test;

TEST_CASE("left alone the editor draws a few frames, and pointer motion over it draws", "[editor][xvfb][idle]") {
    const auto dir = editorScratch("idle");
    const EditorRun idle = runIdleEditor(dir / "face.zsm", 5.0, false);
    INFO(idle.output);
    REQUIRE(idle.exitCode == 0);
    const long long idleFrames = statsField(dir / "stats.json", "frames_drawn");
    CHECK(idleFrames > 0);
    // Its start: a frame or three per event of the window showing (expose, focus, size). Drawing in
    // a loop it would draw a frame every 20 to 130 ms on lavapipe (by the machine's load) for 7 s.
    CHECK(idleFrames <= 12);

    const EditorRun moved = runIdleEditor(dir / "face.zsm", 1.0, true);
    INFO(moved.output);
    REQUIRE(moved.exitCode == 0);
    // 21 pointer moves 50 ms apart, each owing the frames that show it.
    CHECK(statsField(dir / "stats.json", "frames_drawn") >= idleFrames + 5);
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
