// mimicface bench: benchmarks that print figures (never timed assertions in tests).
//   cpu-eval  grid evaluation of a rational bicubic surface (positions, positions + normals)
//   fit       reverse computation of 34 curves of 5-25 points

#include "core/nurbs/grid_eval.h"
#include "core/nurbs/interpolate.h"
#include "ui/bench_support.h"
#include "ui/cli/args.h"
#include "ui/cli/json.h"
#include "ui/commands.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <random>
#include <stdexcept>
#include <thread>

namespace mf::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct EvalFigures {
    double positions = 0, positionsNormals = 0, prepareMs = 0;  // points per second (median run)
    double positionsBest = 0, positionsNormalsBest = 0;
};

template <class T>
EvalFigures benchGrid(const Surface<double>& surface, int grid, int threads) {
    std::vector<T> params(static_cast<size_t>(grid));
    for (int i = 0; i < grid; ++i) params[static_cast<size_t>(i)] = T(i) / T(grid - 1);
    const Surface<T> s = castSurface<T>(surface);
    const auto prepareStart = Clock::now();
    auto evaluator = SurfaceGridEvaluator<T>::create(s, params, params);
    if (!evaluator) throw std::runtime_error(evaluator.error().message);  // the benchmark surface is valid
    EvalFigures f;
    f.prepareMs = std::chrono::duration<double, std::milli>(Clock::now() - prepareStart).count();
    std::vector<Vec3<T>> positions(evaluator->numPoints()), normals(evaluator->numPoints());
    const double points = static_cast<double>(evaluator->numPoints());
    const Timing p = measure([&] { (void)evaluator->positions(positions, threads); });
    const Timing pn = measure([&] { (void)evaluator->positionsNormals(positions, normals, threads); });
    f.positions = points / p.medianSeconds;
    f.positionsBest = points / p.bestSeconds;
    f.positionsNormals = points / pn.medianSeconds;
    f.positionsNormalsBest = points / pn.bestSeconds;
    return f;
}

int benchCpuEval(CommandArgs args) {
    bool json = false;
    std::string gridText = "512", threadsText = "1";
    ArgParser parser("bench cpu-eval",
                     "Grid evaluation of a rational bicubic surface (8 x 8 control points, knots\n"
                     "{0,0,0,0,.2,.4,.6,.8,1,1,1,1}, weights in [1, 2]) with the CPU evaluator: points per second\n"
                     "for positions and for positions + normals, float and double (median of >= 7 runs).");
    parser.flag("json", "print one JSON object", &json);
    parser.option("grid", "N", "evaluate an N x N grid (default 512)", &gridText);
    parser.option("threads", "N", "worker threads (default 1)", &threadsText);
    if (auto exit = parser.parse(args)) return *exit;
    int grid = 0, threads = 0;
    grid = static_cast<int>(parseInteger(gridText, "--grid", 2, 8192));
    threads = static_cast<int>(parseInteger(threadsText, "--threads", 1, 256));
    const Surface<double> surface = benchmarkSurface();
    const EvalFigures f = benchGrid<float>(surface, grid, threads);
    const EvalFigures d = benchGrid<double>(surface, grid, threads);
    if (json) {
        JsonWriter out;
        out.beginObject().key("benchmark").value("cpu-eval").key("grid").value(grid).key("threads").value(threads);
        out.key("positions_float_pts_per_s")
            .value(f.positions)
            .key("positions_normals_float_pts_per_s")
            .value(f.positionsNormals);
        out.key("positions_double_pts_per_s")
            .value(d.positions)
            .key("positions_normals_double_pts_per_s")
            .value(d.positionsNormals);
        out.key("best_run").beginObject().key("positions_float_pts_per_s").value(f.positionsBest);
        out.key("positions_normals_float_pts_per_s")
            .value(f.positionsNormalsBest)
            .key("positions_double_pts_per_s")
            .value(d.positionsBest);
        out.key("positions_normals_double_pts_per_s").value(d.positionsNormalsBest).endObject();
        out.key("prepare_ms")
            .beginObject()
            .key("float")
            .value(f.prepareMs)
            .key("double")
            .value(d.prepareMs)
            .endObject();
        writeMachine(out);
        out.endObject();
        std::puts(out.str().c_str());
    } else {
        std::printf("cpu-eval: %d x %d grid, rational bicubic 8 x 8, %d thread(s), median run (best run)\n", grid, grid,
                    threads);
        std::printf("  positions          float  %7.1f M points/s (%.1f)\n", f.positions / 1e6, f.positionsBest / 1e6);
        std::printf("  positions+normals  float  %7.1f M points/s (%.1f)\n", f.positionsNormals / 1e6,
                    f.positionsNormalsBest / 1e6);
        std::printf("  positions          double %7.1f M points/s (%.1f)\n", d.positions / 1e6, d.positionsBest / 1e6);
        std::printf("  positions+normals  double %7.1f M points/s (%.1f)\n", d.positionsNormals / 1e6,
                    d.positionsNormalsBest / 1e6);
        std::printf("  machine: %s\n", cpuName().c_str());
    }
    return 0;
}

