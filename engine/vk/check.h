#pragma once
// Vulkan result checking. Start-up failures are reported as mf::Error results with a message that
// says what was missing; failures after start-up (out of memory, device lost) are exceptional and
// throw VulkanError, which the program reports and tests fail on.

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

namespace mf::vk {

std::string resultName(VkResult result);

struct VulkanError : std::runtime_error {
    VulkanError(const std::string& what, VkResult result)
        : std::runtime_error(what + " failed: " + resultName(result)), result(result) {}
    VkResult result;
};

inline void check(VkResult result, const char* what) {
    if (result != VK_SUCCESS) throw VulkanError(what, result);
}

}  // namespace mf::vk
