#include "engine/buffer.h"
#include "tests/engine/gpu_test_context.h"

#include <catch2/catch.hpp>

#include <numeric>

using namespace mf;

TEST_CASE("buffers round-trip data, directly and through staging", "[engine][buffer]") {
    for (bool staging : {false, true}) {
        ContextOptions options;
        options.forceStaging = staging;
        auto context = test::gpuTestContext(options);
        std::vector<float> values(1000);
        std::iota(values.begin(), values.end(), 0.5f);
        Buffer buffer(*context, values.size() * sizeof(float), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::GpuOnly);
        CHECK((buffer.mapped() == nullptr) == staging);
        buffer.upload(0, std::as_bytes(std::span(values)));
        const std::vector<float> patch = {-1, -2, -3};
        buffer.upload(10 * sizeof(float), std::as_bytes(std::span(patch)));  // a sub-range only
        std::vector<float> back(values.size());
        buffer.download(0, std::as_writable_bytes(std::span(back)));
        values[10] = -1, values[11] = -2, values[12] = -3;
        CHECK(back == values);
        test::requireNoValidationErrors(*context);
    }
}

TEST_CASE("moving a buffer transfers ownership", "[engine][buffer]") {
    auto context = test::gpuTestContext();
    Buffer a(*context, 256, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUse::Upload);
    const VkBuffer handle = a.get();
    Buffer b = std::move(a);
    CHECK(b.get() == handle);
    CHECK(a.get() == VK_NULL_HANDLE);
    CHECK(context->memory().bytesInUse() >= 256);
    b = Buffer();
    CHECK(context->memory().bytesInUse() == 0);
    test::requireNoValidationErrors(*context);
}
