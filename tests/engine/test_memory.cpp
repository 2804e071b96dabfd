#include "engine/memory.h"
#include "tests/engine/gpu_test_context.h"

#include <catch2/catch.hpp>

using namespace mf;

namespace {
VkMemoryRequirements requirements(VkDeviceSize size, VkDeviceSize alignment) {
    return {size, alignment, ~0u};
}
}  // namespace

TEST_CASE("sub-allocations are aligned, disjoint, and merge back when freed", "[engine][memory]") {
    auto context = test::gpuTestContext();
    MemoryAllocator allocator(context->physicalDevice(), context->device());
    std::vector<Allocation> all;
    for (int i = 0; i < 20; ++i)
        all.push_back(allocator.allocate(requirements(1000 + 37 * i, 256), 0, 0, ResourceTiling::Linear));
    CHECK(allocator.blockCount() == 1);
    for (size_t i = 0; i < all.size(); ++i) {
        CHECK(all[i].offset % 256 == 0);
        for (size_t j = 0; j < i; ++j)
            if (all[i].memory == all[j].memory)
                CHECK((all[i].offset + all[i].size <= all[j].offset || all[j].offset + all[j].size <= all[i].offset));
    }
    for (size_t i = 0; i < all.size(); i += 2) allocator.free(all[i]);
    for (size_t i = 1; i < all.size(); i += 2) allocator.free(all[i]);
    CHECK(allocator.bytesInUse() == 0);
    // Everything merged: the whole block is free again, so a block-sized request fits in it.
    const Allocation whole =
        allocator.allocate(requirements(MemoryAllocator::kBlockSize, 256), 0, 0, ResourceTiling::Linear);
    CHECK(whole.offset == 0);
    CHECK(allocator.blockCount() == 1);
    allocator.free(whole);
    test::requireNoValidationErrors(*context);
}

TEST_CASE("linear and optimal resources use separate blocks; big requests get their own", "[engine][memory]") {
    auto context = test::gpuTestContext();
    MemoryAllocator allocator(context->physicalDevice(), context->device());
    const Allocation a = allocator.allocate(requirements(4096, 16), 0, 0, ResourceTiling::Linear);
    const Allocation b = allocator.allocate(requirements(4096, 16), 0, 0, ResourceTiling::Optimal);
    CHECK(a.memory != b.memory);
    const Allocation big =
        allocator.allocate(requirements(MemoryAllocator::kBlockSize + 1, 16), 0, 0, ResourceTiling::Linear);
    CHECK(allocator.blockCount() == 3);
    allocator.free(big);
    CHECK(allocator.blockCount() == 2);  // a dedicated block goes back to the driver
    allocator.free(a);
    allocator.free(b);
    test::requireNoValidationErrors(*context);
}
