#include "ui/editor/imgui_layer.h"

#include "engine/vk/check.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include <cstdio>

namespace mf {
namespace {

void checkImGuiVulkan(VkResult r) {
    if (r != VK_SUCCESS) std::fprintf(stderr, "mimicface edit: ImGui Vulkan backend: %s\n", vk::resultName(r).c_str());
}

}  // namespace

Result<std::unique_ptr<ImGuiLayer>> ImGuiLayer::create(GLFWwindow* window, Context& context,
                                                       const RenderTarget& target) {
    std::unique_ptr<ImGuiLayer> layer(new ImGuiLayer(context));
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    // A blinking text cursor would need frames while the editor idles (it draws only on change).
    io.ConfigInputTextCursorBlink = false;
    ImGui::StyleColorsDark();
    // Anti-aliased lines and fills triple ImGui's triangles, which lavapipe rasterises on the CPU.
    ImGui::GetStyle().AntiAliasedLines = ImGui::GetStyle().AntiAliasedFill = false;
    if (!ImGui_ImplGlfw_InitForVulkan(window, true)) return Error{"cannot start ImGui's GLFW backend"};
    layer->platform_ = true;
    const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16}};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    poolInfo.maxSets = 16;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = sizes;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    vk::check(vkCreateDescriptorPool(context.device(), &poolInfo, nullptr, &pool), "vkCreateDescriptorPool");
    layer->pool_ = vk::UniqueDescriptorPool(context.device(), pool);
    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = context.instance();
    info.PhysicalDevice = context.physicalDevice();
    info.Device = context.device();
    info.QueueFamily = context.queueFamily();
    info.Queue = context.queue();
    info.DescriptorPool = pool;
    info.MinImageCount = target.minImageCount();
    info.ImageCount = target.imageCount();
    info.MSAASamples = target.samples();
    info.CheckVkResultFn = checkImGuiVulkan;
    if (!ImGui_ImplVulkan_Init(&info, target.renderPass())) return Error{"cannot start ImGui's Vulkan backend"};
    layer->renderer_ = true;
    context.runOnce([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
    return layer;
}

ImGuiLayer::~ImGuiLayer() {
    if (renderer_) ImGui_ImplVulkan_Shutdown();
    if (platform_) ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void ImGuiLayer::newFrame() {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

void ImGuiLayer::render() {
    ImGui::Render();
}

void ImGuiLayer::record(VkCommandBuffer cmd) const {
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
}

void ImGuiLayer::targetChanged(const RenderTarget& target) {
    ImGui_ImplVulkan_SetMinImageCount(target.minImageCount());
}

}  // namespace mf
