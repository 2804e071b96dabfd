#include "core/anim/livelink_csv.h"

#include "core/model/arkit_names.h"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace mf;

namespace {

const std::string kSample = std::string(MIMICFACE_ASSETS_DIR) + "/samples/livelink_all_blendshapes_sweep.csv";

std::string parseError(std::string_view text, const LiveLinkOptions& options = {}) {
    auto r = parseLiveLinkCsv(text, "c.csv", options);
    REQUIRE_FALSE(r.ok());
    return r.error().message;
}

const std::string kHeader = "Timecode,BlendShapeCount,JawOpen,MouthSmileLeft,HeadYaw\n";

}  // namespace

TEST_CASE("the sample capture loads: frames, frame rate, channels and their maxima", "[anim][livelink]") {
    auto capture = readLiveLinkCsv(kSample);
    REQUIRE(capture.ok());
    CHECK(capture->frames == 3660);
    CHECK(capture->frameTimes.size() == 3660);
    CHECK(capture->frameRate == 60);
    CHECK_FALSE(capture->frameRateGuessed);
    CHECK(capture->startTimecode == Approx(22 + 17.0 / 60));  // 00:00:22:17.000
    // 00:00:22:17 to 00:01:24:16 is 3,719 frames; one skipped slot between each of the 61 sweeps.
    CHECK(capture->frameTimes.back() == 3719.0 / 60);
    CHECK(capture->droppedFrames == 60);
    CHECK(capture->timeline.duration() == 3720.0 / 60);  // one frame past the last
    CHECK(capture->timeline.frameRate() == 60);

    REQUIRE(capture->blendshapes.size() == 52);
    REQUIRE(capture->rotations.size() == 9);
    CHECK(capture->blendshapes.front().column == "EyeBlinkLeft");
    CHECK(capture->rotations.back().column == "RightEyeRoll");
    // Every channel sweeps -1 .. 1 in 60 frames: 30 negative values, clamped to 0.
    for (const LiveLinkChannel& c : capture->blendshapes) {
        INFO(c.column);
        CHECK(c.min == -1.0);
        CHECK(c.max == 1.0);
        CHECK(c.clamped == 30);
    }
    for (const LiveLinkChannel& c : capture->rotations) {
        CHECK(c.min == -1.0);
        CHECK(c.max == 1.0);
    }
    CHECK(capture->clampedValues == 52 * 30);
    CHECK(capture->unknownColumns.empty());
    CHECK(capture->missingBlendshapes.empty());
    CHECK(capture->unmappedBlendshapes == std::vector<std::string>{"TongueOut"});
    CHECK(capture->warnings.empty());

    // 51 ARKit channels drive the 53 ICT units (BrowInnerUp and CheekPuff both halves), each once
    // to 1, never below 0 after clamping.
    const Timeline& timeline = capture->timeline;
    REQUIRE(timeline.trackCount() == 53);
    for (const ArkitUnit& u : arkitUnits()) {
        INFO(u.unit);
        const int t = timeline.findTrack(u.unit);
        REQUIRE(t >= 0);
        const auto keys = timeline.tracks()[static_cast<size_t>(t)].keys();
        const auto [lo, hi] = std::minmax_element(keys.begin(), keys.end(),
                                                  [](const Key& a, const Key& b) { return a.weight < b.weight; });
        CHECK(lo->weight == 0.0);
        CHECK(hi->weight == 1.0);
        CHECK(keys.front().interpolation == Interpolation::Linear);
    }
    // JawOpen sweeps from row 1021 (00:00:39:34, frame 1037) to its maximum at 00:00:40:33 (frame 1096).
    const int jaw = timeline.findTrack("jawOpen");
    CHECK(timeline.evaluate(jaw, 1037.0 / 60) == 0.0);  // -1, clamped
    CHECK(timeline.evaluate(jaw, 1096.0 / 60) == 1.0);
    CHECK(timeline.evaluate(jaw, 1095.0 / 60) == 0.966102);
    CHECK(timeline.evaluate(jaw, 1095.5 / 60) == Approx((0.966102 + 1) / 2));
    CHECK(timeline.evaluate(jaw, 10.0) == 0.0);
    // Equal runs keep only their ends: far fewer keys than frames, the same values.
    CHECK(timeline.tracks()[static_cast<size_t>(jaw)].size() < 100);
    // ARKit's Left is the subject's left, as ICT's _L.
    const int blinkLeft = timeline.findTrack("eyeBlink_L");
    CHECK(timeline.evaluate(blinkLeft, 59.0 / 60) == 1.0);  // EyeBlinkLeft is the first sweep
}

