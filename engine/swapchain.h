#pragma once
// The window's swapchain with what rendering into it needs: one image view and framebuffer per
// swapchain image, a depth image (readable, for picking), the render pass (colour cleared and left
// for presentation), and one "rendering finished" semaphore per image: presentation waits on the
// semaphore of the image it shows, which is only reused when that image is acquired again
// (docs/ARCHITECTURE.md, convention 4). Recreated as a whole on resize or when presentation
// reports it out of date.

#include "engine/buffer.h"
#include "engine/image.h"

#include <vector>

namespace mf {

class Swapchain {
public:
    static constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

    // extent: the window's framebuffer size, used where the surface leaves it to the application.
    // vsync: FIFO; otherwise MAILBOX, else IMMEDIATE, else FIFO. `old` is retired (may be null).
    static Result<std::unique_ptr<Swapchain>> create(Context& context, VkSurfaceKHR surface, VkExtent2D extent,
                                                     bool vsync, Swapchain* old = nullptr);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    VkSwapchainKHR get() const { return swapchain_; }
    VkExtent2D extent() const { return extent_; }
    VkFormat format() const { return format_; }
    VkRenderPass renderPass() const { return renderPass_.get(); }
    uint32_t imageCount() const { return static_cast<uint32_t>(images_.size()); }
    uint32_t minImageCount() const { return minImageCount_; }
    VkPresentModeKHR presentMode() const { return presentMode_; }
    VkFramebuffer framebuffer(uint32_t image) const { return framebuffers_[image].get(); }
    VkImage image(uint32_t image) const { return images_[image]; }
    VkImage depthImage() const { return depth_.image(); }
    VkSemaphore renderFinished(uint32_t image) const { return renderFinished_[image].get(); }

    // Begins the render pass on `image`, clearing colour to `clear` (linear RGBA) and depth to 1,
    // with viewport and scissor covering the whole image.
    void begin(VkCommandBuffer cmd, uint32_t image, const float (&clear)[4]) const;

private:
    explicit Swapchain(Context& context) : context_(context) {}
    Context& context_;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkExtent2D extent_{};
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    uint32_t minImageCount_ = 2;
    VkPresentModeKHR presentMode_ = VK_PRESENT_MODE_FIFO_KHR;
    std::vector<VkImage> images_;  // owned by the swapchain
    std::vector<vk::UniqueImageView> views_;
    Image depth_;
    vk::UniqueRenderPass renderPass_;
    std::vector<vk::UniqueFramebuffer> framebuffers_;
    std::vector<vk::UniqueSemaphore> renderFinished_;
};

// Begins `renderPass` on `framebuffer`, clearing colour to `clear` (linear RGBA) and depth to 1,
// with viewport and scissor covering `extent` (the swapchain's and the offscreen target's passes).
void beginRenderPass(VkCommandBuffer cmd, VkRenderPass renderPass, VkFramebuffer framebuffer, VkExtent2D extent,
                     const float (&clear)[4]);

// Copies a region of a colour image left in PRESENT_SRC (after the render pass) into a buffer
// as tightly packed texels, then returns the image to PRESENT_SRC; for screenshots.
void recordPresentImageCopy(VkCommandBuffer cmd, VkImage image, VkExtent2D extent, VkBuffer buffer);
// Copies the depth texel at `pixel` (depth image left in DEPTH_STENCIL_ATTACHMENT_OPTIMAL after the
// render pass) into `buffer` at offset 0 as one float; for picking (the reverse mapping, eq. 6.3).
void recordDepthTexelCopy(VkCommandBuffer cmd, VkImage depth, VkOffset2D pixel, VkBuffer buffer);

}  // namespace mf
