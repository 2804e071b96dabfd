#pragma once
// A 2D VkImage with its sub-allocated memory and one view, move-only.

#include "engine/context.h"

namespace mf {

class Image {
public:
    Image() = default;
    Image(Context& context, VkExtent2D extent, VkFormat format, VkImageUsageFlags usage, VkSampleCountFlagBits samples,
          VkImageAspectFlags aspect);
    Image(Image&& other) noexcept;
    Image& operator=(Image&& other) noexcept;
    ~Image();

    VkImage image() const { return image_.get(); }
    VkImageView view() const { return view_.get(); }
    VkFormat format() const { return format_; }

private:
    void release();

    Context* context_ = nullptr;
    vk::UniqueImage image_;
    Allocation allocation_;
    vk::UniqueImageView view_;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
};

}  // namespace mf
