// An expressed face blended on the GPU (MorphBlender, then the compute evaluator) equals the face
// posed on the CPU (core/model/expression_pose.h poseFace, double) within the engine's parity bound.

#include "core/io/expression_file.h"
#include "core/io/zsm.h"
#include "core/model/expression_pose.h"
#include "engine/compute_evaluator.h"
#include "engine/morph_blender.h"
#include "tests/core/anim/synthetic_expressions.h"
#include "tests/engine/gpu_test_context.h"
#include "tests/engine/parity.h"

#include <catch2/catch.hpp>

#include <filesystem>

using namespace mf;

namespace {

const std::string kAssets = MIMICFACE_ASSETS_DIR;

// Whether the reference normal at the sample is a limit (surface.h's degenerate rule).
bool atCollapsedEdge(const Surface<double>& s, const test::SurfaceSample& sample) {
    const auto d = surfaceDerivatives(s, sample.u, sample.v, 1);
    const Vec3<double> n = glm::cross(d[1][0], d[0][1]);
    const double uRange = s.uEnd() - s.uStart(), vRange = s.vEnd() - s.vStart(), diagonal = controlNetDiagonal(s);
    return normalIsDegenerate(glm::dot(n, n), glm::dot(d[1][0], d[1][0]), glm::dot(d[0][1], d[0][1]), uRange * uRange,
                              vRange * vRange, diagonal * diagonal);
}

void checkParity(Context& context, const SurfaceModel& neutral, const ExpressionSet& set,
                 const std::vector<std::vector<double>>& frames) {
    constexpr int kGrid = 17;
    auto model = GpuModel::create(context, surfacesOf(neutral));
    REQUIRE(model.ok());
    const std::vector<DeltaNet> deltas = concatenatedDeltas(set);
    auto blender = MorphBlender::create(context, **model, deltas);
    REQUIRE(blender.ok());
    auto compute = ComputeEvaluator::create(context, **model, kGrid);
    REQUIRE(compute.ok());
    for (const std::vector<double>& weights : frames) {
        REQUIRE((*blender)->setWeights(weights).ok());
        context.runOnce([&](VkCommandBuffer cmd) {
            (*blender)->record(cmd);
            (*compute)->record(cmd);
        });
        std::vector<ExpressionWeight> named;
        for (size_t u = 0; u < set.units.size(); ++u) named.push_back({set.units[u].name, weights[u]});
        auto posed = poseFace(neutral, set, named);
        REQUIRE(posed.ok());
        const auto expected = surfacesOf(*posed);
        const std::vector<test::SurfaceSample> samples = test::gridSamples((*compute)->grid());
        const std::vector<gpu::GpuVertex> vertices = (*compute)->readVertices();
        const test::Parity parity = test::compareWithReference(expected, samples, vertices);
        // Normals where du x dv degenerates (collapsed edges: the eyes' and lips' corners) are limits,
        // taken at a nudged parameter (1e-7 of the range in double, 1e-4 in float): apart.
        std::vector<test::SurfaceSample> regular, degenerate;
        std::vector<gpu::GpuVertex> regularVertices, degenerateVertices;
        for (size_t k = 0; k < samples.size(); ++k) {
            const bool at = atCollapsedEdge(expected[static_cast<size_t>(samples[k].surface)], samples[k]);
            (at ? degenerate : regular).push_back(samples[k]);
            (at ? degenerateVertices : regularVertices).push_back(vertices[k]);
        }
        const test::Parity plain = test::compareWithReference(expected, regular, regularVertices);
        const test::Parity limit = test::compareWithReference(expected, degenerate, degenerateVertices);
        INFO("position " << parity.maxPositionError << " of the diagonal; normal " << plain.maxNormalDegrees
                         << " degrees (" << regular.size() << " samples), at collapsed edges " << limit.maxNormalDegrees
                         << " (" << degenerate.size() << "); worst regular normal on surface "
                         << plain.worstNormal.surface << " at (" << plain.worstNormal.u << ", " << plain.worstNormal.v
                         << "), at a collapsed edge on surface " << limit.worstNormal.surface << " at ("
                         << limit.worstNormal.u << ", " << limit.worstNormal.v << ")");
        // Positions: the compute evaluator's parity bound. Normals: float's own precision on this
        // face, which the neutral face already shows (measured: 0.07 degrees, at the nose's
        // corner, among its narrowest knot spans; 0.26 at collapsed edges; expressed up to 0.03
        // and 2.1, at the lower lip's collapsed corner, where the lips' knot beside the mouth line
        // makes the first span narrow and the normal turn fast, so the GPU's larger nudge sees
        // a different normal).
        CHECK(parity.maxPositionError <= 2e-6);
        CHECK(plain.maxNormalDegrees <= 0.1);
        CHECK(limit.maxNormalDegrees <= 2.5);
    }
}

}  // namespace

TEST_CASE("a GPU-blended expressed face equals the CPU-posed face", "[engine][expressions]") {
    auto context = test::gpuTestContext();
    auto neutral = readZsm(kAssets + "/generic_face.zsm");
    REQUIRE(neutral.ok());
    const ExpressionSet set = test::syntheticExpressions(*neutral);
    checkParity(*context, *neutral, set, {{1, 0, 0}, {0.8, 0.5, 0.3}, {0, 0, 1}, {0, 0, 0}});
    test::requireNoValidationErrors(*context);
}

TEST_CASE("the fitted expression units blend on the GPU as on the CPU", "[engine][expressions]") {
    const std::string path = kAssets + "/expressions.zex";
    if (!std::filesystem::exists(path)) {
        WARN("no " << path << " yet (mimicface build-expressions writes it): only the synthetic units were checked");
        return;
    }
    auto context = test::gpuTestContext();
    auto neutral = readZsm(kAssets + "/generic_face.zsm");
    REQUIRE(neutral.ok());
    auto set = readExpressions(path, *neutral);
    REQUIRE(set.ok());
    const size_t n = set->units.size();
    std::vector<double> all(n, 1.0 / 3), ramp(n);
    for (size_t u = 0; u < n; ++u) ramp[u] = double(u % 5) / 4;
    checkParity(*context, *neutral, *set, {all, ramp});
    test::requireNoValidationErrors(*context);
}