// 34 curves like the face's features: 5 to 25 points on smooth space curves, seeded.
std::vector<std::vector<glm::dvec3>> benchmarkCurveData() {
    std::mt19937 rng(34);
    std::uniform_real_distribution<double> jitter(-0.05, 0.05), radius(2.0, 8.0);
    std::vector<std::vector<glm::dvec3>> curves;
    for (int c = 0; c < 34; ++c) {
        const int count = 5 + (c * 7) % 21;
        const double r = radius(rng);
        std::vector<glm::dvec3> points;
        for (int k = 0; k < count; ++k) {
            const double a = 2.5 * k / (count - 1);
            points.emplace_back(r * std::cos(a) + jitter(rng), r * std::sin(a) + jitter(rng),
                                0.3 * c + a + jitter(rng));
        }
        curves.push_back(std::move(points));
    }
    return curves;
}

int benchFit(CommandArgs args) {
    bool json = false;
    ArgParser parser("bench fit",
                     "Reverse computation of 34 cubic curves of 5 to 25 points each (chord length, Bessel ends),\n"
                     "including the residual check; milliseconds for all 34 (median of >= 7 runs).");
    parser.flag("json", "print one JSON object", &json);
    if (auto exit = parser.parse(args)) return *exit;
    const auto data = benchmarkCurveData();
    int points = 0;
    for (const auto& d : data) points += static_cast<int>(d.size());
    double worstResidual = 0;
    const Timing t = measure([&] {
        for (const auto& d : data) {
            auto fit = interpolateCurve(d);
            worstResidual = std::max(worstResidual, fit ? fit->maxResidual : 1e300);
        }
    });
    const double ms = t.medianSeconds * 1e3;
    if (json) {
        JsonWriter out;
        out.beginObject().key("benchmark").value("fit").key("curves").value(34).key("points").value(points);
        out.key("fit_34_curves_ms").value(ms).key("fit_34_curves_best_ms").value(t.bestSeconds * 1e3);
        out.key("per_curve_us").value(ms * 1e3 / 34).key("max_residual").value(worstResidual);
        writeMachine(out);
        out.endObject();
        std::puts(out.str().c_str());
    } else {
        std::printf(
            "fit: 34 curves, %d points: %.3f ms for all (median; best %.3f ms), %.1f us per curve, max residual %.2g\n",
            points, ms, t.bestSeconds * 1e3, ms * 1e3 / 34, worstResidual);
    }
    return 0;
}

}  // namespace

int runBench(CommandArgs args) {
    static constexpr const char* usage =
        "usage: mimicface bench <cpu-eval|fit|gpu|playback|shape> [--json]\n\n"
        "  cpu-eval  CPU grid evaluation of a rational bicubic surface, points per second\n"
        "  fit       reverse computation of 34 curves, milliseconds\n"
        "  gpu       Vulkan compute evaluation, tessellated rendering, edit-to-result time\n"
        "  playback  expression playback (timeline, GPU morphs, 1280x720 frames), fps\n"
        "  shape     a soft drag and a shape slider, edit to frame; the identity baked or blended\n";
    if (args.empty()) throw UsageError(std::string("which benchmark?\n\n") + usage);
    if (args[0] == "--help" || args[0] == "-h") {
        std::fputs(usage, stdout);
        return 0;
    }
    if (args[0] == "cpu-eval") return benchCpuEval(args.subspan(1));
    if (args[0] == "fit") return benchFit(args.subspan(1));
    if (args[0] == "gpu") return benchGpu(args.subspan(1));
    if (args[0] == "playback") return benchPlayback(args.subspan(1));
    if (args[0] == "shape") return benchShape(args.subspan(1));
    throw UsageError("unknown benchmark '" + args[0] + "'\n\n" + usage);
}

}  // namespace mf::cli
