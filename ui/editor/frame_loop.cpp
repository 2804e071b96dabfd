#include "ui/editor/frame_loop.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>

namespace mf {
namespace {

bool isModifier(int key) {
    return key == GLFW_KEY_LEFT_SHIFT || key == GLFW_KEY_RIGHT_SHIFT || key == GLFW_KEY_LEFT_CONTROL ||
           key == GLFW_KEY_RIGHT_CONTROL || key == GLFW_KEY_LEFT_ALT || key == GLFW_KEY_RIGHT_ALT ||
           key == GLFW_KEY_LEFT_SUPER || key == GLFW_KEY_RIGHT_SUPER;
}

// The loop of a window, or null once it is gone.
FrameLoop* loopOf(GLFWwindow* window) {
    return static_cast<FrameLoop*>(glfwGetWindowUserPointer(window));
}

}  // namespace

FrameLoop::FrameLoop(GLFWwindow* window) : window_(window) {
    glfwSetWindowUserPointer(window, this);
    // Every callback counts as input; keys also track what is held.
    glfwSetCursorPosCallback(window, [](GLFWwindow* w, double, double) {
        if (FrameLoop* loop = loopOf(w)) loop->input();
    });
    glfwSetCursorEnterCallback(window, [](GLFWwindow* w, int) {
        if (FrameLoop* loop = loopOf(w)) loop->input();
    });
    glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int, int, int) {
        if (FrameLoop* loop = loopOf(w)) loop->input();
    });
    glfwSetScrollCallback(window, [](GLFWwindow* w, double, double) {
        if (FrameLoop* loop = loopOf(w)) loop->input();
    });
    glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
        FrameLoop* loop = loopOf(w);
        if (!loop) return;
        if (key >= 0 && size_t(key) < loop->keysDown_.size() && !isModifier(key) && action != GLFW_REPEAT)
            loop->keysDown_[size_t(key)] = action == GLFW_PRESS;
        loop->input();
    });
    glfwSetCharCallback(window, [](GLFWwindow* w, unsigned int) {
        if (FrameLoop* loop = loopOf(w)) loop->input();
    });
    glfwSetWindowFocusCallback(window, [](GLFWwindow* w, int focused) {
        FrameLoop* loop = loopOf(w);
        if (!loop) return;
        if (!focused) loop->keysDown_.reset();  // their releases go to another window
        loop->input();
    });
    glfwSetWindowSizeCallback(window, [](GLFWwindow* w, int, int) {
        if (FrameLoop* loop = loopOf(w)) loop->input();
    });
    glfwSetFramebufferSizeCallback(window, [](GLFWwindow* w, int, int) {
        if (FrameLoop* loop = loopOf(w)) loop->input();
    });
    glfwSetWindowRefreshCallback(window, [](GLFWwindow* w) {
        if (FrameLoop* loop = loopOf(w)) loop->input();
    });
    glfwSetWindowIconifyCallback(window, [](GLFWwindow* w, int) {
        if (FrameLoop* loop = loopOf(w)) loop->input();
    });
    glfwSetWindowCloseCallback(window, [](GLFWwindow* w) {  // the editor may ask about unsaved changes
        if (FrameLoop* loop = loopOf(w)) loop->input();
    });
}

FrameLoop::~FrameLoop() {
    glfwSetWindowUserPointer(window_, nullptr);
}

void FrameLoop::input() {
    lastInput_ = std::chrono::steady_clock::now();
    owe(kFramesAfterInput);
}

bool FrameLoop::frameDue(bool continuous) const {
    return continuous || owed_ > 0 || settling() || heldDown();
}

void FrameLoop::waitForEvents(bool continuous) {
    if (frameDue(continuous))
        glfwPollEvents();
    else
        glfwWaitEvents();
}

void FrameLoop::frameDrawn() {
    int owed = owed_.load();
    while (owed > 0 && !owed_.compare_exchange_weak(owed, owed - 1)) {
    }
}

void FrameLoop::owe(int count) {
    int owed = owed_.load();
    while (owed < count && !owed_.compare_exchange_weak(owed, count)) {
    }
}

void FrameLoop::requestFrames(int count) {
    owe(count);
    glfwPostEmptyEvent();
}

bool FrameLoop::heldDown() const {
    if (keysDown_.any()) return true;
    for (int button = GLFW_MOUSE_BUTTON_1; button <= GLFW_MOUSE_BUTTON_LAST; ++button)
        if (glfwGetMouseButton(window_, button) == GLFW_PRESS) return true;
    return false;
}

}  // namespace mf
