// mimicface play: a Live Link Face capture rendered headless to PNG frames (and a video with
// ffmpeg), the expression units blended on the GPU as the scene's morph targets (engine/scene.h).

#include "core/io/expression_file.h"
#include "core/anim/livelink_csv.h"
#include "core/io/png_writer.h"
#include "core/io/zsm.h"
#include "core/model/expression_pose.h"
#include "engine/scene.h"
#include "ui/cli/args.h"
#include "ui/commands.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <tuple>

#include <unistd.h>

namespace mf::cli {
namespace {

std::filesystem::path assetsDir() {
    return std::filesystem::path(MIMICFACE_GENERIC_FACE_ZSM).parent_path();
}

std::pair<int, int> parseSize(const std::string& text) {
    const size_t x = text.find('x');
    if (x == std::string::npos) throw UsageError("--size: expected WxH, got '" + text + "'");
    return {static_cast<int>(parseInteger(text.substr(0, x), "--size width", 16, 8192)),
            static_cast<int>(parseInteger(text.substr(x + 1), "--size height", 16, 8192))};
}

// The program's path if `name` is an executable on PATH.
std::optional<std::string> findOnPath(const std::string& name) {
    const char* path = std::getenv("PATH");
    if (!path) return std::nullopt;
    std::string_view rest(path);
    while (!rest.empty()) {
        const size_t colon = std::min(rest.find(':'), rest.size());
        const std::filesystem::path candidate = std::filesystem::path(std::string(rest.substr(0, colon))) / name;
        if (colon > 0 && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
        rest.remove_prefix(std::min(colon + 1, rest.size()));
    }
    return std::nullopt;
}

// Single quotes for /bin/sh.
std::string shellQuote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

// What the options ask for: the frames' size, camera and tessellation.
struct PlayerSettings {
    int width = 1280, height = 720;
    View view = View::Front;
    Tessellation tessellation{0, 16.0f, 64};  // adaptive, 16 px edges
};

}  // namespace

int runPlay(CommandArgs args) {
    std::string capturePath, modelPath, outDir, fpsText, size = "1280x720", expressionFile, view = "front",
                                                         tess = "adaptive", video, startText = "0", endText, device;
    bool validate = false;
    ArgParser parser("play",
                     "Plays a Live Link Face CSV capture on the face and renders every frame headless (Vulkan,\n"
                     "the expression units blended into the control nets on the GPU) to DIR/frame_00000.png, ...;\n"
                     "with --video also an MP4 (needs ffmpeg on PATH). MODEL defaults to the generic face.");
    parser.positional("ANIMATION", "a Live Link Face CSV capture", &capturePath);
    parser.positional("MODEL", "a .zsm surface model (default: the generic face)", &modelPath, false);
    parser.option("out", "DIR", "the folder for the PNG frames (required; created if missing)", &outDir);
    parser.option("fps", "N", "frames per second rendered, 1..240 (default: the capture's frame rate)", &fpsText);
    parser.option("size", "WxH", "image size in pixels (default 1280x720)", &size);
    parser.option("expressions", "FILE", "the expression units (default: assets/expressions.zex)", &expressionFile);
    parser.option("view", "front|left|right|top|3q", "camera (default front)", &view);
    parser.option("tess", "N|adaptive", "tessellation: fixed level 1..64 or adaptive (default, 16 px edges)", &tess);
    parser.option("start", "SECONDS", "first time rendered (default 0)", &startText);
    parser.option("end", "SECONDS", "render up to this time (default: the capture's end)", &endText);
    parser.option("video", "OUT.mp4", "also encode the frames as H.264 video with ffmpeg", &video);
    parser.option("device", "NAME|INDEX", "Vulkan device (default: MIMICFACE_DEVICE, else the best GPU)", &device);
    parser.flag("validate", "enable the Vulkan validation layers; fail on any error", &validate);
    if (auto exit = parser.parse(args)) return *exit;

    PlayerSettings settings;
    double fps = 0, start = 0, end = -1;
    if (outDir.empty()) throw UsageError("--out DIR is required");
    std::tie(settings.width, settings.height) = parseSize(size);
    auto v = parseView(view);
    if (!v) throw UsageError("--view: " + v.error().message);
    settings.view = *v;
    settings.tessellation.fixedLevel =
        tess == "adaptive" ? 0 : static_cast<int>(parseInteger(tess, "--tess", 1, 64));
    if (!fpsText.empty()) fps = static_cast<double>(parseInteger(fpsText, "--fps", 1, 240));
    start = parseDouble(startText, "--start");
    if (!endText.empty()) end = parseDouble(endText, "--end");
    if (start < 0 || (!endText.empty() && end <= start))
        throw UsageError("--start and --end: need 0 <= start < end");
    std::optional<std::string> ffmpeg;
    if (!video.empty() && !(ffmpeg = findOnPath("ffmpeg")))
        throw Failure("--video needs ffmpeg, which is not on PATH (Debian: apt-get install ffmpeg); no frames rendered");

    if (modelPath.empty()) modelPath = MIMICFACE_GENERIC_FACE_ZSM;
    if (expressionFile.empty()) expressionFile = (assetsDir() / "expressions.zex").string();
    auto model = readZsm(modelPath);
    if (!model) throw Failure(model.error().message);
    if (!std::filesystem::exists(expressionFile))
        throw Failure(expressionFile + ": no such file (the expression units: mimicface build-expressions writes them)");
    auto set = readExpressions(expressionFile, *model);
    if (!set) throw Failure(set.error().message);
    auto capture = readLiveLinkCsv(capturePath);
    if (!capture) throw Failure(capture.error().message);
    const Timeline& timeline = capture->timeline;
    const TimelineBinding binding = TimelineBinding::bind(timeline, *set);
    std::printf("capture %s: %d frames at %g fps%s, %.3f s, %d values clamped to [0, 1]\n", capturePath.c_str(),
                capture->frames, capture->frameRate, capture->frameRateGuessed ? " (guessed)" : "", timeline.duration(),
                capture->clampedValues);
    for (const std::string& c : capture->unknownColumns) std::printf("  unknown column skipped: %s\n", c.c_str());
    for (const std::string& c : capture->missingBlendshapes) std::printf("  missing column (zero): %s\n", c.c_str());
    for (const std::string& t : binding.unboundTracks()) std::printf("  no expression unit for track %s\n", t.c_str());

    if (fps == 0) fps = capture->frameRate;
    if (end < 0) end = timeline.duration();
    const int frames = std::max(1, static_cast<int>(std::ceil((end - start) * fps - 1e-9)));

    auto context = Context::create({validate, device, true});
    if (!context) throw Failure(context.error().message);
    std::printf("device: %s\n", (*context)->deviceName().c_str());
    const std::vector<Surface<double>> surfaces = surfacesOf(*model);
    auto scene = take(Scene::createOffscreen(**context, settings.width, settings.height, 4));
    check(scene->setSurfaces(surfaces));
    check(scene->setMorphTargets(concatenatedDeltas(*set)));
    SceneView shown;  // the camera frames the neutral face once, so that it does not move as it expresses
    shown.camera = scene->framing(settings.view);
    shown.path = SurfacePath::Tessellation;  // offline frames: exact to the pixel at any size
    shown.tessellation = settings.tessellation;
    FrameRequest readBack;
    readBack.readPixels = true;

    std::error_code ec;
    std::filesystem::create_directories(outDir, ec);
    if (ec) throw Failure(outDir + ": cannot create the folder: " + ec.message());
    std::vector<double> weights(set->units.size());
    for (int k = 0; k < frames; ++k) {
        const double t = start + k / fps;
        if (Status s = binding.evaluate(timeline, t, EndMode::Clamp, weights); !s) throw Failure(s.message());
        check(scene->setWeights(weights));
        const RenderedImage image = take(scene->renderFrame(shown, readBack)).image;
        char name[32];
        std::snprintf(name, sizeof name, "frame_%05d.png", k);
        const std::string path = (std::filesystem::path(outDir) / name).string();
        if (Status s = writePng(path, image.width, image.height, image.rgba); !s) throw Failure(s.message());
    }
    std::printf("wrote %d frames (%dx%d, %g fps, %.3f s to %.3f s) to %s\n", frames, settings.width, settings.height,
                fps, start, start + (frames - 1) / fps, outDir.c_str());
    if (validate) {
        const ValidationReport& report = (*context)->validation();
        for (const std::string& m : report.messages) std::fprintf(stderr, "validation: %s\n", m.c_str());
        std::printf("validation: %d errors, %d warnings\n", report.errors, report.warnings);
        if (report.errors > 0) return 1;
    }
    if (ffmpeg) {
        const std::string command = shellQuote(*ffmpeg) + " -loglevel error -y -framerate " + std::to_string(fps) +
                                    " -i " + shellQuote((std::filesystem::path(outDir) / "frame_%05d.png").string()) +
                                    " -c:v libx264 -pix_fmt yuv420p -vf " +
                                    shellQuote("pad=ceil(iw/2)*2:ceil(ih/2)*2") + " " + shellQuote(video);
        if (std::system(command.c_str()) != 0) throw Failure("ffmpeg failed: " + command);
        std::printf("wrote %s\n", video.c_str());
    }
    return 0;
}

}  // namespace mf::cli
