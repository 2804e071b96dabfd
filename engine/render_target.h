#pragma once
// Where a scene's frames go: a window's swapchain (an image acquired per frame, presented after
// it, recreated on resize) or an offscreen image. Both read back on request, after the frame that
// recorded the copy has finished: the final image (RGBA8, sRGB-encoded, rows top down) and one
// depth texel (picking, the reverse mapping of eq. 6.3).

#include "core/util/result.h"
#include "engine/context.h"

#include <memory>
#include <optional>
#include <vector>

namespace mf {

class RenderTarget {
public:
    virtual ~RenderTarget() = default;

    virtual VkRenderPass renderPass() const = 0;
    virtual VkExtent2D extent() const = 0;
    virtual VkSampleCountFlagBits samples() const = 0;
    // A window's swapchain image counts (what an ImGui backend is initialised with); 1 offscreen.
    virtual uint32_t imageCount() const { return 1; }
    virtual uint32_t minImageCount() const { return 1; }

    // Before recording a frame: the image it draws into (a window's is acquired, signalling
    // `acquired`); false when the swapchain no longer fits the window (resize, then draw again).
    virtual Result<bool> acquire(VkSemaphore acquired) = 0;
    // What submitting the frame waits on and signals (a window's image: acquired, drawn).
    virtual VkSemaphore renderFinished() const { return VK_NULL_HANDLE; }
    // Begins the render pass, clearing colour to `clear` (linear RGBA) and depth to 1.
    virtual void begin(VkCommandBuffer cmd, const float (&clear)[4]) const = 0;
    // Ends the render pass and records the readbacks asked for: the image, the depth at a pixel
    // (which needs one sample per pixel).
    virtual void end(VkCommandBuffer cmd, bool readPixels, std::optional<VkOffset2D> depthAt) = 0;
    // After submitting: presents a window's image; false when the swapchain no longer fits.
    virtual Result<bool> present(VkQueue) { return true; }
    // A window's new framebuffer size (waits for the device); offscreen targets refuse.
    virtual Status resize(VkExtent2D) { return Error{"an offscreen target has a fixed size"}; }

    // After the frame that recorded the readbacks has finished.
    virtual std::vector<uint8_t> pixels() const = 0;
    virtual float depth() const = 0;
};

// A window's swapchain on `surface`, which must outlive the target. vsync: FIFO presentation.
Result<std::unique_ptr<RenderTarget>> createWindowTarget(Context& context, VkSurfaceKHR surface, VkExtent2D size,
                                                         bool vsync);
// An offscreen image of width x height with 1 or 4 samples per pixel (4 falls back to 1 where
// the device lacks it); the depth readback needs 1.
Result<std::unique_ptr<RenderTarget>> createOffscreenTarget(Context& context, int width, int height, int samples);

}  // namespace mf
