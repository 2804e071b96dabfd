#include "engine/device_selection.h"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace mf {
namespace {

int preference(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            return 0;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            return 1;
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
            return 2;
        case VK_PHYSICAL_DEVICE_TYPE_CPU:
            return 3;
        default:
            return 4;
    }
}

std::string lower(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
    return text;
}

std::string describe(const DeviceCandidate& c, int index) {
    std::string text = std::to_string(index) + ": " + c.name + " (" + deviceTypeName(c.type) + ")";
    if (!c.missing.empty()) {
        text += " lacks";
        for (const std::string& m : c.missing) text += " " + m;
    }
    return text;
}

std::string list(const std::vector<DeviceCandidate>& candidates) {
    std::string text;
    for (size_t i = 0; i < candidates.size(); ++i) text += "\n  " + describe(candidates[i], static_cast<int>(i));
    return text;
}

}  // namespace

const char* deviceTypeName(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
            return "discrete GPU";
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
            return "integrated GPU";
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
            return "virtual GPU";
        case VK_PHYSICAL_DEVICE_TYPE_CPU:
            return "CPU";
        default:
            return "other";
    }
}

Result<int> selectDevice(const std::vector<DeviceCandidate>& candidates, const std::string& request) {
    if (candidates.empty())
        return Error{"no Vulkan device found (on Debian, install mesa-vulkan-drivers for the lavapipe CPU device)"};
    if (!request.empty()) {
        int index = -1;
        const char* end = request.data() + request.size();
        if (auto [ptr, ec] = std::from_chars(request.data(), end, index); ec == std::errc() && ptr == end) {
            if (index < 0 || index >= static_cast<int>(candidates.size()))
                return Error{"device index " + request + " is out of range; devices:" + list(candidates)};
        } else {
            for (size_t i = 0; i < candidates.size() && index < 0; ++i)
                if (lower(candidates[i].name).find(lower(request)) != std::string::npos) index = static_cast<int>(i);
            if (index < 0) return Error{"no Vulkan device matches '" + request + "'; devices:" + list(candidates)};
        }
        const DeviceCandidate& chosen = candidates[static_cast<size_t>(index)];
        if (!chosen.missing.empty()) return Error{"device " + describe(chosen, index)};
        return index;
    }
    int best = -1;
    for (size_t i = 0; i < candidates.size(); ++i)
        if (candidates[i].missing.empty() &&
            (best < 0 || preference(candidates[i].type) < preference(candidates[static_cast<size_t>(best)].type)))
            best = static_cast<int>(i);
    if (best < 0) return Error{"no Vulkan device has what MimicFace needs:" + list(candidates)};
    return best;
}

}  // namespace mf
