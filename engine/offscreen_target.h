#pragma once
// A render target without a window, for headless rendering and tests: an sRGB colour attachment
// (multisampled when samples > 1, then resolved), a depth attachment (kept for a readback with one
// sample per pixel, as the window's is for picking), the render pass and the framebuffer, and a
// readback of the final image as 8-bit RGBA (sRGB-encoded, rows top down).

#include "engine/buffer.h"
#include "engine/image.h"

#include <cstdint>
#include <vector>

namespace mf {

class OffscreenTarget {
public:
    static constexpr VkFormat kColourFormat = VK_FORMAT_R8G8B8A8_SRGB;
    static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

    // samples: 1 or 4 (4 falls back to 1 where the device lacks it).
    static Result<std::unique_ptr<OffscreenTarget>> create(Context& context, int width, int height, int samples);

    VkRenderPass renderPass() const { return renderPass_.get(); }
    VkExtent2D extent() const { return extent_; }
    VkSampleCountFlagBits samples() const { return samples_; }

    // Begins the render pass, clearing to `clear` (linear RGBA) and depth 1, with viewport and
    // scissor set to the whole target.
    void begin(VkCommandBuffer cmd, const float (&clear)[4]) const;
    // Ends the render pass and copies the final image to the readback buffer.
    void endAndCopy(VkCommandBuffer cmd) const;
    // After the render pass: the final image to the readback buffer.
    void recordCopy(VkCommandBuffer cmd) const;
    // The depth image when it is kept after the pass (one sample per pixel), else VK_NULL_HANDLE.
    VkImage depthImage() const { return samples_ == VK_SAMPLE_COUNT_1_BIT ? depth_.image() : VK_NULL_HANDLE; }
    // After the submission that ran endAndCopy has finished: the pixels.
    std::vector<uint8_t> pixels() const;

private:
    explicit OffscreenTarget(Context& context) : context_(context) {}

    Context& context_;
    VkExtent2D extent_{};
    VkSampleCountFlagBits samples_ = VK_SAMPLE_COUNT_1_BIT;
    Image colour_, depth_, resolve_;
    vk::UniqueRenderPass renderPass_;
    vk::UniqueFramebuffer framebuffer_;
    Buffer readback_;
};

}  // namespace mf
