#pragma once
// A VkBuffer with its sub-allocated memory, move-only. Uploads write mapped memory directly when
// the buffer is host-visible (lavapipe: always; integrated GPUs: usually) and go through a staging
// buffer otherwise (discrete GPUs' device-local memory).

#include "engine/context.h"

#include <span>

namespace mf {

enum class MemoryUse {
    GpuOnly,   // device-local: written by uploads or shaders
    Upload,    // host-visible, preferably device-local: written by the CPU every frame
    Readback,  // host-visible, preferably cached: read by the CPU
};

class Buffer {
public:
    Buffer() = default;
    Buffer(Context& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use);
    Buffer(Buffer&& other) noexcept;
    Buffer& operator=(Buffer&& other) noexcept;
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;
    ~Buffer();

    VkBuffer get() const { return buffer_.get(); }
    VkDeviceSize size() const { return size_; }
    std::byte* mapped() const { return allocation_.mapped; }

    // Writes bytes at `offset` (a staging copy when the buffer is not host-visible). The caller
    // makes sure that no submitted work still uses the range.
    void upload(VkDeviceSize offset, std::span<const std::byte> bytes);
    // Reads bytes at `offset` (a staging copy when the buffer is not host-visible).
    void download(VkDeviceSize offset, std::span<std::byte> bytes) const;

private:
    void release();

    Context* context_ = nullptr;
    vk::UniqueBuffer buffer_;
    Allocation allocation_;
    VkDeviceSize size_ = 0;
};

}  // namespace mf
