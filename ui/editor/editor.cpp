#include "ui/editor/editor.h"

#include "core/io/png_writer.h"
#include "engine/vk/check.h"
#include "ui/editor/scene_overlay.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cstdio>
#include <fstream>

namespace mf {
namespace {

constexpr float kBackground[4] = {0.16f, 0.17f, 0.19f, 1.0f};

View engineView(StandardView view) {
    switch (view) {
        case StandardView::Front:
            return View::Front;
        case StandardView::Left:
            return View::Left;
        case StandardView::Right:
            return View::Right;
        case StandardView::Top:
            return View::Top;
        case StandardView::ThreeQuarter:
            return View::ThreeQuarter;
    }
    return View::Front;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

double since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

void checkImGuiVulkan(VkResult r) {
    if (r != VK_SUCCESS) std::fprintf(stderr, "mimicface edit: ImGui Vulkan backend: %s\n", vk::resultName(r).c_str());
}

}  // namespace

int runEditor(const EditorOptions& options) {
    auto editor = Editor::create(options);
    if (!editor) {
        std::fprintf(stderr, "mimicface edit: %s\n", editor.error().message.c_str());
        return 1;
    }
    return (*editor)->run();
}

Result<std::unique_ptr<Editor>> Editor::create(const EditorOptions& options) {
    auto document = FaceDocument::open(options.modelPath);
    if (!document) return document.error();
    std::unique_ptr<Editor> e(new Editor(options, std::move(*document)));
    if (Status s = e->initialise(); !s) return s.error();
    return e;
}

Status Editor::initialise() {
    std::vector<std::string> skipped;
    if (options_.settingsPath.empty()) options_.settingsPath = defaultSettingsPath();
    settings_ = loadViewSettings(options_.settingsPath, skipped);
    for (const std::string& s : skipped) log("settings: " + s);
    if (options_.vsync) settings_.vsync = *options_.vsync;
    if (!options_.scriptPath.empty()) {
        auto script = readEditScript(options_.scriptPath);
        if (!script) return script.error();
        script_.emplace(std::move(*script), history_, selection_, *this);
    }

    auto window = GlfwWindow::create(options_.width, options_.height, "MimicFace");
    if (!window) return window.error();
    window_ = std::move(*window);
    ContextOptions contextOptions;
    contextOptions.validation = options_.validate;
    contextOptions.device = options_.device;
    contextOptions.instanceExtensions = GlfwWindow::requiredInstanceExtensions();
    contextOptions.canPresent = GlfwWindow::canPresent;
    auto context = Context::create(contextOptions);
    if (!context) return context.error();
    context_ = std::move(*context);
    std::printf("mimicface edit: device %s%s\n", context_->deviceName().c_str(),
                context_->validationEnabled() ? " (validation on)" : "");
    auto surface = window_->createSurface(context_->instance());
    if (!surface) return surface.error();
    surface_ = *surface;
    if (Status s = recreateSwapchain(); !s) return s;

    const VkDevice device = context_->device();
    for (Frame& f : frames_) {
        VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        poolInfo.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
        poolInfo.queueFamilyIndex = context_->queueFamily();
        VkCommandPool pool = VK_NULL_HANDLE;
        vk::check(vkCreateCommandPool(device, &poolInfo, nullptr, &pool), "vkCreateCommandPool");
        f.pool = vk::UniqueCommandPool(device, pool);
        VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        allocate.commandPool = pool;
        allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        allocate.commandBufferCount = 1;
        vk::check(vkAllocateCommandBuffers(device, &allocate, &f.cmd), "vkAllocateCommandBuffers");
        VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        fenceInfo.flags = VK_FENCE_CREATE_SIGNALED_BIT;
        VkFence fence = VK_NULL_HANDLE;
        vk::check(vkCreateFence(device, &fenceInfo, nullptr, &fence), "vkCreateFence");
        f.done = vk::UniqueFence(device, fence);
        VkSemaphoreCreateInfo semaphoreInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore semaphore = VK_NULL_HANDLE;
        vk::check(vkCreateSemaphore(device, &semaphoreInfo, nullptr, &semaphore), "vkCreateSemaphore");
        f.imageAcquired = vk::UniqueSemaphore(device, semaphore);
        f.depthTexel = Buffer(*context_, sizeof(float), VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback);
        if (context_->enabledFeatures().pipelineStatisticsQuery) {
            VkQueryPoolCreateInfo queryInfo{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
            queryInfo.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
            queryInfo.queryCount = 1;
            queryInfo.pipelineStatistics = VK_QUERY_PIPELINE_STATISTIC_CLIPPING_INVOCATIONS_BIT;
            VkQueryPool queries = VK_NULL_HANDLE;
            vk::check(vkCreateQueryPool(device, &queryInfo, nullptr, &queries), "vkCreateQueryPool");
            f.statistics = vk::UniqueQueryPool(device, queries);
        }
    }
    auto lines = LineRenderer::create(*context_, swapchain_->renderPass(), VK_SAMPLE_COUNT_1_BIT, kFramesInFlight);
    if (!lines) return lines.error();
    lineRenderer_ = std::move(*lines);
    if (Status s = createGpuModel(); !s) return s;
    loadExpressions();
    initImGui();
    window_->setTitle("MimicFace - " + options_.modelPath);
    return {};
}

Editor::~Editor() {
    if (context_) vkDeviceWaitIdle(context_->device());
    shutdownImGui();
    imguiPool_.reset();
    morph_.reset();
    meshRenderer_.reset();
    evaluator_.reset();
    surfaceRenderer_.reset();
    gpuModel_.reset();
    lineRenderer_.reset();
    for (Frame& f : frames_) f = Frame{};
    swapchain_.reset();
    if (window_) window_->destroySurface();
    context_.reset();
    window_.reset();
}

Status Editor::createGpuModel() {
    morph_.reset();
    meshRenderer_.reset();
    evaluator_.reset();
    surfaceRenderer_.reset();
    gpuModel_.reset();
    if (!document_.surfaces()) return {};
    const std::vector<Surface<double>> surfaces = surfacesOf(*document_.surfaces());
    auto model = GpuModel::create(*context_, surfaces);
    if (!model) return model.error();
    gpuModel_ = std::move(*model);
    auto renderer = SurfaceRenderer::create(*context_, *gpuModel_, swapchain_->renderPass(), VK_SAMPLE_COUNT_1_BIT,
                                            false, kFramesInFlight);
    if (!renderer) return renderer.error();
    surfaceRenderer_ = std::move(*renderer);
    resetComputePath();
    return createMorphBlender();
}

void Editor::resetComputePath() {
    meshRenderer_.reset();
    evaluator_.reset();
    meshGrid_ = 0;
    ladderSpacings_.clear();
    if (gpuModel_)
        ladderSpacings_ = ladderSpacings(gpuModel_->createdSurfaces(), gpuModel_->patches(), gpuModel_->seams());
}

Status Editor::setComputeGrid(int grid) {
    vkDeviceWaitIdle(context_->device());
    meshRenderer_.reset();
    if (evaluator_) {
        if (auto planned = evaluator_->setGrid(grid); !planned) return planned.error();
    } else {
        auto evaluator = ComputeEvaluator::create(*context_, *gpuModel_, grid);
        if (!evaluator) return evaluator.error();
        evaluator_ = std::move(*evaluator);
    }
    meshGrid_ = grid;
    return createMeshRenderer();
}

int Editor::wantedComputeGrid() const {
    if (!settings_.adaptiveComputeGrid || ladderSpacings_.empty()) return std::clamp(settings_.computeGrid, 2, 257);
    const float height = float(swapchain_->extent().height);
    const double modelPixels = pixelsPerUnit(camera_.camera(aspect()), camera_.target(), height) * modelScale_;
    return adaptiveComputeGrid(ladderSpacings_, modelPixels, settings_.computeEdgePixels, meshGrid_);
}

Status Editor::createMeshRenderer() {
    log("compute grid " + std::to_string(meshGrid_) + " (" + std::to_string(evaluator_->vertexCount()) + " vertices)");
    auto mesh =
        MeshRenderer::create(*context_, *evaluator_, swapchain_->renderPass(), VK_SAMPLE_COUNT_1_BIT, kFramesInFlight);
    if (!mesh) return mesh.error();
    meshRenderer_ = std::move(*mesh);
    meshStale_ = true;
    staleSurfaces_.clear();
    return {};
}

Status Editor::recreateSwapchain() {
    VkExtent2D size = window_->framebufferSize();
    while ((size.width == 0 || size.height == 0) && !window_->shouldClose()) {  // minimised
        glfwWaitEvents();
        size = window_->framebufferSize();
    }
    if (context_) vkDeviceWaitIdle(context_->device());
    auto swapchain = Swapchain::create(*context_, surface_, size, settings_.vsync, swapchain_.get());
    if (!swapchain) return swapchain.error();
    swapchain_ = std::move(*swapchain);
    for (Frame& f : frames_) {
        const VkExtent2D e = swapchain_->extent();
        f.screenshot = Buffer(*context_, VkDeviceSize(e.width) * e.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                              MemoryUse::Readback);
    }
    if (imguiReady_) ImGui_ImplVulkan_SetMinImageCount(swapchain_->minImageCount());
    return {};
}

void Editor::initImGui() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // panel layout is fixed; view options persist in settings_
    ImGui::StyleColorsDark();
    // Anti-aliased lines and fills triple ImGui's triangles, which lavapipe rasterises on the CPU.
    ImGui::GetStyle().AntiAliasedLines = ImGui::GetStyle().AntiAliasedFill = false;
    ImGui_ImplGlfw_InitForVulkan(window_->get(), true);
    const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 16}};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    poolInfo.maxSets = 16;
    poolInfo.poolSizeCount = 1;
    poolInfo.pPoolSizes = sizes;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    vk::check(vkCreateDescriptorPool(context_->device(), &poolInfo, nullptr, &pool), "vkCreateDescriptorPool");
    imguiPool_ = vk::UniqueDescriptorPool(context_->device(), pool);
    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = context_->instance();
    info.PhysicalDevice = context_->physicalDevice();
    info.Device = context_->device();
    info.QueueFamily = context_->queueFamily();
    info.Queue = context_->queue();
    info.DescriptorPool = pool;
    info.MinImageCount = swapchain_->minImageCount();
    info.ImageCount = std::max(swapchain_->imageCount(), swapchain_->minImageCount());
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = checkImGuiVulkan;
    ImGui_ImplVulkan_Init(&info, swapchain_->renderPass());
    context_->runOnce([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
    imguiReady_ = true;
}

void Editor::shutdownImGui() {
    if (!imguiReady_) return;
    ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    imguiReady_ = false;
}

int Editor::run() {
    camera_.frame(glm::vec3(-10), glm::vec3(10), View::Front);
    frameSelection();  // frames the whole face: nothing is selected yet
    refreshVisiblePoints();
    while (!quitRequested_) {
        glfwPollEvents();
        if (window_->shouldClose()) {
            if (document_.dirty() && !script_) {
                window_->setShouldClose(false);
                showQuitDialog_ = true;
            } else {
                break;
            }
        }
        if (script_ && scriptWaitFrames_ == 0) {
            auto step = script_->step();
            if (!step) {
                std::fprintf(stderr, "mimicface edit: %s\n", step.error().message.c_str());
                exitCode_ = 1;
                break;
            }
            if (step->state == ScriptState::Quit) break;
            if (step->state == ScriptState::WaitFrames) scriptWaitFrames_ = step->frames;
            if (step->state == ScriptState::Finished) script_.reset();  // interactive from here
        }
        if (Status s = drawFrame(false); !s) {
            std::fprintf(stderr, "mimicface edit: %s\n", s.message().c_str());
            exitCode_ = 1;
            break;
        }
        if (scriptWaitFrames_ > 0) --scriptWaitFrames_;
    }
    vkDeviceWaitIdle(context_->device());
    if (Status s = saveViewSettings(options_.settingsPath, settings_); !s && !options_.settingsPath.empty())
        std::fprintf(stderr, "mimicface edit: cannot save the view options: %s\n", s.message().c_str());
    if (!options_.statsPath.empty()) {
        std::ofstream out(options_.statsPath);
        out << "{\"device\": \"" << context_->deviceName() << "\", \"width\": " << swapchain_->extent().width
            << ", \"height\": " << swapchain_->extent().height << ", \"idle_frames\": " << stats_.idleMs.size()
            << ", \"idle_frame_ms_median\": " << median(stats_.idleMs) << ", \"edit_frames\": " << stats_.editMs.size()
            << ", \"edit_frame_ms_median\": " << median(stats_.editMs)
            << ", \"edit_to_done_ms_median_upper_bound\": " << median(stats_.latencyMs)
            << ", \"edit_to_displayed_frames\": 1, \"compute_grid\": " << meshGrid_ << "}\n";
    }
    if (context_->validationEnabled() && context_->validation().errors > 0) {
        std::fprintf(stderr, "mimicface edit: %d validation errors; the first: %s\n", context_->validation().errors,
                     context_->validation().messages.front().c_str());
        return 1;
    }
    return exitCode_;
}

Status Editor::drawFrame(bool capture) {
    const auto start = std::chrono::steady_clock::now();
    Frame& frame = frames_[static_cast<size_t>(frameIndex_)];
    const VkDevice device = context_->device();
    const VkFence fence = frame.done.get();
    vk::check(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
    if (frame.editTime) stats_.latencyMs.push_back(since(*frame.editTime));
    frame.editTime.reset();
    if (frame.statisticsPending) {
        uint64_t primitives = 0;
        if (vkGetQueryPoolResults(device, frame.statistics.get(), 0, 1, sizeof primitives, &primitives,
                                  sizeof primitives, VK_QUERY_RESULT_64_BIT) == VK_SUCCESS)
            trianglesDrawn_ = primitives;
        frame.statisticsPending = false;
    }

    refreshVisiblePoints();
    const auto now = std::chrono::steady_clock::now();
    if (lastAdvance_.time_since_epoch().count() != 0)
        advancePlayback(std::chrono::duration<double>(now - lastAdvance_).count());
    lastAdvance_ = now;
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    drawPanels();
    handleKeyboardShortcuts();
    handleViewportInput();
    ImGui::Render();
    if (weightsChanged_ && morph_) {  // the frames in flight may still read the weights and the blend
        waitForFramesInFlight();
        if (Status s = morph_->setWeights(weights_); !s) setMessage(s.message(), true);
        weightsChanged_ = false;
        blendNeeded_ = meshStale_ = true;
        staleSurfaces_.clear();  // a blend moves every surface
    }
    // The compute path, created or re-planned for the panel's grid or, with the adaptive grid, a zoom.
    if (settings_.computePath && gpuModel_)
        if (const int grid = wantedComputeGrid(); grid != meshGrid_)
            if (Status s = setComputeGrid(grid); !s) setMessage(s.message(), true);

    uint32_t image = 0;
    VkResult acquired =
        vkAcquireNextImageKHR(device, swapchain_->get(), UINT64_MAX, frame.imageAcquired.get(), VK_NULL_HANDLE, &image);
    if (acquired == VK_ERROR_OUT_OF_DATE_KHR) return recreateSwapchain();
    if (acquired != VK_SUCCESS && acquired != VK_SUBOPTIMAL_KHR)
        return Error{"cannot acquire a swapchain image (" + vk::resultName(acquired) + ")"};
    vk::check(vkResetFences(device, 1, &fence), "vkResetFences");
    vk::check(vkResetCommandPool(device, frame.pool.get(), 0), "vkResetCommandPool");
    recordFrame(frame, image, capture);

    const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    const VkSemaphore acquiredSemaphore = frame.imageAcquired.get();
    const VkSemaphore finished = swapchain_->renderFinished(image);
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.waitSemaphoreCount = 1;
    submit.pWaitSemaphores = &acquiredSemaphore;
    submit.pWaitDstStageMask = &waitStage;
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &frame.cmd;
    submit.signalSemaphoreCount = 1;
    submit.pSignalSemaphores = &finished;
    vk::check(vkQueueSubmit(context_->queue(), 1, &submit, fence), "vkQueueSubmit");
    VkPresentInfoKHR present{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    present.waitSemaphoreCount = 1;
    present.pWaitSemaphores = &finished;
    present.swapchainCount = 1;
    const VkSwapchainKHR swapchain = swapchain_->get();
    present.pSwapchains = &swapchain;
    present.pImageIndices = &image;
    const VkResult presented = vkQueuePresentKHR(context_->queue(), &present);

    if (capture || frame.depthPending) {
        vk::check(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
        if (capture) {
            const VkExtent2D e = swapchain_->extent();
            capturedPixels_.resize(size_t(e.width) * e.height * 4);
            frame.screenshot.download(0, std::as_writable_bytes(std::span(capturedPixels_)));
            if (swapchain_->format() == VK_FORMAT_B8G8R8A8_SRGB || swapchain_->format() == VK_FORMAT_B8G8R8A8_UNORM)
                for (size_t i = 0; i < capturedPixels_.size(); i += 4)
                    std::swap(capturedPixels_[i], capturedPixels_[i + 2]);
        }
        if (frame.depthPending) {
            frame.depthTexel.download(0, std::as_writable_bytes(std::span(&pickedDepth_, 1)));
            frame.depthPending = false;
            if (depthPickPixel_) pickSurfaceAt(*depthPickPixel_);
            depthPickPixel_.reset();
        }
    }
    // The edit was applied before this frame was recorded: it shows in this very frame. Its latency
    // is measured when the frame's fence is next waited for (an upper bound, without a stall).
    frame.editTime = editedThisFrame_ ? std::optional(editTime_) : std::nullopt;
    lastFrameMs_ = since(start);
    (editedThisFrame_ ? stats_.editMs : stats_.idleMs).push_back(lastFrameMs_);
    editedThisFrame_ = false;
    frameIndex_ = (frameIndex_ + 1) % kFramesInFlight;
    const VkExtent2D size = window_->framebufferSize();
    const VkExtent2D current = swapchain_->extent();
    if (presented == VK_ERROR_OUT_OF_DATE_KHR || presented == VK_SUBOPTIMAL_KHR || size.width != current.width ||
        size.height != current.height)
        return recreateSwapchain();
    if (presented != VK_SUCCESS) return Error{"cannot present (" + vk::resultName(presented) + ")"};
    return {};
}

void Editor::recordFrame(Frame& frame, uint32_t image, bool capture) {
    const int slot = frameIndex_;
    const VkExtent2D extent = swapchain_->extent();
    const glm::mat4 viewProjection = glm::mat4(this->viewProjection());
    if (surfaceRenderer_) {
        FrameSettings fs;
        fs.camera = camera_.camera(aspect());
        fs.camera.view = fs.camera.view * modelMatrix();
        fs.camera.eye = glm::vec3(glm::inverse(fs.camera.view)[3]);
        fs.viewport = extent;
        fs.tessellation.fixedLevel = settings_.adaptiveTessellation ? 0 : std::clamp(settings_.fixedLevel, 1, 64);
        fs.tessellation.targetEdgePixels = settings_.targetEdgePixels;
        fs.lighting.ambient = settings_.lighting ? settings_.ambient : 1.0f;
        fs.lighting.diffuse = settings_.lighting ? settings_.diffuse : 0.0f;
        fs.lighting.specular = settings_.lighting ? settings_.specular : 0.0f;
        fs.lighting.surfaceColour = settings_.surfaceColour;
        fs.wireframePixels = settings_.wireframe ? 1.0f : 0.0f;
        fs.highlightSurface = selectedSurface_;
        surfaceRenderer_->update(fs, slot);
        if (meshRenderer_) meshRenderer_->update(fs, slot);
    }
    const OverlayGeometry overlay =
        buildOverlay(document_, selection_, settings_, visiblePoints_, selectedSurface_, selectedCurve_, hoveredPoint_);
    lineRenderer_->update(slot, overlay.lines, overlay.points);

    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vk::check(vkBeginCommandBuffer(frame.cmd, &begin), "vkBeginCommandBuffer");
    GpuModel::recordUploadBarrier(frame.cmd, VK_PIPELINE_STAGE_TESSELLATION_CONTROL_SHADER_BIT |
                                                 VK_PIPELINE_STAGE_TESSELLATION_EVALUATION_SHADER_BIT);
    const bool drawSurfaces = surfaceRenderer_ && settings_.showSurfaces;
    const bool compute = settings_.computePath && meshRenderer_;
    if (blendNeeded_ && morph_) {  // base + sum w_k delta_k into the control points the evaluators read
        morph_->record(frame.cmd);
        blendNeeded_ = false;
    }
    if (compute && meshStale_) {  // the other frame in flight finished: applyChanges waited for it
        evaluator_->record(frame.cmd, staleSurfaces_);
        meshStale_ = false;
        staleSurfaces_.clear();
    }
    if (drawSurfaces && frame.statistics) vkCmdResetQueryPool(frame.cmd, frame.statistics.get(), 0, 1);
    swapchain_->begin(frame.cmd, image, kBackground);
    if (drawSurfaces) {
        if (frame.statistics) vkCmdBeginQuery(frame.cmd, frame.statistics.get(), 0, 0);
        if (compute)
            meshRenderer_->record(frame.cmd, slot);
        else
            surfaceRenderer_->record(frame.cmd, slot);
        if (frame.statistics) vkCmdEndQuery(frame.cmd, frame.statistics.get(), 0);
        frame.statisticsPending = bool(frame.statistics);
    }
    LineStyle style;
    style.lineWidth = settings_.lineWidth;
    style.pointSize = settings_.pointSize;
    lineRenderer_->record(frame.cmd, slot, viewProjection, style);
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), frame.cmd);
    vkCmdEndRenderPass(frame.cmd);
    if (depthPickPixel_) {
        const glm::dvec2 p = *depthPickPixel_;
        const VkOffset2D pixel{std::clamp(int(p.x), 0, int(extent.width) - 1),
                               std::clamp(int(p.y), 0, int(extent.height) - 1)};
        recordDepthTexelCopy(frame.cmd, swapchain_->depthImage(), pixel, frame.depthTexel.get());
        frame.depthPending = true;
    }
    if (capture) recordPresentImageCopy(frame.cmd, swapchain_->image(image), extent, frame.screenshot.get());
    vk::check(vkEndCommandBuffer(frame.cmd), "vkEndCommandBuffer");
}

void Editor::waitForFramesInFlight() {
    std::array<VkFence, kFramesInFlight> fences;
    for (size_t i = 0; i < fences.size(); ++i) fences[i] = frames_[i].done.get();
    vk::check(vkWaitForFences(context_->device(), kFramesInFlight, fences.data(), VK_TRUE, UINT64_MAX),
              "vkWaitForFences");
}

void Editor::applyChanges(const ChangedRanges& changes) {
    if (changes.empty()) return;
    editedThisFrame_ = true;
    editTime_ = std::chrono::steady_clock::now();
    if (!gpuModel_) return;
    waitForFramesInFlight();                       // the other frame in flight may still read these control points
    if (!meshStale_ || !staleSurfaces_.empty()) {  // only the edited surfaces need evaluating again
        staleSurfaces_.resize(size_t(gpuModel_->surfaceCount()), 0);
        for (const IndexRange& r : changes.surfaces()) staleSurfaces_[size_t(r.feature)] = 1;
    }
    meshStale_ = true;
    // An edit writes the neutral control points; a posed face is blended again from them.
    blendNeeded_ = morph_ && posed();
    if (blendNeeded_) staleSurfaces_.clear();
    for (const IndexRange& r : changes.surfaces()) {
        const Surface<double>& s = document_.surfaces()->features[static_cast<size_t>(r.feature)].surface;
        const auto points =
            std::span(s.controlPoints).subspan(static_cast<size_t>(r.first), static_cast<size_t>(r.count));
        if (Status st = gpuModel_->updateControlPoints(r.feature, r.first, points); !st) setMessage(st.message(), true);
    }
}

void Editor::reloadDocument(FaceDocument document) {
    vkDeviceWaitIdle(context_->device());
    if (drag_) drag_.reset();
    document_ = std::move(document);
    history_ = EditHistory(document_);
    selection_.clear();
    selectedSurface_ = selectedCurve_ = hoveredPoint_ = -1;
    if (Status s = createGpuModel(); !s) setMessage(s.message(), true);
    loadExpressions();
    refreshVisiblePoints();
    frameSelection();
}

ViewTransform Editor::viewTransform() const {
    const VkExtent2D e = swapchain_->extent();
    return ViewTransform(viewProjection(), Viewport{0, 0, double(e.width), double(e.height)});
}

Status Editor::setView(StandardView view) {
    glm::vec3 lo, hi;
    boundingBox(document_.logicalPositions(), lo, hi);
    camera_.frame(lo, hi, engineView(view));
    return {};
}

Status Editor::zoom(double factor) {
    camera_.zoom(static_cast<float>(factor));
    return {};
}

Status Editor::resize(int width, int height) {
    if (width < 64 || height < 64 || width > 8192 || height > 8192)
        return Error{"window size " + std::to_string(width) + " x " + std::to_string(height) + " is outside 64..8192"};
    window_->setSize(width, height);
    // The window system applies the size asynchronously; render until the framebuffer follows.
    for (int i = 0; i < 200; ++i) {
        glfwPollEvents();
        const VkExtent2D e = window_->framebufferSize();
        if (int(e.width) == width && int(e.height) == height) break;
        glfwWaitEventsTimeout(0.01);
    }
    return recreateSwapchain();
}

Status Editor::screenshot(const std::string& path) {
    if (Status s = drawFrame(true); !s) return s;
    const VkExtent2D e = swapchain_->extent();
    return writePng(path, int(e.width), int(e.height), capturedPixels_);
}

bool Editor::pickable(int logical) const {
    return settings_.showControlPoints && logical >= 0 && size_t(logical) < visiblePoints_.size() &&
           visiblePoints_[size_t(logical)];
}

bool Editor::posed() const {
    return std::any_of(weights_.begin(), weights_.end(), [](double w) { return w != 0.0; });
}

void Editor::refreshVisiblePoints() {
    // Edits act on the neutral face: while expressions pose it, its control points would float
    // off the drawn surface, so they are hidden and cannot be picked.
    // With no feature selected, the curve model's points are shown: with the generic face's
    // harmonised knots they are every seam's points, the handles that move curves and both
    // neighbours together; all of the surfaces' thousands of points would hide the face. A model
    // without curves shows every point.
    const bool none = selectedSurface_ < 0 && selectedCurve_ < 0;
    const bool curvesOnly = none && document_.curves() && !document_.curves()->features.empty();
    visiblePoints_.assign(size_t(document_.logicalCount()), none && !curvesOnly && !posed());
    if ((none && !curvesOnly) || posed()) return;
    auto show = [&](ModelKind kind, int feature) {
        for (int l : document_.logicalPointsOf(kind, feature)) visiblePoints_[size_t(l)] = 1;
    };
    if (curvesOnly)
        for (const CurveFeature& f : document_.curves()->features) show(ModelKind::Curves, f.id);
    else
        show(selectedSurface_ >= 0 ? ModelKind::Surfaces : ModelKind::Curves,
             selectedSurface_ >= 0 ? selectedSurface_ : selectedCurve_);
}

void Editor::log(const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
}

glm::mat4 Editor::modelMatrix() const {
    return glm::scale(glm::translate(glm::mat4(1.0f), modelOffset_), glm::vec3(modelScale_));
}

glm::dmat4 Editor::viewProjection() const {
    return glm::dmat4(camera_.camera(aspect()).viewProjection() * modelMatrix());
}

float Editor::aspect() const {
    const VkExtent2D e = swapchain_->extent();
    return float(e.width) / float(std::max(e.height, 1u));
}

void Editor::setMessage(std::string message, bool error) {
    message_ = std::move(message);
    messageIsError_ = error;
    if (error) std::fprintf(stderr, "mimicface edit: %s\n", message_.c_str());
}

}  // namespace mf
