#include "tests/engine/gpu_test_context.h"

#include <catch2/catch.hpp>

namespace mf::test {

std::unique_ptr<Context> gpuTestContext(ContextOptions options) {
    options.validation = true;
    auto context = Context::create(options);
    if (!context) FAIL("no Vulkan context: " << context.error().message);
    return std::move(*context);
}

void requireNoValidationErrors(const Context& context) {
    const ValidationReport& report = context.validation();
    for (const std::string& m : report.messages) UNSCOPED_INFO("validation: " << m);
    REQUIRE(context.validationEnabled());
    REQUIRE(report.errors == 0);
}

}  // namespace mf::test
