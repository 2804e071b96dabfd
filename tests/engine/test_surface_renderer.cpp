#include "tests/engine/capture_rig.h"
#include "tests/engine/gpu_test_context.h"
#include "tests/engine/parity.h"
#include "tests/engine/sheet_model.h"

#include <catch2/catch.hpp>

#include <cstring>

using namespace mf;

TEST_CASE("the evaluation stage matches the CPU double reference", "[engine][surface-renderer]") {
    auto context = test::gpuTestContext();
    const auto surfaces = test::sheetModel();
    test::CaptureRig rig(*context, surfaces);
    for (int level : {1, 8, 17}) {
        const auto vertices = rig.capture(level);
        const auto& patches = rig.model->patches();
        REQUIRE(vertices.size() == patches.size() * (level + 1) * (level + 1));
        std::vector<test::SurfaceSample> samples;
        for (const gpu::GpuPatch& p : patches)
            for (int i = 0; i <= level; ++i)
                for (int j = 0; j <= level; ++j)
                    samples.push_back(test::patchSample(surfaces, p, double(i) / level, double(j) / level));
        const test::Parity parity = test::compareWithReference(surfaces, samples, vertices);
        INFO("level " << level << ": max position error " << parity.maxPositionError << " x diagonal, normal angle "
                      << parity.maxNormalDegrees << " degrees");
        CHECK(parity.maxPositionError <= 2e-6);
        CHECK(parity.maxNormalDegrees <= 0.01);
    }
    test::requireNoValidationErrors(*context);
}

TEST_CASE("patches sharing an edge produce bitwise identical vertices along it", "[engine][surface-renderer]") {
    auto context = test::gpuTestContext();
    const auto surfaces = test::sheetModel();
    const int level = 12, n = level + 1;
    test::CaptureRig rig(*context, surfaces);
    const auto vertices = rig.capture(level);
    const auto& patches = rig.model->patches();
    auto vertex = [&](size_t patch, int i, int j) -> const gpu::GpuVertex& {
        return vertices[patch * n * n + static_cast<size_t>(i * n + j)];
    };
    int sharedEdges = 0;
    for (size_t a = 0; a < patches.size(); ++a)
        for (size_t b = 0; b < patches.size(); ++b) {
            const gpu::GpuPatch &pa = patches[a], &pb = patches[b];
            if (pa.surface != pb.surface) continue;
            const bool uNeighbour =
                pa.spanV == pb.spanV && pb.spanU > pa.spanU &&
                surfaces[static_cast<size_t>(pa.surface)].knotsU[static_cast<size_t>(pa.spanU + 1)] ==
                    surfaces[static_cast<size_t>(pb.surface)].knotsU[static_cast<size_t>(pb.spanU)];
            const bool vNeighbour =
                pa.spanU == pb.spanU && pb.spanV > pa.spanV &&
                surfaces[static_cast<size_t>(pa.surface)].knotsV[static_cast<size_t>(pa.spanV + 1)] ==
                    surfaces[static_cast<size_t>(pb.surface)].knotsV[static_cast<size_t>(pb.spanV)];
            if (!uNeighbour && !vNeighbour) continue;
            ++sharedEdges;
            for (int k = 0; k <= level; ++k) {
                const gpu::GpuVertex& x = uNeighbour ? vertex(a, level, k) : vertex(a, k, level);
                const gpu::GpuVertex& y = uNeighbour ? vertex(b, 0, k) : vertex(b, k, 0);
                CHECK(std::memcmp(&x, &y, sizeof x) == 0);
            }
        }
    CHECK(sharedEdges > 20);
    test::requireNoValidationErrors(*context);
}

TEST_CASE("draws are split below lavapipe's 65,535 evaluation vertices", "[engine][surface-renderer]") {
    auto context = test::gpuTestContext();
    const auto surfaces = test::sheetModel();
    auto model = GpuModel::create(*context, surfaces);
    auto target = OffscreenTarget::create(*context, 64, 64, 1);
    auto renderer = SurfaceRenderer::create(*context, **model, (*target)->renderPass(), (*target)->samples());
    REQUIRE(renderer.ok());
    FrameSettings frame;
    for (auto [level, perDraw] : {std::pair{64, 15}, {32, 60}, {8, 809}}) {
        frame.tessellation.fixedLevel = level;
        (*renderer)->update(frame);
        CHECK((*renderer)->patchesPerDraw() == perDraw);
        CHECK((*renderer)->patchesPerDraw() * (level + 1) * (level + 1) <= 65535);
    }
    frame.tessellation = {0, 10.0f, 40};  // adaptive: bounded by the maximum level
    (*renderer)->update(frame);
    CHECK((*renderer)->patchesPerDraw() == 65535 / (41 * 41));
    test::requireNoValidationErrors(*context);
}
