// The editor's expression session without a window: posing by name or preset, the timeline played,
// scrubbed and keyed at the playhead, a Live Link capture imported, a captured unit added.

#include "core/anim/expression_session.h"
#include "core/io/zsm.h"
#include "core/model/expression_pose.h"
#include "tests/core/anim/synthetic_expressions.h"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace mf;

namespace {

const std::string kAssets = MIMICFACE_ASSETS_DIR;

// The generic face's synthetic units: jawOpen, mouthSmile_L, browInnerUp_L.
ExpressionSession syntheticSession() {
    auto face = readZsm(kAssets + "/generic_face.zsm");
    REQUIRE(face.ok());
    ExpressionSession session;
    session.setUnits(test::syntheticExpressions(*face), "units.zex");
    return session;
}

// The fitted units and presets of the generic face, as the editor loads them.
ExpressionSession fittedSession() {
    auto face = readZsm(kAssets + "/generic_face.zsm");
    REQUIRE(face.ok());
    ExpressionSession session;
    std::vector<std::string> problems;
    session.load(*face, kAssets + "/expressions.zex", kAssets + "/expression_presets.txt", problems);
    INFO((problems.empty() ? std::string() : problems.front()));
    REQUIRE(problems.empty());
    return session;
}

std::vector<double> weightsOf(const ExpressionSession& session) {
    return {session.weights().begin(), session.weights().end()};
}

}  // namespace

TEST_CASE("units are posed by name, ARKit name or preset, which pauses playback", "[anim][session]") {
    ExpressionSession session;
    CHECK(session.setWeight("jawOpen", 1).message() == "no expressions are loaded");
    session = syntheticSession();
    REQUIRE(session.loaded());
    CHECK(weightsOf(session) == std::vector<double>{0, 0, 0});
    CHECK_FALSE(session.posed());

    REQUIRE(session.setWeight("jawOpen", 0.75).ok());
    REQUIRE(session.setWeight("browInnerUp", 0.5).ok());  // ARKit: drives browInnerUp_L (and _R, absent here)
    CHECK(weightsOf(session) == std::vector<double>{0.75, 0, 0.5});
    CHECK(session.posed());
    CHECK(session.setWeight("frown", 1).message() == "no expression unit 'frown'");
    CHECK(session.setWeight("jawOpen", 1.5).message() == "weight 1.500000 is outside [0, 1]");
    CHECK(session.setWeight("jawOpen", NAN).message().find("is outside [0, 1]") != std::string::npos);

    session.play();
    CHECK(session.playback().playing());
    session.setUnitWeight(1, 0.25);
    CHECK_FALSE(session.playback().playing());
    CHECK(weightsOf(session) == std::vector<double>{0.75, 0.25, 0.5});

    const Preset smile{"smile", {{"mouthSmile_L", 0.8}, {"jawOpen", 0.1}}, 3};
    session.play();
    REQUIRE(session.pose(smile).ok());
    CHECK_FALSE(session.playback().playing());
    CHECK(weightsOf(session) == std::vector<double>{0.1, 0.8, 0});
    const Preset unknown{"grin", {{"mouthGrin", 1.0}}, 4};
    CHECK_FALSE(session.pose(unknown).ok());
    CHECK(weightsOf(session) == std::vector<double>{0.1, 0.8, 0});  // unchanged
    session.zeroAll();
    CHECK_FALSE(session.posed());
}

TEST_CASE("keys set at the playhead give the pose back there", "[anim][session]") {
    ExpressionSession session = fittedSession();
    REQUIRE(session.keyPosedUnits().ok());  // nothing posed, no tracks: no keys
    CHECK(session.timeline().trackCount() == 0);
    REQUIRE(session.importLiveLink(kAssets + "/samples/livelink_all_blendshapes_sweep.csv").ok());
    const int tracks = session.timeline().trackCount();

    // A preset keyed at 10 s, every other track keyed 0 there: the pose at 10 s is the preset's.
    session.scrub(10);
    const Preset& smile = *session.presets().find("smile");
    REQUIRE(session.keyPreset(smile).ok());
    CHECK(session.timeline().trackCount() == tracks);  // smile's units all have tracks already
    session.scrub(9);
    session.scrub(10);
    CHECK(weightsOf(session) == *presetWeights(smile, session.units()));

    // The units posed at 20 s keyed there: the pose comes back at 20 s.
    session.scrub(20);
    REQUIRE(session.setWeight("jawOpen", 0.3).ok());
    const std::vector<double> posed = weightsOf(session);
    REQUIRE(session.keyPosedUnits().ok());
    session.scrub(0);
    session.scrub(20);
    CHECK(weightsOf(session) == posed);

    // One track keyed with its unit's weight.
    const int jaw = session.units().findUnit("jawOpen"), track = session.timeline().findTrack("jawOpen");
    REQUIRE(track >= 0);
    session.scrub(30);
    session.setUnitWeight(jaw, 0.6);
    REQUIRE(session.keyTrack(track).ok());
    session.scrub(0);
    session.scrub(30);
    CHECK(session.weights()[size_t(jaw)] == 0.6);
}

