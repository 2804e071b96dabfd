#pragma once
// Choosing the Vulkan physical device: a real GPU when present (discrete, then integrated, then
// virtual), else a CPU implementation such as Mesa lavapipe. A request (the --device option or the
// MIMICFACE_DEVICE environment variable) names a device by index or by a case-insensitive
// substring of its name. Kept free of Vulkan calls so that the policy is testable.

#include "core/util/result.h"

#include <vulkan/vulkan.h>

#include <string>
#include <vector>

namespace mf {

struct DeviceCandidate {
    std::string name;
    VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
    std::vector<std::string> missing;  // required features or queues it lacks, e.g. "tessellationShader"
};

// Returns the index of the device to use, or an error that names the devices tried and what each
// lacks.
Result<int> selectDevice(const std::vector<DeviceCandidate>& candidates, const std::string& request);

const char* deviceTypeName(VkPhysicalDeviceType type);

}  // namespace mf
