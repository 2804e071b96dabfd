#pragma once
// Device memory sub-allocation (VMA is not packaged in Debian 12): memory is taken from the driver
// in blocks of 64 MiB per memory type and handed out first-fit with alignment; freed ranges merge
// with their neighbours. Host-visible blocks are mapped once, persistently. Linear (buffer) and
// optimal (image) resources never share a block, which honours bufferImageGranularity.
// Host-visible memory is always requested host-coherent, so no flushes are needed.

#include "engine/vk/unique.h"

#include <cstddef>
#include <map>
#include <memory>
#include <vector>

namespace mf {

struct Allocation {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
    VkDeviceSize size = 0;
    std::byte* mapped = nullptr;  // host address of `offset` when host-visible
    int block = -1;
};

enum class ResourceTiling { Linear, Optimal };

class MemoryAllocator {
public:
    static constexpr VkDeviceSize kBlockSize = VkDeviceSize(64) << 20;

    MemoryAllocator(VkPhysicalDevice physicalDevice, VkDevice device);
    MemoryAllocator(const MemoryAllocator&) = delete;
    MemoryAllocator& operator=(const MemoryAllocator&) = delete;

    // A range of a memory type allowed by `requirements` that has every `required` property,
    // preferring types that also have the `preferred` ones. Throws VulkanError when none fits.
    Allocation allocate(const VkMemoryRequirements& requirements, VkMemoryPropertyFlags required,
                        VkMemoryPropertyFlags preferred, ResourceTiling tiling);
    void free(const Allocation& allocation);

    int blockCount() const;
    VkDeviceSize bytesInUse() const { return inUse_; }
    bool isHostVisible(const Allocation& allocation) const { return allocation.mapped != nullptr; }

private:
    struct Block {
        vk::UniqueMemory memory;
        uint32_t type = 0;
        ResourceTiling tiling = ResourceTiling::Linear;
        VkDeviceSize size = 0;
        std::byte* mapped = nullptr;
        std::map<VkDeviceSize, VkDeviceSize> freeRanges;  // offset -> size
    };

    int findMemoryType(uint32_t allowedTypes, VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred) const;
    bool carve(Block& block, VkDeviceSize size, VkDeviceSize alignment, VkDeviceSize& offset);
    int addBlock(uint32_t type, ResourceTiling tiling, VkDeviceSize size);

    VkDevice device_;
    VkPhysicalDeviceMemoryProperties properties_{};
    std::vector<std::unique_ptr<Block>> blocks_;  // a null entry is a released dedicated block
    VkDeviceSize inUse_ = 0;
};

}  // namespace mf