TEST_CASE("unknown columns are reported, missing ones are zero", "[anim][livelink]") {
    auto capture = parseLiveLinkCsv(
        "Timecode,BlendShapeCount,jawOpen,Frobnicate,HeadYaw\n"
        "01:00:00:00.000,3,0.5,7,0.1\n"
        "01:00:00:01.500,3,1.25,8,0.2\n"
        "01:00:00:02,3,-0.5,9,0.3\n",
        "c.csv", {30});
    REQUIRE(capture.ok());
    CHECK(capture->unknownColumns == std::vector<std::string>{"Frobnicate"});
    CHECK(capture->missingBlendshapes.size() == 51);
    CHECK(capture->blendshapes.size() == 1);
    CHECK(capture->clampedValues == 2);
    CHECK(capture->frameRate == 30);
    CHECK(capture->frameTimes == std::vector<double>{0, 1.5 / 30, 2.0 / 30});  // subframes are fractions of a frame
    CHECK(capture->warnings.size() == 0);
    const Track& jaw = capture->timeline.tracks()[0];
    CHECK(jaw.unit() == "jawOpen");
    CHECK(jaw.keys()[1].weight == 1.0);
    CHECK(capture->rotations[0].max == 0.3);
    CHECK(capture->frameRateGuessed == false);  // given
    // Detected from a capture under a second: the smallest common rate above its frame numbers.
    auto guessed = parseLiveLinkCsv(kHeader + "00:00:01:10,3,0,0,0\n00:00:01:27,3,0,0,0\n", "c.csv");
    REQUIRE(guessed.ok());
    CHECK(guessed->frameRate == 30);
    CHECK(guessed->frameRateGuessed);
    auto warned = parseLiveLinkCsv(kHeader + "00:00:01:10,61,0,0,0\n", "c.csv");
    REQUIRE(warned.ok());
    CHECK(warned->warnings ==
          std::vector<std::string>{"c.csv:2: BlendShapeCount 61 differs from the header's 3 channels"});
}

TEST_CASE("timecodes convert to seconds", "[anim][livelink]") {
    CHECK(*parseLiveLinkTimecode("01:02:03:30.500", 60) == 3723 + 30.5 / 60);
    CHECK(*parseLiveLinkTimecode("00:00:00:00", 24) == 0);
    CHECK(parseLiveLinkTimecode("00:00:00:60", 60).error().message ==
          "timecode '00:00:00:60': frame 60 is not below the frame rate 60");
    CHECK(parseLiveLinkTimecode("00:00:61:00", 60).error().message ==
          "timecode '00:00:61:00' is not HH:MM:SS:FF.sss (hours, minutes 0-59, seconds 0-59, frames)");
    CHECK(parseLiveLinkTimecode("12:00:00", 60).error().message == "timecode '12:00:00' is not HH:MM:SS:FF.sss");
    CHECK(parseLiveLinkTimecode("00:00:00:01.", 60).error().message ==
          "timecode '00:00:00:01.' is not HH:MM:SS:FF.sss");
}

TEST_CASE("malformed Live Link CSVs give errors with line numbers", "[anim][livelink]") {
    CHECK(parseError("") == "c.csv:1: empty file; expected the header Timecode,BlendShapeCount,...");
    CHECK(parseError("Time,Count,JawOpen\n0,0,0\n") ==
          "c.csv:1: not a Live Link Face CSV: the header must start with Timecode,BlendShapeCount, found "
          "'Time,Count,JawOpen'");
    CHECK(parseError("x,y,z\n").find("not a Live Link Face CSV") != std::string::npos);
    CHECK(parseError(kHeader) == "c.csv:1: no frames after the header");
    CHECK(parseError("Timecode,BlendShapeCount,JawOpen,jawOpen\n") ==
          "c.csv:1: column 'jawOpen' appears twice (columns 3 and 4)");
    CHECK(parseError("Timecode,BlendShapeCount,JawOpen,,HeadYaw\n") == "c.csv:1: column 4 has no name");
    // Non-numeric, non-finite, ragged, bad and backward timecodes: every error, each on its line.
    CHECK(parseError(kHeader + "00:00:00:00,3,0.1,0.2,0\n"
                               "00:00:00:01,3,abc,0.2,0\n"
                               "00:00:00:02,3,0.1,nan,0\n"
                               "00:00:00:03,3,0.1,0.2\n"
                               "00:00:00:04,3,0.1,0.2,0,9\n"
                               "0:0:0,3,0.1,0.2,0\n"
                               "00:00:00:05,x,0.1,0.2,0\n") ==
          "c.csv:3: JawOpen (column 3): 'abc' is not a number\n"
          "c.csv:4: MouthSmileLeft (column 4): 'nan' is not finite\n"
          "c.csv:5: 4 fields, the header has 5 columns\n"
          "c.csv:6: more fields than the header's 5 columns\n"
          "c.csv:7: timecode '0:0:0' is not HH:MM:SS:FF.sss\n"
          "c.csv:8: BlendShapeCount 'x' is not a whole number >= 0");
    CHECK(parseError(kHeader + "00:00:00:05,3,0,0,0\n\n00:00:00:04,3,0,0,0\n") ==
          "c.csv:4: timecode 00:00:00:04 is not after the previous row's 00:00:00:05 (line 2)");
    CHECK(parseError(kHeader + "00:00:00:45,3,0,0,0\n", {30}) == "c.csv:2: frame 45 is not below the frame rate 30");
    CHECK(parseError(kHeader, {-3}) == "frame rate -3 is not in (0, 1000]");
    // Absurd sizes: a huge line, too many columns.
    CHECK(parseError(kHeader + "00:00:00:00,3," + std::string(70000, '1') + ",0,0\n") ==
          "c.csv:2: line longer than 65536 bytes");
    std::string wide = "Timecode,BlendShapeCount";
    for (int c = 0; c < 1100; ++c) wide += ",C" + std::to_string(c);
    CHECK(parseError(wide + "\n") == "c.csv:1: the header has more than 1024 columns");
    CHECK(readLiveLinkCsv("/no/such/capture.csv").error().message.find("/no/such/capture.csv") == 0);
}
