#include "engine/render_target.h"

#include "engine/offscreen_target.h"
#include "engine/swapchain.h"
#include "engine/vk/check.h"

#include <algorithm>

namespace mf {
namespace {

// Readback buffers are replaced only between frames that read back, each of which the scene
// waits for, so no submitted frame still writes the one replaced.
void ensureSize(Context& context, Buffer& buffer, VkDeviceSize size) {
    if (buffer.size() != size) buffer = Buffer(context, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
}

VkOffset2D clampPixel(VkOffset2D pixel, VkExtent2D extent) {
    return {std::clamp(pixel.x, 0, int(extent.width) - 1), std::clamp(pixel.y, 0, int(extent.height) - 1)};
}

float readDepth(const Buffer& buffer) {
    float depth = 1.0f;
    buffer.download(0, std::as_writable_bytes(std::span(&depth, 1)));
    return depth;
}

class WindowTarget final : public RenderTarget {
public:
    WindowTarget(Context& context, VkSurfaceKHR surface, bool vsync)
        : context_(context), surface_(surface), vsync_(vsync) {}

    Status create(VkExtent2D size) {
        auto swapchain = Swapchain::create(context_, surface_, size, vsync_, swapchain_.get());
        if (!swapchain) return swapchain.error();
        swapchain_ = std::move(*swapchain);
        return {};
    }

    VkRenderPass renderPass() const override { return swapchain_->renderPass(); }
    VkExtent2D extent() const override { return swapchain_->extent(); }
    VkSampleCountFlagBits samples() const override { return VK_SAMPLE_COUNT_1_BIT; }
    uint32_t imageCount() const override { return std::max(swapchain_->imageCount(), swapchain_->minImageCount()); }
    uint32_t minImageCount() const override { return swapchain_->minImageCount(); }

    Result<bool> acquire(VkSemaphore acquired) override {
        const VkResult r =
            vkAcquireNextImageKHR(context_.device(), swapchain_->get(), UINT64_MAX, acquired, VK_NULL_HANDLE, &image_);
        if (r == VK_ERROR_OUT_OF_DATE_KHR) return false;
        if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR)
            return Error{"cannot acquire a swapchain image (" + vk::resultName(r) + ")"};
        return true;
    }
    VkSemaphore renderFinished() const override { return swapchain_->renderFinished(image_); }
    void begin(VkCommandBuffer cmd, const float (&clear)[4]) const override { swapchain_->begin(cmd, image_, clear); }

    void end(VkCommandBuffer cmd, bool readPixels, std::optional<VkOffset2D> depthAt) override {
        vkCmdEndRenderPass(cmd);
        const VkExtent2D e = extent();
        if (depthAt) {
            ensureSize(context_, depth_, sizeof(float));
            recordDepthTexelCopy(cmd, swapchain_->depthImage(), clampPixel(*depthAt, e), depth_.get());
        }
        if (readPixels) {
            ensureSize(context_, pixels_, VkDeviceSize(e.width) * e.height * 4);
            recordPresentImageCopy(cmd, swapchain_->image(image_), e, pixels_.get());
        }
    }

    Result<bool> present(VkQueue queue) override {
        VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
        const VkSemaphore finished = renderFinished();
        present.waitSemaphoreCount = 1;
        present.pWaitSemaphores = &finished;
        present.swapchainCount = 1;
        const VkSwapchainKHR swapchain = swapchain_->get();
        present.pSwapchains = &swapchain;
        present.pImageIndices = &image_;
        const VkResult r = vkQueuePresentKHR(queue, &present);
        if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) return false;
        if (r != VK_SUCCESS) return Error{"cannot present (" + vk::resultName(r) + ")"};
        return true;
    }

    // The presentation engine may still hold the old images: the device waits before they go.
    Status resize(VkExtent2D size) override {
        vkDeviceWaitIdle(context_.device());
        return create(size);
    }

    std::vector<uint8_t> pixels() const override {
        const VkExtent2D e = extent();
        std::vector<uint8_t> rgba(size_t(e.width) * e.height * 4);
        pixels_.download(0, std::as_writable_bytes(std::span(rgba)));
        const VkFormat format = swapchain_->format();
        if (format == VK_FORMAT_B8G8R8A8_SRGB || format == VK_FORMAT_B8G8R8A8_UNORM)
            for (size_t i = 0; i < rgba.size(); i += 4) std::swap(rgba[i], rgba[i + 2]);
        return rgba;
    }
    float depth() const override { return readDepth(depth_); }

private:
    Context& context_;
    VkSurfaceKHR surface_;
    bool vsync_;
    std::unique_ptr<Swapchain> swapchain_;
    uint32_t image_ = 0;  // the image acquired for the frame being recorded
    Buffer pixels_, depth_;
};

class OffscreenImageTarget final : public RenderTarget {
public:
    OffscreenImageTarget(Context& context, std::unique_ptr<OffscreenTarget> target)
        : context_(context), target_(std::move(target)) {}

    VkRenderPass renderPass() const override { return target_->renderPass(); }
    VkExtent2D extent() const override { return target_->extent(); }
    VkSampleCountFlagBits samples() const override { return target_->samples(); }
    Result<bool> acquire(VkSemaphore) override { return true; }
    void begin(VkCommandBuffer cmd, const float (&clear)[4]) const override { target_->begin(cmd, clear); }

    void end(VkCommandBuffer cmd, bool readPixels, std::optional<VkOffset2D> depthAt) override {
        vkCmdEndRenderPass(cmd);
        if (depthAt && target_->depthImage()) {
            ensureSize(context_, depth_, sizeof(float));
            recordDepthTexelCopy(cmd, target_->depthImage(), clampPixel(*depthAt, extent()), depth_.get());
        }
        if (readPixels) target_->recordCopy(cmd);
    }

    std::vector<uint8_t> pixels() const override { return target_->pixels(); }
    float depth() const override { return readDepth(depth_); }

private:
    Context& context_;
    std::unique_ptr<OffscreenTarget> target_;
    Buffer depth_;
};

}  // namespace

Result<std::unique_ptr<RenderTarget>> createWindowTarget(Context& context, VkSurfaceKHR surface, VkExtent2D size,
                                                         bool vsync) {
    auto target = std::make_unique<WindowTarget>(context, surface, vsync);
    if (Status s = target->create(size); !s) return s.error();
    return std::unique_ptr<RenderTarget>(std::move(target));
}

Result<std::unique_ptr<RenderTarget>> createOffscreenTarget(Context& context, int width, int height, int samples) {
    auto target = OffscreenTarget::create(context, width, height, samples);
    if (!target) return target.error();
    return std::unique_ptr<RenderTarget>(std::make_unique<OffscreenImageTarget>(context, std::move(*target)));
}

}  // namespace mf
