// mimicface bench gpu: the Vulkan evaluators and renderer on the device in use (lavapipe in CI).

#include "core/io/zsm.h"
#include "core/nurbs/grid_eval.h"
#include "engine/compute_evaluator.h"
#include "engine/headless_render.h"
#include "engine/mesh_renderer.h"
#include "engine/vk/check.h"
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

Camera benchCamera(std::span<const Surface<double>> surfaces, glm::vec3& centre) {
    glm::vec3 lo, hi;
    controlBox(surfaces, lo, hi);
    centre = (lo + hi) * 0.5f;
    return frameBox(lo, hi, View::ThreeQuarter, 1280.0f / 720.0f);
}

FrameSettings benchFrameSettings(const OffscreenTarget& target, std::span<const Surface<double>> surfaces) {
    FrameSettings frame;
    glm::vec3 centre;
    frame.camera = benchCamera(surfaces, centre);
    frame.viewport = target.extent();
    return frame;
}

// Median frame time (record, submit, wait) of frames at 1280 x 720, and the
// pipeline-statistics counts of one frame. beforePass records what runs before the render pass
// (the compute path's evaluation), draw the draws inside it.
RenderFigure timeFrames(Context& context, const OffscreenTarget& target, const std::string& path, int level,
                        const std::function<void(VkCommandBuffer)>& beforePass,
                        const std::function<void(VkCommandBuffer)>& draw) {
    VkQueryPoolCreateInfo queryInfo{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    queryInfo.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
    queryInfo.queryCount = 1;
    queryInfo.pipelineStatistics = VK_QUERY_PIPELINE_STATISTIC_CLIPPING_INVOCATIONS_BIT |
                                   VK_QUERY_PIPELINE_STATISTIC_TESSELLATION_EVALUATION_SHADER_INVOCATIONS_BIT;
    VkQueryPool pool = VK_NULL_HANDLE;
    vk::check(vkCreateQueryPool(context.device(), &queryInfo, nullptr, &pool), "vkCreateQueryPool");
    const vk::UniqueQueryPool ownedPool(context.device(), pool);
    const float clear[4] = {0, 0, 0, 1};
    const Timing t = measure([&] {
        context.runOnce([&](VkCommandBuffer cmd) {
            vkCmdResetQueryPool(cmd, pool, 0, 1);
            if (beforePass) beforePass(cmd);
            target.begin(cmd, clear);
            vkCmdBeginQuery(cmd, pool, 0, 0);
            draw(cmd);
            vkCmdEndQuery(cmd, pool, 0);
            vkCmdEndRenderPass(cmd);
        });
    }, 1.0);
    uint64_t counts[2] = {0, 0};  // results come in ascending bit order: clipping, then evaluations
    vk::check(vkGetQueryPoolResults(context.device(), pool, 0, 1, sizeof counts, counts, sizeof counts,
                                    VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
              "vkGetQueryPoolResults");
    return {path, level, static_cast<int>(target.samples()), t.medianSeconds * 1e3, counts[0], counts[1]};
}

RenderFigure benchTessellation(Context& context, const GpuModel& model, std::span<const Surface<double>> surfaces,
                               int level, int samples) {
    auto target = OffscreenTarget::create(context, 1280, 720, samples);
    if (!target) throw vk::VulkanError("creating the target", VK_ERROR_INITIALIZATION_FAILED);
    auto renderer = SurfaceRenderer::create(context, model, (*target)->renderPass(), (*target)->samples());
    if (!renderer) throw vk::VulkanError("creating the renderer", VK_ERROR_INITIALIZATION_FAILED);
    FrameSettings frame = benchFrameSettings(**target, surfaces);
    frame.tessellation.fixedLevel = level;
    (*renderer)->update(frame);
    return timeFrames(context, **target, "tessellation", level, {}, [&](VkCommandBuffer cmd) { (*renderer)->record(cmd); });
}

// The compute path at `grid` x `grid` vertices per surface: frames that only draw (the camera
// moved) and frames that evaluate first (an edit or a morph changed the control points).
std::vector<RenderFigure> benchCompute(Context& context, const GpuModel& model,
                                       std::span<const Surface<double>> surfaces, int grid, int samples) {
    auto target = OffscreenTarget::create(context, 1280, 720, samples);
    if (!target) throw vk::VulkanError("creating the target", VK_ERROR_INITIALIZATION_FAILED);
    auto evaluator = ComputeEvaluator::create(context, model, grid);
    if (!evaluator) throw vk::VulkanError("creating the evaluator", VK_ERROR_INITIALIZATION_FAILED);
    (*evaluator)->evaluate();
    auto renderer = MeshRenderer::create(context, **evaluator, (*target)->renderPass(), (*target)->samples());
    if (!renderer) throw vk::VulkanError("creating the mesh renderer", VK_ERROR_INITIALIZATION_FAILED);
    (*renderer)->update(benchFrameSettings(**target, surfaces));
    auto draw = [&](VkCommandBuffer cmd) { (*renderer)->record(cmd); };
    auto evaluate = [&](VkCommandBuffer cmd) { (*evaluator)->record(cmd); };
    return {timeFrames(context, **target, "compute", grid, {}, draw),
            timeFrames(context, **target, "compute+evaluate", grid, evaluate, draw)};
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
                     "MODEL defaults to the generic face, else issue 2's 8 x 8 benchmark surface.");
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
    auto model = GpuModel::create(c, surfaces);
    if (!model) throw Failure(model.error().message);

    // Compute against CPU on the same points (the compute grid's).
    auto compute = ComputeEvaluator::create(c, **model, kGrid);
    const double points = (*compute)->vertexCount();
    const Timing gpuTime = measure([&] { (*compute)->evaluate(); });
    std::vector<SurfaceGridEvaluator<float>> cpu;
    size_t largest = 0;
    for (size_t k = 0; k < surfaces.size(); ++k) {
        const SurfaceGrid& g = (*compute)->grid().surfaces[k];
        const std::vector<float> u(g.u.begin(), g.u.end()), v(g.v.begin(), g.v.end());
        cpu.push_back(*SurfaceGridEvaluator<float>::create(castSurface<float>(surfaces[k]), u, v));
        largest = std::max(largest, u.size() * v.size());
    }
    std::vector<Vec3<float>> positions(largest), normals(largest);
    const Timing cpuTime = measure([&] {
        for (const auto& e : cpu) (void)e.positionsNormals(positions, normals);
    });

    // Edit to result: one control point moved, uploaded, and the editing grid re-evaluated.
    auto editCompute = ComputeEvaluator::create(c, **model, kEditGrid);
    std::vector<Vec4<double>> edited = {surfaces[0].controlPoints[surfaces[0].controlPoints.size() / 2]};
    const Timing editTime = measure([&] {
        edited[0].z += 1e-3 * edited[0].w;
        (void)(*model)->updateControlPoints(0, static_cast<int>(surfaces[0].controlPoints.size() / 2), edited);
        (*editCompute)->evaluate();
    });

    std::vector<RenderFigure> frames;
    auto add = [&](std::vector<RenderFigure> figures) {
        for (RenderFigure& f : figures) frames.push_back(std::move(f));
    };
    for (int samples : {kEditorSamples, kRenderSamples}) {  // the floor: a frame that clears (and resolves)
        auto target = OffscreenTarget::create(c, 1280, 720, samples);
        if (target) frames.push_back(timeFrames(c, **target, "empty", 0, {}, [](VkCommandBuffer) {}));
    }
    for (int level : {4, 8, 16, 32, 0}) frames.push_back(benchTessellation(c, **model, surfaces, level, kEditorSamples));
    glm::vec3 centre;
    const float pixels = pixelsPerUnit(benchCamera(surfaces, centre), centre, 720.0f);
    const int defaultGrid = adaptiveComputeGrid(ladderSpacings(surfaces, (*model)->patches(), (*model)->seams()), pixels,
                                                kDefaultComputeEdgePixels);
    std::vector<int> grids = {17, 25, 33, 65};
    if (std::find(grids.begin(), grids.end(), defaultGrid) == grids.end()) grids.push_back(defaultGrid);
    std::sort(grids.begin(), grids.end());
    for (int grid : grids) add(benchCompute(c, **model, surfaces, grid, kEditorSamples));
    add(benchCompute(c, **model, surfaces, defaultGrid, kRenderSamples));

    if (json) {
        JsonWriter out;
        out.beginObject().key("benchmark").value("gpu").key("device").value(c.deviceName());
        out.key("model").value(modelName).key("surfaces").value(static_cast<int>(surfaces.size()));
        out.key("patches").value((*model)->patchCount()).key("grid").value(kGrid);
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
                surfaces.size(), (*model)->patchCount());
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
