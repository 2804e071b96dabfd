#pragma once
// A tessellation renderer with vertex capture on a small offscreen target, for the parity and
// seam tests.

#include "engine/offscreen_target.h"
#include "engine/surface_renderer.h"

#include <catch2/catch.hpp>

#include <memory>
#include <vector>

namespace mf::test {

struct CaptureRig {
    CaptureRig(Context& context, const std::vector<Surface<double>>& surfaces) : context(context) {
        auto m = GpuModel::create(context, surfaces);
        REQUIRE(m.ok());
        model = std::move(*m);
        auto t = OffscreenTarget::create(context, 320, 240, 1);
        REQUIRE(t.ok());
        target = std::move(*t);
        auto r = SurfaceRenderer::create(context, *model, target->renderPass(), target->samples(), true);
        REQUIRE(r.ok());
        renderer = std::move(*r);
        const auto [low, high] = controlPointBounds(std::span(surfaces));
        camera = frameBox(glm::vec3(low), glm::vec3(high), View::Front, 320.0f / 240.0f);
    }

    // Renders one frame with these levels (the camera framing the whole model).
    void render(const Tessellation& tessellation) {
        FrameSettings frame;
        frame.camera = camera;
        frame.viewport = target->extent();
        frame.tessellation = tessellation;
        renderer->update(frame);
        const float clear[4] = {0, 0, 0, 1};
        context.runOnce([&](VkCommandBuffer cmd) {
            GpuModel::recordUploadBarrier(cmd, VK_PIPELINE_STAGE_TESSELLATION_CONTROL_SHADER_BIT |
                                                   VK_PIPELINE_STAGE_TESSELLATION_EVALUATION_SHADER_BIT);
            target->begin(cmd, clear);
            renderer->record(cmd);
            target->endAndCopy(cmd);
            // The evaluation stage's storage writes, before the host reads them.
            VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
            barrier.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
            barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
            vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TESSELLATION_EVALUATION_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT,
                                 0, 1, &barrier, 0, nullptr, 0, nullptr);
        });
    }

    // Renders at a fixed level; returns the captured vertices, (level + 1)^2 per patch.
    std::vector<gpu::GpuVertex> capture(int level) {
        render({level, 16.0f, 64});
        return renderer->capturedVertices();
    }

    Context& context;
    std::unique_ptr<GpuModel> model;
    std::unique_ptr<OffscreenTarget> target;
    std::unique_ptr<SurfaceRenderer> renderer;
    Camera camera;
};

}  // namespace mf::test