TEST_CASE("a Live Link capture imported plays looping, scrubs and stops", "[anim][session]") {
    ExpressionSession session = fittedSession();
    REQUIRE(session.units().units.size() == 53);
    CHECK(session.presets().find("smile") != nullptr);

    auto capture = session.importLiveLink(kAssets + "/samples/livelink_all_blendshapes_sweep.csv");
    REQUIRE(capture.ok());
    CHECK(capture->frames == 3660);
    CHECK(session.playback().playing());
    CHECK(session.playback().loop());
    const double duration = session.timeline().duration();
    REQUIRE(duration > 60);
    // Advancing evaluates the timeline at the playhead, exactly as the binding does.
    REQUIRE(session.advance(18.5));
    std::vector<double> expected(53);
    REQUIRE(session.binding().evaluate(session.timeline(), 18.5, EndMode::Loop, expected).ok());
    CHECK(weightsOf(session) == expected);
    // Past the end it wraps (loop).
    REQUIRE(session.advance(duration));
    CHECK(session.playback().time() == Approx(18.5).margin(1e-9));
    session.scrub(30);
    CHECK(session.playback().playing());  // scrubbing keeps playing
    CHECK(session.posed());               // the sweep is half way through its channels
    REQUIRE(session.binding().evaluate(session.timeline(), 30, EndMode::Loop, expected).ok());
    CHECK(weightsOf(session) == expected);
    session.stop();
    CHECK_FALSE(session.playback().playing());
    CHECK(session.playback().time() == 0);
    REQUIRE(session.binding().evaluate(session.timeline(), 0, EndMode::Loop, expected).ok());
    CHECK(weightsOf(session) == expected);

    const std::string bad = std::string(MIMICFACE_SOURCE_DIR) + "/tests/ui/data/bad_capture.csv";
    CHECK(session.importLiveLink(bad).error().message.find("bad_capture.csv:3:") != std::string::npos);
    CHECK(session.timeline().duration() == duration);  // the timeline stays
}

TEST_CASE("a face without readable units opens with none, and a captured unit joins posed at 1", "[anim][session]") {
    auto face = readZsm(kAssets + "/generic_face.zsm");
    REQUIRE(face.ok());
    ExpressionSession session;
    std::vector<std::string> problems;
    session.load(*face, "/no/expressions.zex", kAssets + "/expression_presets.txt", problems);
    REQUIRE(problems.size() == 2);  // the units, and the presets that name units the face lacks
    CHECK(problems[0].find("/no/expressions.zex") != std::string::npos);
    CHECK(problems[0].find("expressions are off for this model") != std::string::npos);
    CHECK(problems[1].find("presets: ") == 0);
    CHECK(session.loaded());
    CHECK(session.units().units.empty());
    CHECK(session.presets().presets.empty());
    CHECK(session.setWeight("jawOpen", 1).message() == "no expression unit 'jawOpen'");

    ExpressionSet synthetic = test::syntheticExpressions(*face);
    CHECK(session.capture(synthetic.units[1]) == 0);
    CHECK(session.capture(synthetic.units[0]) == 1);
    CHECK(weightsOf(session) == std::vector<double>{1, 1});
    session.zeroAll();
    ExpressionUnit replaced = synthetic.units[1];
    replaced.surfaceDeltas[0][0].x += 1;
    CHECK(session.capture(replaced) == 0);  // the same name: replaced, not added
    CHECK(session.units().units.size() == 2);
    CHECK(session.units().units[0].surfaceDeltas[0][0] == replaced.surfaceDeltas[0][0]);
    CHECK(weightsOf(session) == std::vector<double>{1, 0});
    session.clear();
    CHECK_FALSE(session.loaded());
}
