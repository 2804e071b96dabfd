// mimicface bench gpu: the Vulkan evaluators and renderer on the device in use (lavapipe in CI).

#include "core/io/zsm.h"
#include "core/nurbs/grid_eval.h"
#include "engine/scene.h"
#include "ui/bench_support.h"
#include "ui/cli/args.h"
#include "ui/commands.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>

namespace mf::cli {
namespace {

constexpr int kGrid = 512;        // compute and CPU grid per surface, as bench cpu-eval
constexpr int kEditGrid = 64;     // the editor's adaptive grid zoomed in about 4x (17 at the framed view)
constexpr int kEditorSamples = 1;  // the editor's window: one sample per pixel (engine/swapchain.cpp)
constexpr int kRenderSamples = 4;  // mimicface render and play: MSAA 4x

struct RenderFigure {
    std::string path;  // tessellation, compute (draw only), compute+evaluate
    int level;         // tessellation level (0: adaptive) or compute grid
    int samples;       // per pixel
    double frameMs;
    uint64_t triangles, evaluations;
};

// The editing default: the compute path at the editor's adaptive grid for this view (samples about
// kDefaultComputeEdgePixels apart on screen), one sample per pixel, only drawn (the camera moved).
bool isDefault(const RenderFigure& f, int defaultGrid) {
    return f.path == "compute" && f.level == defaultGrid && f.samples == kEditorSamples;
}

// A scene of the surfaces at 1280 x 720 and its three-quarter view.
struct BenchScene {
    std::unique_ptr<Scene> scene;
    SceneView view;
};

Result<BenchScene> benchScene(Context& context, std::span<const Surface<double>> surfaces, int samples) {
    auto scene = Scene::createOffscreen(context, 1280, 720, samples);
    if (!scene) return scene.error();
    if (Status s = (*scene)->setSurfaces(surfaces); !s) return s.error();
    BenchScene b{std::move(*scene), {}};
    b.view.camera = b.scene->framing(View::ThreeQuarter);
    return b;
}

// Median frame time (record, submit, wait) of frames of `view`, and the pipeline-statistics
// counts of one frame. evaluate: every surface evaluated again first (an edit or a morph changed
// the control points).
RenderFigure timeFrames(BenchScene& b, const SceneView& view, const std::string& path, int level, bool evaluate) {
    const Timing t = measure([&] {
        if (evaluate) b.scene->reevaluateAll();
        (void)b.scene->renderFrame(view);
        b.scene->finish();
    }, 1.0);
    const FrameStatistics& counts = b.scene->statistics();
    const uint64_t triangles = view.drawSurfaces ? counts.triangles : 0;
    const uint64_t evaluations = view.drawSurfaces ? counts.tessellationEvaluations : 0;
    return {path, level, static_cast<int>(b.scene->samples()), t.medianSeconds * 1e3, triangles, evaluations};
}

RenderFigure benchTessellation(BenchScene& b, int level) {
    SceneView view = b.view;
    view.path = SurfacePath::Tessellation;
    view.tessellation.fixedLevel = level;
    return timeFrames(b, view, "tessellation", level, false);
}

// The compute path at `grid` x `grid` vertices per surface: frames that only draw (the camera
// moved) and frames that evaluate first (an edit or a morph changed the control points).
Result<std::vector<RenderFigure>> benchCompute(BenchScene& b, int grid) {
    if (Status s = b.scene->setComputeGrid(grid); !s) return s.error();
    SceneView view = b.view;
    view.path = SurfacePath::Compute;
    return std::vector<RenderFigure>{timeFrames(b, view, "compute", grid, false),
                                     timeFrames(b, view, "compute+evaluate", grid, true)};
}

}  // namespace

int benchGpu(CommandArgs args) {
    bool json = false;
    std::string modelPath, device;
    ArgParser parser("bench gpu",
                     "On the Vulkan device: compute evaluation throughput (positions + normals, 512 x 512 per\n"
                     "surface) against the CPU grid evaluator (float, one thread) on the same points; the time\n"
                     "from a control-point edit to the evaluated result; frames at 1280 x 720 as the editor draws\n"
                     "them (one sample per pixel): tessellated at fixed levels 4, 8, 16, 32 and adaptive (16 px\n"
                     "edges), and on compute grids 17, 25, 33, 65 and the editor's adaptive grid for this view\n"
                     "(the editing default), with triangles per frame; the default and an empty frame again\n"
                     "with MSAA 4x, as mimicface render draws them.\n"
                     "MODEL defaults to the generic face, else the 8 x 8 benchmark surface of bench cpu-eval.");
    parser.positional("MODEL", "a .zsm surface model", &modelPath, false);
    parser.option("device", "NAME|INDEX", "Vulkan device", &device);
    parser.flag("json", "print one JSON object", &json);
    if (auto exit = parser.parse(args)) return *exit;

    std::vector<Surface<double>> surfaces;
    std::string modelName = "benchmark surface 8 x 8";
    if (modelPath.empty() && std::filesystem::exists(MIMICFACE_GENERIC_FACE_ZSM))
        modelPath = MIMICFACE_GENERIC_FACE_ZSM;
    if (!modelPath.empty()) {
        auto model = readZsm(modelPath);
        if (!model) throw Failure(model.error().message);
        surfaces = surfacesOf(*model);
        modelName = modelPath;
    } else {
        surfaces.push_back(benchmarkSurface());
    }
    auto context = Context::create({false, device, true});
    if (!context) throw Failure(context.error().message);
    Context& c = **context;
    BenchScene editorScene = take(benchScene(c, surfaces, kEditorSamples));
    BenchScene renderScene = take(benchScene(c, surfaces, kRenderSamples));
    Scene& scene = *editorScene.scene;
    // The editor's adaptive grid for this view, chosen afresh (no grid in use to keep).
    const auto [lo, hi] = controlPointBounds(std::span<const Surface<double>>(surfaces));
    const float pixels = pixelsPerUnit(editorScene.view.camera, glm::vec3((lo + hi) * 0.5), 720.0f);
    const int defaultGrid = scene.adaptiveComputeGrid(pixels, kDefaultComputeEdgePixels);

    // Compute against CPU on the same points (the compute grid's).
    check(scene.setComputeGrid(kGrid));
    const double points = scene.computeVertexCount();
    const Timing gpuTime = measure([&] {
        scene.reevaluateAll();
        (void)scene.evaluate();
    });
    std::vector<SurfaceGridEvaluator<float>> cpu;
    size_t largest = 0;
    for (size_t k = 0; k < surfaces.size(); ++k) {
        const SurfaceGrid& g = scene.evaluator()->grid().surfaces[k];
        const std::vector<float> u(g.u.begin(), g.u.end()), v(g.v.begin(), g.v.end());
        cpu.push_back(*SurfaceGridEvaluator<float>::create(castSurface<float>(surfaces[k]), u, v));
        largest = std::max(largest, u.size() * v.size());
    }
    std::vector<Vec3<float>> positions(largest), normals(largest);
    const Timing cpuTime = measure([&] {
        for (const auto& e : cpu) (void)e.positionsNormals(positions, normals);
    });

    // Edit to result: one control point moved, uploaded, and the editing grid re-evaluated.
    check(scene.setComputeGrid(kEditGrid));
    std::vector<Vec4<double>> edited = {surfaces[0].controlPoints[surfaces[0].controlPoints.size() / 2]};
    const Timing editTime = measure([&] {
        edited[0].z += 1e-3 * edited[0].w;
        (void)scene.updateControlPoints(0, static_cast<int>(surfaces[0].controlPoints.size() / 2), edited);
        scene.reevaluateAll();
        (void)scene.evaluate();
    });

    std::vector<RenderFigure> frames;
    auto add = [&](Result<std::vector<RenderFigure>> figures) {
        for (RenderFigure& f : take(std::move(figures))) frames.push_back(std::move(f));
    };
    for (BenchScene* b : {&editorScene, &renderScene}) {  // the floor: a frame that clears (and resolves)
        SceneView empty = b->view;
        empty.drawSurfaces = false;
        empty.path = SurfacePath::Tessellation;  // nothing to evaluate either
        frames.push_back(timeFrames(*b, empty, "empty", 0, false));
    }
    for (int level : {4, 8, 16, 32, 0}) frames.push_back(benchTessellation(editorScene, level));
    std::vector<int> grids = {17, 25, 33, 65};
    if (std::find(grids.begin(), grids.end(), defaultGrid) == grids.end()) grids.push_back(defaultGrid);
    std::sort(grids.begin(), grids.end());
    for (int grid : grids) add(benchCompute(editorScene, grid));
    add(benchCompute(renderScene, defaultGrid));

    if (json) {
        JsonWriter out;
        out.beginObject().key("benchmark").value("gpu").key("device").value(c.deviceName());
        out.key("model").value(modelName).key("surfaces").value(static_cast<int>(surfaces.size()));
        out.key("patches").value(scene.patchCount()).key("grid").value(kGrid);
        out.key("compute_pts_per_s").value(points / gpuTime.medianSeconds);
        out.key("cpu_grid_pts_per_s").value(points / cpuTime.medianSeconds);
        out.key("default_grid").value(defaultGrid).key("default_sample_pixels").value(kDefaultComputeEdgePixels);
        out.key("edit_grid").value(kEditGrid).key("edit_to_result_ms").value(editTime.medianSeconds * 1e3);
        out.key("render").beginArray();
        for (const RenderFigure& f : frames) {
            out.beginObject().key("path").value(f.path);
            if (f.path == "tessellation" && f.level == 0)
                out.key("tess").value("adaptive");
            else if (f.path != "empty")
                out.key(f.path == "tessellation" ? "tess" : "grid").value(f.level);
            out.key("samples").value(f.samples).key("frame_ms").value(f.frameMs).key("triangles").value(static_cast<long long>(f.triangles));
            out.key("evaluations").value(static_cast<long long>(f.evaluations));
            out.key("default").value(isDefault(f, defaultGrid)).endObject();
        }
        out.endArray();
        writeMachine(out);
        out.endObject();
        std::puts(out.str().c_str());
        return 0;
    }
    std::printf("bench gpu on %s, model %s (%zu surfaces, %d patches)\n", c.deviceName().c_str(), modelName.c_str(),
                surfaces.size(), scene.patchCount());
    std::printf("  compute evaluation  %7.1f M points/s (positions + normals, %d x %d per surface)\n",
                points / gpuTime.medianSeconds / 1e6, kGrid, kGrid);
    std::printf("  CPU grid evaluator  %7.1f M points/s (float, one thread, same points)\n",
                points / cpuTime.medianSeconds / 1e6);
    std::printf("  edit to result      %7.2f ms (one control point, %d x %d grid per surface)\n",
                editTime.medianSeconds * 1e3, kEditGrid, kEditGrid);
    for (const RenderFigure& f : frames)
        std::printf("  frame 1280x720 x%d %-16s %s %-8s %7.2f ms  %8llu triangles%s\n", f.samples, f.path.c_str(),
                    f.path == "tessellation" ? "tess" : f.path == "empty" ? "    " : "grid",
                    f.path == "empty" ? "" : f.level > 0 ? std::to_string(f.level).c_str() : "adaptive", f.frameMs,
                    static_cast<unsigned long long>(f.triangles), isDefault(f, defaultGrid) ? "  (default)" : "");
    return 0;
}

}  // namespace mf::cli
