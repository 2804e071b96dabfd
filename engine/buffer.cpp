#include "engine/buffer.h"

#include "engine/vk/check.h"

#include <cstring>
#include <utility>

namespace mf {

Buffer::Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use)
    : context_(&context), size_(size) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = usage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    VkBuffer buffer = VK_NULL_HANDLE;
    vk::check(vkCreateBuffer(context.device(), &info, nullptr, &buffer), "vkCreateBuffer");
    buffer_ = vk::UniqueBuffer(context.device(), buffer);
    VkMemoryRequirements requirements;
    vkGetBufferMemoryRequirements(context.device(), buffer, &requirements);
    constexpr VkMemoryPropertyFlags host = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    const VkMemoryPropertyFlags required = use == MemoryUse::GpuOnly ? 0 : host;
    const VkMemoryPropertyFlags preferred =
        use == MemoryUse::Readback ? VK_MEMORY_PROPERTY_HOST_CACHED_BIT : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
    allocation_ = context.memory().allocate(requirements, required, preferred, ResourceTiling::Linear);
    if (use == MemoryUse::GpuOnly && context.forceStaging()) allocation_.mapped = nullptr;
    vk::check(vkBindBufferMemory(context.device(), buffer, allocation_.memory, allocation_.offset),
              "vkBindBufferMemory");
}

Buffer::Buffer(Buffer&& other) noexcept
    : context_(other.context_),
      buffer_(std::move(other.buffer_)),
      allocation_(std::exchange(other.allocation_, {})),
      size_(std::exchange(other.size_, 0)) {}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
    if (this != &other) {
        release();
        context_ = other.context_;
        buffer_ = std::move(other.buffer_);
        allocation_ = std::exchange(other.allocation_, {});
        size_ = std::exchange(other.size_, 0);
    }
    return *this;
}

Buffer::~Buffer() {
    release();
}

void Buffer::release() {
    buffer_.reset();
    if (context_ && allocation_.block >= 0) context_->memory().free(allocation_);
    allocation_ = {};
}

void Buffer::upload(VkDeviceSize offset, std::span<const std::byte> bytes) {
    if (bytes.empty()) return;
    if (allocation_.mapped) {
        std::memcpy(allocation_.mapped + offset, bytes.data(), bytes.size());
        return;
    }
    Buffer staging(*context_, bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload);
    std::memcpy(staging.mapped(), bytes.data(), bytes.size());
    context_->runOnce([&](VkCommandBuffer cmd) {
        const VkBufferCopy region{0, offset, bytes.size()};
        vkCmdCopyBuffer(cmd, staging.get(), get(), 1, &region);
    });
}

void Buffer::download(VkDeviceSize offset, std::span<std::byte> bytes) const {
    if (bytes.empty()) return;
    if (allocation_.mapped) {
        std::memcpy(bytes.data(), allocation_.mapped + offset, bytes.size());
        return;
    }
    Buffer staging(*context_, bytes.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
    context_->runOnce([&](VkCommandBuffer cmd) {
        const VkBufferCopy region{offset, 0, bytes.size()};
        vkCmdCopyBuffer(cmd, get(), staging.get(), 1, &region);
    });
    std::memcpy(bytes.data(), staging.mapped(), bytes.size());
}

}  // namespace mf
