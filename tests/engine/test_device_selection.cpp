#include "engine/device_selection.h"

#include <catch2/catch.hpp>

using namespace mf;

namespace {
const std::vector<DeviceCandidate> kDevices = {
    {"llvmpipe (LLVM 15.0.6, 256 bits)", VK_PHYSICAL_DEVICE_TYPE_CPU, {}},
    {"Intel(R) UHD Graphics 620", VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU, {}},
    {"NVIDIA GeForce RTX 3070", VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU, {}},
};
}

TEST_CASE("a real GPU is preferred, discrete before integrated before CPU", "[engine][device-selection]") {
    CHECK(*selectDevice(kDevices, "") == 2);
    auto noDiscrete = kDevices;
    noDiscrete[2].missing = {"tessellationShader"};
    CHECK(*selectDevice(noDiscrete, "") == 1);
    CHECK(*selectDevice({kDevices[0]}, "") == 0);
}

TEST_CASE("a request picks by index or by name", "[engine][device-selection]") {
    CHECK(*selectDevice(kDevices, "0") == 0);
    CHECK(*selectDevice(kDevices, "LLVMPIPE") == 0);
    CHECK(*selectDevice(kDevices, "uhd") == 1);
    CHECK(selectDevice(kDevices, "7").error().message.find("device index 7 is out of range; devices:\n  0: llvmpipe") ==
          0);
    CHECK(selectDevice(kDevices, "radeon").error().message.find("no Vulkan device matches 'radeon'") == 0);
}

TEST_CASE("missing features and missing devices are explained", "[engine][device-selection]") {
    auto lacking = kDevices;
    lacking[0].missing = {"tessellationShader"};
    CHECK(selectDevice(lacking, "llvmpipe").error().message ==
          "device 0: llvmpipe (LLVM 15.0.6, 256 bits) (CPU) lacks tessellationShader");
    for (auto& d : lacking) d.missing = {"tessellationShader"};
    CHECK(selectDevice(lacking, "").error().message.find("no Vulkan device has what MimicFace needs") == 0);
    CHECK(selectDevice({}, "").error().message.find("no Vulkan device found") == 0);
}
