#include "engine/compute_evaluator.h"
#include "engine/morph_blender.h"
#include "tests/engine/gpu_test_context.h"
#include "tests/engine/parity.h"
#include "tests/engine/sheet_model.h"

#include <catch2/catch.hpp>

#include <random>

using namespace mf;

namespace {

// The surfaces with their control points blended on the CPU (core/model/morph.h).
std::vector<Surface<double>> blendOnCpu(std::vector<Surface<double>> surfaces, std::span<const DeltaNet> deltas,
                                        std::span<const double> weights) {
    std::vector<Vec4<double>> all;
    for (const auto& s : surfaces) all.insert(all.end(), s.controlPoints.begin(), s.controlPoints.end());
    auto blended = blendMorphs(all, deltas, weights);
    REQUIRE(blended.ok());
    size_t next = 0;
    for (auto& s : surfaces)
        for (auto& p : s.controlPoints) p = (*blended)[next++];
    return surfaces;
}

// Blends with `weights` and evaluates on the GPU, against the CPU blend evaluated in double.
test::Parity blendAndCompare(Context& context, MorphBlender& blender, const ComputeEvaluator& compute,
                             const std::vector<Surface<double>>& surfaces, std::span<const DeltaNet> deltas,
                             std::span<const double> weights) {
    REQUIRE(blender.setWeights(weights).ok());
    context.runOnce([&](VkCommandBuffer cmd) {
        blender.record(cmd);
        compute.record(cmd);
    });
    const auto expected = blendOnCpu(surfaces, deltas, weights);
    return test::compareWithReference(expected, test::gridSamples(compute.grid()), compute.readVertices());
}

}  // namespace

TEST_CASE("GPU morph blending equals the CPU blend, frame after frame", "[engine][morph-blender]") {
    auto context = test::gpuTestContext();
    const auto surfaces = test::sheetModel();
    auto model = GpuModel::create(*context, surfaces);
    REQUIRE(model.ok());
    std::mt19937 rng(91);
    std::uniform_real_distribution<double> offset(-0.2, 0.2), weightDelta(-0.2, 0.2);
    std::vector<DeltaNet> deltas(3, DeltaNet(static_cast<size_t>((*model)->controlPointCount())));
    for (auto& net : deltas)
        for (auto& d : net) d = glm::dvec4(offset(rng), offset(rng), offset(rng), weightDelta(rng));
    auto blender = MorphBlender::create(*context, **model, deltas);
    REQUIRE(blender.ok());
    auto compute = ComputeEvaluator::create(*context, **model, 17);
    for (const std::vector<double>& weights : {std::vector<double>{0.7, -0.3, 1.2}, {0.0, 0.0, 0.0}, {1.0, 1.0, 0.5}}) {
        const test::Parity parity = blendAndCompare(*context, **blender, **compute, surfaces, deltas, weights);
        INFO("weights " << weights[0] << " " << weights[1] << " " << weights[2] << ": position "
                        << parity.maxPositionError << ", normal " << parity.maxNormalDegrees);
        CHECK(parity.maxPositionError <= 2e-6);
        CHECK(parity.maxNormalDegrees <= 0.01);
    }
    test::requireNoValidationErrors(*context);
}

TEST_CASE("local morph targets blend exactly where they move points, past 32 targets", "[engine][morph-blender]") {
    // The blender skips a target on the workgroups' blocks of 64 points where all its deltas are
    // zero: targets that move a few points in some blocks, with the 34th target in the second
    // word of the block masks.
    auto context = test::gpuTestContext();
    const auto surfaces = test::sheetModel();
    auto model = GpuModel::create(*context, surfaces);
    const size_t count = static_cast<size_t>((*model)->controlPointCount());
    REQUIRE(count > 130);
    std::vector<DeltaNet> deltas(34, DeltaNet(count, glm::dvec4(0.0)));
    for (size_t i : {size_t(5), size_t(63), size_t(64), count - 1}) deltas[33][i] = glm::dvec4(0.1, -0.2, 0.3, 0.05);
    deltas[0][70] = glm::dvec4(0.0, 0.0, 0.4, 0.0);
    deltas[31][128] = glm::dvec4(-0.3, 0.0, 0.0, 0.0);
    auto blender = MorphBlender::create(*context, **model, deltas);
    REQUIRE(blender.ok());
    auto compute = ComputeEvaluator::create(*context, **model, 17);
    std::vector<double> weights(34, 0.5);
    weights[31] = 1.0;
    const test::Parity parity = blendAndCompare(*context, **blender, **compute, surfaces, deltas, weights);
    CHECK(parity.maxPositionError <= 2e-6);
    CHECK(parity.maxNormalDegrees <= 0.01);
    test::requireNoValidationErrors(*context);
}

TEST_CASE("bad morph data is refused", "[engine][morph-blender]") {
    auto context = test::gpuTestContext();
    auto model = GpuModel::create(*context, test::sheetModel());
    CHECK(MorphBlender::create(*context, **model, {}).error().message == "no morph targets");
    std::vector<DeltaNet> wrong = {DeltaNet(5)};
    CHECK(MorphBlender::create(*context, **model, wrong).error().message.find("morph target 0 has 5 deltas for") == 0);
    std::vector<DeltaNet> deltas = {DeltaNet(static_cast<size_t>((*model)->controlPointCount()))};
    deltas[0][3].y = NAN;
    CHECK(MorphBlender::create(*context, **model, deltas).error().message == "morph target 0 has a non-finite delta");
    deltas[0][3].y = 0;
    auto blender = MorphBlender::create(*context, **model, deltas);
    const std::vector<double> two = {1, 2}, nan = {NAN};
    CHECK((*blender)->setWeights(two).message() == "2 weights for 1 morph targets");
    CHECK((*blender)->setWeights(nan).message() == "morph weight 0 is not finite");
    test::requireNoValidationErrors(*context);
}
