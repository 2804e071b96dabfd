#include "engine/offscreen_target.h"

#include "engine/swapchain.h"

#include "engine/vk/check.h"

namespace mf {

Result<std::unique_ptr<OffscreenTarget>> OffscreenTarget::create(Context& context, int width, int height, int samples) {
    if (width < 1 || height < 1 || width > 8192 || height > 8192)
        return Error{"image size " + std::to_string(width) + " x " + std::to_string(height) + " is outside 1..8192"};
    if (samples != 1 && samples != 4) return Error{"samples must be 1 or 4, not " + std::to_string(samples)};
    std::unique_ptr<OffscreenTarget> t(new OffscreenTarget(context));
    const VkPhysicalDeviceLimits& limits = context.properties().limits;
    const bool msaa = samples == 4 && (limits.framebufferColorSampleCounts & VK_SAMPLE_COUNT_4_BIT) &&
                      (limits.framebufferDepthSampleCounts & VK_SAMPLE_COUNT_4_BIT);
    t->samples_ = msaa ? VK_SAMPLE_COUNT_4_BIT : VK_SAMPLE_COUNT_1_BIT;
    t->extent_ = {static_cast<uint32_t>(width), static_cast<uint32_t>(height)};
    const VkDevice device = context.device();

    // Attachment 0 is rendered to; with MSAA it is resolved into attachment 2, the image read back.
    const VkImageUsageFlags readable = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    t->colour_ = Image(context, t->extent_, kColourFormat,
                       msaa ? VkImageUsageFlags(VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT) : readable, t->samples_,
                       VK_IMAGE_ASPECT_COLOR_BIT);
    t->depth_ = Image(context, t->extent_, kDepthFormat,
                      VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | (msaa ? 0 : VK_IMAGE_USAGE_TRANSFER_SRC_BIT),
                      t->samples_, VK_IMAGE_ASPECT_DEPTH_BIT);
    if (msaa)
        t->resolve_ =
            Image(context, t->extent_, kColourFormat, readable, VK_SAMPLE_COUNT_1_BIT, VK_IMAGE_ASPECT_COLOR_BIT);

    VkAttachmentDescription attachments[3] = {};
    attachments[0].format = kColourFormat;
    attachments[0].samples = t->samples_;
    attachments[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    attachments[0].storeOp = msaa ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
    attachments[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    attachments[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachments[0].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    attachments[0].finalLayout = msaa ? VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL : VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    attachments[1] = attachments[0];
    attachments[1].format = kDepthFormat;
    attachments[1].storeOp = msaa ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
    attachments[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    attachments[2] = attachments[0];
    attachments[2].samples = VK_SAMPLE_COUNT_1_BIT;
    attachments[2].loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    attachments[2].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachments[2].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;

    const VkAttachmentReference colourRef{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    const VkAttachmentReference depthRef{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    const VkAttachmentReference resolveRef{2, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &colourRef;
    subpass.pResolveAttachments = msaa ? &resolveRef : nullptr;
    subpass.pDepthStencilAttachment = &depthRef;

    VkSubpassDependency dependencies[2] = {};
    // A previous frame's use of the images (its draws, its copies) before this frame's writes.
    dependencies[0].srcSubpass = VK_SUBPASS_EXTERNAL;
    dependencies[0].dstSubpass = 0;
    dependencies[0].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                   VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
    dependencies[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                   VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                                   VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    dependencies[0].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    dependencies[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT |
                                    VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                                    VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
    // This frame's colour writes (and resolve) and depth writes before copies to readback buffers.
    dependencies[1].srcSubpass = 0;
    dependencies[1].dstSubpass = VK_SUBPASS_EXTERNAL;
    dependencies[1].srcStageMask =
        VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    dependencies[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
    dependencies[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    dependencies[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;

    VkRenderPassCreateInfo passInfo{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    passInfo.attachmentCount = msaa ? 3 : 2;
    passInfo.pAttachments = attachments;
    passInfo.subpassCount = 1;
    passInfo.pSubpasses = &subpass;
    passInfo.dependencyCount = 2;
    passInfo.pDependencies = dependencies;
    VkRenderPass pass = VK_NULL_HANDLE;
    vk::check(vkCreateRenderPass(device, &passInfo, nullptr, &pass), "vkCreateRenderPass");
    t->renderPass_ = vk::UniqueRenderPass(device, pass);

    const VkImageView views[3] = {t->colour_.view(), t->depth_.view(), msaa ? t->resolve_.view() : VK_NULL_HANDLE};
    VkFramebufferCreateInfo fbInfo{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    fbInfo.renderPass = pass;
    fbInfo.attachmentCount = passInfo.attachmentCount;
    fbInfo.pAttachments = views;
    fbInfo.width = t->extent_.width;
    fbInfo.height = t->extent_.height;
    fbInfo.layers = 1;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    vk::check(vkCreateFramebuffer(device, &fbInfo, nullptr, &framebuffer), "vkCreateFramebuffer");
    t->framebuffer_ = vk::UniqueFramebuffer(device, framebuffer);

    t->readback_ = Buffer(context, static_cast<VkDeviceSize>(width) * height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                          MemoryUse::Readback);
    return t;
}

void OffscreenTarget::begin(VkCommandBuffer cmd, const float (&clear)[4]) const {
    beginRenderPass(cmd, renderPass_.get(), framebuffer_.get(), extent_, clear);
}

void OffscreenTarget::endAndCopy(VkCommandBuffer cmd) const {
    vkCmdEndRenderPass(cmd);
    recordCopy(cmd);
}

void OffscreenTarget::recordCopy(VkCommandBuffer cmd) const {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent_.width, extent_.height, 1};
    const VkImage source = samples_ == VK_SAMPLE_COUNT_1_BIT ? colour_.image() : resolve_.image();
    vkCmdCopyImageToBuffer(cmd, source, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.get(), 1, &region);
    VkMemoryBarrier toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    toHost.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &toHost, 0, nullptr, 0,
                         nullptr);
}

std::vector<uint8_t> OffscreenTarget::pixels() const {
    std::vector<uint8_t> rgba(static_cast<size_t>(extent_.width) * extent_.height * 4);
    readback_.download(0, std::as_writable_bytes(std::span(rgba)));
    return rgba;
}

}  // namespace mf
