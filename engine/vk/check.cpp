#include "engine/vk/check.h"

namespace mf::vk {

std::string resultName(VkResult result) {
    switch (result) {
#define MF_RESULT_NAME(r) \
    case r:               \
        return #r;
        MF_RESULT_NAME(VK_SUCCESS)
        MF_RESULT_NAME(VK_NOT_READY)
        MF_RESULT_NAME(VK_TIMEOUT)
        MF_RESULT_NAME(VK_INCOMPLETE)
        MF_RESULT_NAME(VK_ERROR_OUT_OF_HOST_MEMORY)
        MF_RESULT_NAME(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        MF_RESULT_NAME(VK_ERROR_INITIALIZATION_FAILED)
        MF_RESULT_NAME(VK_ERROR_DEVICE_LOST)
        MF_RESULT_NAME(VK_ERROR_MEMORY_MAP_FAILED)
        MF_RESULT_NAME(VK_ERROR_LAYER_NOT_PRESENT)
        MF_RESULT_NAME(VK_ERROR_EXTENSION_NOT_PRESENT)
        MF_RESULT_NAME(VK_ERROR_FEATURE_NOT_PRESENT)
        MF_RESULT_NAME(VK_ERROR_INCOMPATIBLE_DRIVER)
        MF_RESULT_NAME(VK_ERROR_TOO_MANY_OBJECTS)
        MF_RESULT_NAME(VK_ERROR_FORMAT_NOT_SUPPORTED)
        MF_RESULT_NAME(VK_ERROR_SURFACE_LOST_KHR)
        MF_RESULT_NAME(VK_ERROR_OUT_OF_DATE_KHR)
        MF_RESULT_NAME(VK_SUBOPTIMAL_KHR)
#undef MF_RESULT_NAME
        default:
            return "VkResult " + std::to_string(static_cast<int>(result));
    }
}

}  // namespace mf::vk
