#pragma once
// Dear ImGui 1.86 on the editor's window and scene: the context (no ini file: the panel layout is
// fixed and the view options persist in the editor's settings), its GLFW and Vulkan backends, and
// each frame's draw data, recorded into the scene's render pass after the face.

#include "core/util/result.h"
#include "engine/context.h"
#include "engine/render_target.h"

#include <memory>

struct GLFWwindow;

namespace mf {

class ImGuiLayer {
public:
    // The window's input callbacks must be installed before: the GLFW backend chains them.
    static Result<std::unique_ptr<ImGuiLayer>> create(GLFWwindow* window, Context& context, const RenderTarget& target);
    ~ImGuiLayer();
    ImGuiLayer(const ImGuiLayer&) = delete;
    ImGuiLayer& operator=(const ImGuiLayer&) = delete;

    void newFrame();
    void render();
    void record(VkCommandBuffer cmd) const;
    // After the window's swapchain was recreated.
    void targetChanged(const RenderTarget& target);

private:
    explicit ImGuiLayer(Context& context) : context_(context) {}
    Context& context_;
    vk::UniqueDescriptorPool pool_;
    bool platform_ = false, renderer_ = false;  // which backends are initialised
};

}  // namespace mf
