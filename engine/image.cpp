#include "engine/image.h"

#include "engine/vk/check.h"

#include <utility>

namespace mf {

Image::Image(Context& context, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage,
             VkSampleCountFlagBits samples, VkImageAspectFlags aspect)
    : context_(&context), format_(format) {
    const VkDevice device = context.device();
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {extent.width, extent.height, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = samples;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImage image = VK_NULL_HANDLE;
    vk::check(vkCreateImage(device, &info, nullptr, &image), "vkCreateImage");
    image_ = vk::UniqueImage(device, image);
    VkMemoryRequirements requirements;
    vkGetImageMemoryRequirements(device, image, &requirements);
    allocation_ =
        context.memory().allocate(requirements, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, ResourceTiling::Optimal);
    vk::check(vkBindImageMemory(device, image, allocation_.memory, allocation_.offset), "vkBindImageMemory");

    VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    viewInfo.image = image;
    viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
    viewInfo.format = format;
    viewInfo.subresourceRange = {aspect, 0, 1, 0, 1};
    VkImageView view = VK_NULL_HANDLE;
    vk::check(vkCreateImageView(device, &viewInfo, nullptr, &view), "vkCreateImageView");
    view_ = vk::UniqueImageView(device, view);
}

Image::Image(Image&& other) noexcept
    : context_(other.context_),
      image_(std::move(other.image_)),
      allocation_(std::exchange(other.allocation_, {})),
      view_(std::move(other.view_)),
      format_(other.format_) {}

Image& Image::operator=(Image&& other) noexcept {
    if (this != &other) {
        release();
        context_ = other.context_;
        image_ = std::move(other.image_);
        allocation_ = std::exchange(other.allocation_, {});
        view_ = std::move(other.view_);
        format_ = other.format_;
    }
    return *this;
}

Image::~Image() {
    release();
}

void Image::release() {
    view_.reset();
    image_.reset();
    if (context_ && allocation_.block >= 0) context_->memory().free(allocation_);
    allocation_ = {};
}

}  // namespace mf
