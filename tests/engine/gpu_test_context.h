#pragma once
// A Vulkan context for tests: validation layers on; requireNoValidationMessages fails the test on
// any validation error (and prints every message the layer sent).

#include "engine/context.h"

#include <memory>

namespace mf::test {

std::unique_ptr<Context> gpuTestContext(ContextOptions options = {});
void requireNoValidationErrors(const Context& context);

}  // namespace mf::test
