#include "engine/memory.h"

#include "engine/vk/check.h"

namespace mf {

MemoryAllocator::MemoryAllocator(VkPhysicalDevice physicalDevice, VkDevice device) : device_(device) {
    vkGetPhysicalDeviceMemoryProperties(physicalDevice, &properties_);
}

int MemoryAllocator::findMemoryType(uint32_t allowedTypes, VkMemoryPropertyFlags required,
                                    VkMemoryPropertyFlags preferred) const {
    int fallback = -1;
    for (uint32_t i = 0; i < properties_.memoryTypeCount; ++i) {
        if (!(allowedTypes & (1u << i))) continue;
        const VkMemoryPropertyFlags flags = properties_.memoryTypes[i].propertyFlags;
        if ((flags & required) != required) continue;
        if ((flags & preferred) == preferred) return static_cast<int>(i);
        if (fallback < 0) fallback = static_cast<int>(i);
    }
    return fallback;
}

int MemoryAllocator::addBlock(uint32_t type, ResourceTiling tiling, VkDeviceSize size) {
    VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    info.allocationSize = size;
    info.memoryTypeIndex = type;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    vk::check(vkAllocateMemory(device_, &info, nullptr, &memory), "vkAllocateMemory");
    auto block = std::make_unique<Block>();
    block->memory = vk::UniqueMemory(device_, memory);
    block->type = type;
    block->tiling = tiling;
    block->size = size;
    block->freeRanges[0] = size;
    if (properties_.memoryTypes[type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) {
        void* pointer = nullptr;
        vk::check(vkMapMemory(device_, memory, 0, VK_WHOLE_SIZE, 0, &pointer), "vkMapMemory");
        block->mapped = static_cast<std::byte*>(pointer);
    }
    for (size_t i = 0; i < blocks_.size(); ++i)
        if (!blocks_[i]) {
            blocks_[i] = std::move(block);
            return static_cast<int>(i);
        }
    blocks_.push_back(std::move(block));
    return static_cast<int>(blocks_.size() - 1);
}

bool MemoryAllocator::carve(Block& block, VkDeviceSize size, VkDeviceSize alignment, VkDeviceSize& offset) {
    for (auto it = block.freeRanges.begin(); it != block.freeRanges.end(); ++it) {
        const VkDeviceSize start = it->first, end = it->first + it->second;
        const VkDeviceSize aligned = (start + alignment - 1) / alignment * alignment;
        if (aligned + size > end) continue;
        block.freeRanges.erase(it);
        if (aligned > start) block.freeRanges[start] = aligned - start;
        if (aligned + size < end) block.freeRanges[aligned + size] = end - aligned - size;
        offset = aligned;
        return true;
    }
    return false;
}

Allocation MemoryAllocator::allocate(const VkMemoryRequirements& requirements, VkMemoryPropertyFlags required,
                                     VkMemoryPropertyFlags preferred, ResourceTiling tiling) {
    const int type = findMemoryType(requirements.memoryTypeBits, required, preferred);
    if (type < 0) throw vk::VulkanError("finding a memory type", VK_ERROR_OUT_OF_DEVICE_MEMORY);
    const VkDeviceSize alignment = std::max<VkDeviceSize>(requirements.alignment, 1);
    Allocation a;
    a.size = requirements.size;
    for (size_t i = 0; i < blocks_.size() && a.block < 0; ++i) {
        Block* b = blocks_[i].get();
        if (b && b->type == static_cast<uint32_t>(type) && b->tiling == tiling &&
            carve(*b, a.size, alignment, a.offset))
            a.block = static_cast<int>(i);
    }
    if (a.block < 0) {
        a.block = addBlock(static_cast<uint32_t>(type), tiling, std::max(kBlockSize, a.size));
        carve(*blocks_[static_cast<size_t>(a.block)], a.size, alignment, a.offset);
    }
    const Block& block = *blocks_[static_cast<size_t>(a.block)];
    a.memory = block.memory.get();
    a.mapped = block.mapped ? block.mapped + a.offset : nullptr;
    inUse_ += a.size;
    return a;
}

void MemoryAllocator::free(const Allocation& allocation) {
    if (allocation.block < 0) return;
    Block& block = *blocks_[static_cast<size_t>(allocation.block)];
    VkDeviceSize start = allocation.offset, size = allocation.size;
    auto next = block.freeRanges.lower_bound(start);
    if (next != block.freeRanges.end() && start + size == next->first) {
        size += next->second;
        next = block.freeRanges.erase(next);
    }
    if (next != block.freeRanges.begin()) {
        auto previous = std::prev(next);
        if (previous->first + previous->second == start) {
            start = previous->first;
            size += previous->second;
            block.freeRanges.erase(previous);
        }
    }
    block.freeRanges[start] = size;
    inUse_ -= allocation.size;
    // Dedicated blocks (larger than the standard size) go back to the driver once empty.
    if (block.size > kBlockSize && size == block.size) blocks_[static_cast<size_t>(allocation.block)].reset();
}

int MemoryAllocator::blockCount() const {
    int count = 0;
    for (const auto& b : blocks_) count += b != nullptr;
    return count;
}

}  // namespace mf
