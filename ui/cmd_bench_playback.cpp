// mimicface bench playback: expression playback as the editor does it, headless: per frame the
// timeline evaluated for every unit, the weights uploaded, the control nets blended on the GPU and
// the face drawn as the editor draws it by default (the compute path at its adaptive grid for the
// front view, one sample per pixel) at 1280 x 720 (no readback, as a window presents); and the same with MSAA 4x,
// as mimicface play renders its frames.

#include "core/io/expression_file.h"
#include "core/anim/livelink_csv.h"
#include "core/io/zsm.h"
#include "core/model/expression_pose.h"
#include "engine/scene.h"
#include "ui/bench_support.h"
#include "ui/cli/args.h"
#include "ui/cli/json.h"
#include "ui/commands.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

namespace mf::cli {
namespace {

using Clock = std::chrono::steady_clock;

std::filesystem::path assetsDir() {
    return std::filesystem::path(MIMICFACE_GENERIC_FACE_ZSM).parent_path();
}

// A scene of the face at 1280 x 720 with these morph targets, and the view the editor draws by
// default: the compute path at its adaptive grid for the front view (samples about
// kDefaultComputeEdgePixels apart).
struct PlaybackScene {
    std::unique_ptr<Scene> scene;
    SceneView view;
};

Result<PlaybackScene> playbackScene(Context& context, std::span<const Surface<double>> surfaces,
                                    std::span<const DeltaNet> deltas, int samples) {
    auto scene = Scene::createOffscreen(context, 1280, 720, samples);
    if (!scene) return scene.error();
    if (Status s = (*scene)->setSurfaces(surfaces); !s) return s.error();
    if (Status s = (*scene)->setMorphTargets(deltas); !s) return s.error();
    PlaybackScene p{std::move(*scene), {}};
    p.view.camera = p.scene->framing(View::Front);
    const auto [lo, hi] = controlPointBounds(surfaces);
    const float pixels = pixelsPerUnit(p.view.camera, glm::vec3((lo + hi) * 0.5), 720.0f);
    if (Status s = p.scene->setComputeGrid(p.scene->adaptiveComputeGrid(pixels, kDefaultComputeEdgePixels)); !s)
        return s.error();
    return p;
}

// One frame drawn and waited for (no readback, as a window presents).
void drawFrame(PlaybackScene& p) {
    (void)p.scene->renderFrame(p.view);
    p.scene->finish();
}


}  // namespace

int benchPlayback(CommandArgs args) {
    bool json = false;
    std::string modelPath, expressionFile, capturePath, device;
    ArgParser parser("bench playback",
                     "Plays a Live Link Face capture on the face with all expression units as GPU morph targets:\n"
                     "frames per second (timeline evaluation, weight upload, blend, the editing default's compute\n"
                     "path at its adaptive grid, 1280 x 720, one sample per pixel as the editor's window,\n"
                     "offscreen, submit and wait; median of >= 7 runs) against the same frame without morphing\n"
                     "and with MSAA 4x (as mimicface play renders), and the CPU cost per frame of evaluating the\n"
                     "timeline for every unit and uploading the weights.");
    parser.positional("MODEL", "a .zsm surface model (default: the generic face)", &modelPath, false);
    parser.option("expressions", "FILE", "the expression units (default: assets/expressions.zex)", &expressionFile);
    parser.option("capture", "FILE.csv", "the capture (default: assets/samples/livelink_all_blendshapes_sweep.csv)",
                  &capturePath);
    parser.option("device", "NAME|INDEX", "Vulkan device", &device);
    parser.flag("json", "print one JSON object", &json);
    if (auto exit = parser.parse(args)) return *exit;
    if (modelPath.empty()) modelPath = MIMICFACE_GENERIC_FACE_ZSM;
    if (expressionFile.empty()) expressionFile = (assetsDir() / "expressions.zex").string();
    if (capturePath.empty()) capturePath = (assetsDir() / "samples" / "livelink_all_blendshapes_sweep.csv").string();

    auto model = readZsm(modelPath);
    if (!model) throw Failure(model.error().message);
    auto set = readExpressions(expressionFile, *model);
    if (!set) throw Failure(set.error().message);
    auto capture = readLiveLinkCsv(capturePath);
    if (!capture) throw Failure(capture.error().message);
    const Timeline& timeline = capture->timeline;
    const TimelineBinding binding = TimelineBinding::bind(timeline, *set);
    const double frameStep = 1.0 / capture->frameRate;
    const double duration = timeline.duration();

    auto context = Context::create({false, device, true});
    if (!context) throw Failure(context.error().message);
    Context& c = **context;
    const std::vector<Surface<double>> surfaces = surfacesOf(*model);
    const std::vector<DeltaNet> deltas = concatenatedDeltas(*set);
    PlaybackScene player = take(playbackScene(c, surfaces, deltas, 1));  // one sample per pixel, as the editor's window
    PlaybackScene still = take(playbackScene(c, surfaces, {}, 1));
    PlaybackScene msaaPlayer = take(playbackScene(c, surfaces, deltas, 4));

    // CPU per frame: the timeline for every unit, then the weights into the blender's buffer.
    std::vector<double> weights(set->units.size());
    double t = 0;
    const auto nextTime = [&] {
        t += frameStep;
        if (t >= duration) t -= duration;
        return t;
    };
    const int kBatch = 1000;  // frames per timed run: one frame is far below the clock's resolution
    const Timing evaluate = measure([&] {
        for (int k = 0; k < kBatch; ++k) (void)binding.evaluate(timeline, nextTime(), EndMode::Loop, weights);
    });
    const Timing evaluateUpload = measure([&] {
        for (int k = 0; k < kBatch; ++k) {
            (void)binding.evaluate(timeline, nextTime(), EndMode::Loop, weights);
            (void)player.scene->setWeights(weights);
        }
    });
    // GPU frames: playing the capture (without and with MSAA), and the neutral face with no morph
    // targets, evaluated and drawn (a playback frame without the blend).
    Status status;
    const auto play = [&](PlaybackScene& p) {
        return measure(
            [&] {
                if (status) status = binding.evaluate(timeline, nextTime(), EndMode::Loop, weights);
                if (status) status = p.scene->setWeights(weights);
                if (status) drawFrame(p);
            },
            2.0);
    };
    const Timing frame = play(player), msaaFrame = play(msaaPlayer);
    if (!status) throw Failure(status.message());
    const Timing neutral = measure(
        [&] {
            still.scene->reevaluateAll();
            drawFrame(still);
        },
        2.0);
    // The blend's worst case: every unit at a non-zero weight, changing in every frame (a capture
    // moves a few at a time).
    const std::vector<double> allHalf(set->units.size(), 0.5), allNearHalf(set->units.size(), 0.55);
    bool half = false;
    const Timing allUnits = measure(
        [&] {
            half = !half;
            (void)player.scene->setWeights(half ? allHalf : allNearHalf);
            drawFrame(player);
        },
        2.0);

    const double timelineMs = evaluateUpload.medianSeconds * 1e3 / kBatch;
    const double evaluateMs = evaluate.medianSeconds * 1e3 / kBatch;
    const double frameMs = frame.medianSeconds * 1e3, neutralMs = neutral.medianSeconds * 1e3;
    int active = 0;
    for (const Track& track : timeline.tracks()) active += track.size() > 1;
    if (json) {
        JsonWriter out;
        out.beginObject().key("benchmark").value("playback").key("device").value(c.deviceName());
        out.key("model").value(modelPath).key("capture").value(capturePath);
        out.key("units").value(static_cast<int>(set->units.size())).key("tracks").value(timeline.trackCount());
        out.key("animated_tracks").value(active).key("capture_frames").value(capture->frames);
        out.key("width").value(1280).key("height").value(720).key("path").value("compute");
        out.key("grid").value(player.scene->computeGrid()).key("samples").value(1);
        out.key("playback_fps").value(1.0 / frame.medianSeconds).key("frame_ms").value(frameMs);
        out.key("frame_best_ms").value(frame.bestSeconds * 1e3).key("neutral_frame_ms").value(neutralMs);
        out.key("msaa4_playback_fps").value(1.0 / msaaFrame.medianSeconds);
        out.key("all_units_frame_ms").value(allUnits.medianSeconds * 1e3);
        out.key("timeline_ms_per_frame").value(timelineMs).key("timeline_evaluate_ms").value(evaluateMs);
        out.key("weight_upload_ms").value(timelineMs - evaluateMs);
        writeMachine(out);
        out.endObject();
        std::puts(out.str().c_str());
        return 0;
    }
    std::printf("bench playback on %s: %zu units, capture %s (%d frames, %d animated tracks)\n", c.deviceName().c_str(),
                set->units.size(), capturePath.c_str(), capture->frames, active);
    std::printf("  playback            %7.1f fps (%.2f ms per frame, best %.2f; 1280x720, compute %d x %d, 1 sample)\n",
                1.0 / frame.medianSeconds, frameMs, frame.bestSeconds * 1e3, player.scene->computeGrid(),
                player.scene->computeGrid());
    std::printf("  with MSAA 4x        %7.1f fps (%.2f ms per frame)\n", 1.0 / msaaFrame.medianSeconds,
                msaaFrame.medianSeconds * 1e3);
    std::printf("  neutral, no morphs  %7.1f fps (%.2f ms per frame)\n", 1.0 / neutral.medianSeconds, neutralMs);
    std::printf("  every unit at 0.5   %7.1f fps (%.2f ms per frame)\n", 1.0 / allUnits.medianSeconds,
                allUnits.medianSeconds * 1e3);
    std::printf("  timeline + upload   %7.4f ms per frame (evaluate %.4f ms, upload %.4f ms)\n", timelineMs, evaluateMs,
                timelineMs - evaluateMs);
    return 0;
}

}  // namespace mf::cli
