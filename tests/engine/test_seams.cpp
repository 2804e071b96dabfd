// Watertightness across surfaces: the vertices that two surfaces of the generic face
// produce along their shared edges are identical, bit for bit, in the tessellation path at fixed
// and adaptive levels and in the compute path.

#include "core/io/zsm.h"
#include "engine/compute_evaluator.h"
#include "tests/engine/capture_rig.h"
#include "tests/engine/gpu_test_context.h"
#include "tests/engine/parity.h"

#include <catch2/catch.hpp>

using namespace mf;

namespace {

std::vector<Surface<double>> genericFace() {
    auto model = readZsm(std::string(MIMICFACE_ASSETS_DIR) + "/generic_face.zsm");
    REQUIRE(model.ok());
    return surfacesOf(*model);
}

// The CPU reference samples of captured vertices: (patch, coordinates) to surface parameters.
std::vector<test::SurfaceSample> samplesOf(const std::vector<Surface<double>>& surfaces, const GpuModel& model,
                                           std::span<const gpu::GpuCapturedVertex> vertices) {
    std::vector<test::SurfaceSample> samples;
    for (const gpu::GpuCapturedVertex& v : vertices)
        samples.push_back(test::patchSample(surfaces, model.patches()[static_cast<size_t>(v.coordinates.z)],
                                            v.coordinates.x, v.coordinates.y));
    return samples;
}

}  // namespace

TEST_CASE("the tessellation path meets bitwise along every seam between surfaces", "[engine][seams]") {
    auto context = test::gpuTestContext();
    const auto surfaces = genericFace();
    test::CaptureRig rig(*context, surfaces);
    for (const Tessellation tessellation :
         {Tessellation{1, 16, 64}, Tessellation{5, 16, 64}, Tessellation{0, 6, 12}, Tessellation{0, 2, 16}}) {
        rig.render(tessellation);
        const auto records = rig.renderer->capturedRecords();
        std::vector<gpu::GpuVertex> vertices;
        for (const auto& r : records) vertices.push_back({r.position, r.normal});
        const auto samples = samplesOf(surfaces, *rig.model, records);
        const test::SeamCheck seams = test::checkSeams(surfaces, samples, vertices);
        INFO("level " << tessellation.fixedLevel << ", adaptive target " << tessellation.targetEdgePixels
                      << " px: " << records.size() << " vertices, " << seams.pairs << " pairs on seams, "
                      << seams.differing << " differ (by up to " << seams.largestGap << " cm)");
        CHECK(seams.pairs > 2000);
        for (auto [i, j] : seams.firstDiffering)
            for (size_t k : {i, j})
                UNSCOPED_INFO("differs: patch " << records[k].coordinates.z << " at (" << records[k].coordinates.x
                                                << ", " << records[k].coordinates.y << ") of surface "
                                                << samples[k].surface);
        CHECK(seams.differing == 0);
        // Still the surfaces the CPU evaluates (positions; normals are the parity tests' concern).
        CHECK(test::compareWithReference(surfaces, samples, vertices).maxPositionError <= 2e-6);
    }
    test::requireNoValidationErrors(*context);
}

TEST_CASE("the compute path meets bitwise along every seam between surfaces", "[engine][seams]") {
    auto context = test::gpuTestContext();
    const auto surfaces = genericFace();
    auto model = GpuModel::create(*context, surfaces);
    REQUIRE(model.ok());
    for (int grid : {5, 25, 65}) {
        auto compute = ComputeEvaluator::create(*context, **model, grid);
        REQUIRE(compute.ok());
        (*compute)->evaluate();
        const auto vertices = (*compute)->readVertices();
        const auto samples = test::gridSamples((*compute)->grid());
        const test::SeamCheck seams = test::checkSeams(surfaces, samples, vertices);
        INFO("grid " << grid << ": " << vertices.size() << " vertices, " << seams.pairs << " pairs on seams, "
                     << seams.differing << " differ (by up to " << seams.largestGap << " cm)");
        CHECK(seams.pairs > 20 * grid);
        for (auto [i, j] : seams.firstDiffering)
            for (size_t k : {i, j})
                UNSCOPED_INFO("differs: surface " << samples[k].surface << " at (" << samples[k].u << ", "
                                                  << samples[k].v << ")");
        CHECK(seams.differing == 0);
        CHECK(test::compareWithReference(surfaces, samples, vertices).maxPositionError <= 2e-6);
    }
    test::requireNoValidationErrors(*context);
}
