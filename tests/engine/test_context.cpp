#include "engine/context.h"
#include "tests/engine/gpu_test_context.h"

#include <catch2/catch.hpp>

using namespace mf;

TEST_CASE("a context opens the device with validation and runs commands", "[engine][context]") {
    auto context = test::gpuTestContext();
    CHECK(!context->deviceName().empty());
    CHECK(context->enabledFeatures().tessellationShader == VK_TRUE);
    bool recorded = false;
    context->runOnce([&](VkCommandBuffer cmd) { recorded = cmd != VK_NULL_HANDLE; });
    CHECK(recorded);
    test::requireNoValidationErrors(*context);
}

TEST_CASE("a device that does not exist is a clear error", "[engine][context]") {
    ContextOptions options;
    options.device = "no-such-gpu-anywhere";
    auto context = Context::create(options);
    REQUIRE(!context.ok());
    CHECK(context.error().message.find("no Vulkan device matches 'no-such-gpu-anywhere'; devices:") == 0);
}

TEST_CASE("the validation layer reports misuse, and the report counts it", "[engine][context]") {
    auto context = test::gpuTestContext();
    // A buffer of size 0 is invalid usage (VUID-VkBufferCreateInfo-size-00912).
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = 0;
    info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    VkBuffer buffer = VK_NULL_HANDLE;
    const VkResult result = vkCreateBuffer(context->device(), &info, nullptr, &buffer);
    if (result == VK_SUCCESS) vkDestroyBuffer(context->device(), buffer, nullptr);
    CHECK(context->validation().errors >= 1);
}
