#pragma once
// When the editor draws: a frame only when something changed, so that an editor left alone
// sleeps in the window system's event wait and uses no CPU. Any input event (mouse, wheel, keys,
// text, focus, the pointer entering or leaving, resize, expose, iconify, close) is followed by
// frames for as long as Dear ImGui needs to settle: at least four (a popup that sizes itself to
// its content shows on the fourth) and a quarter of a second (a modal dialog's background dims
// over a sixth); anything else that changes what is drawn asks with requestFrames, from any
// thread. Some states draw every frame: playback, a running script, and a
// held mouse button or key (a drag, an orbit, a step button or an arrow key held down).

#include <atomic>
#include <bitset>
#include <chrono>

struct GLFWwindow;

namespace mf {

class FrameLoop {
public:
    static constexpr int kFramesAfterInput = 4;
    static constexpr std::chrono::milliseconds kSettleAfterInput{250};

    // Installs the window's input callbacks; ImGui's GLFW backend, initialised after, chains them.
    explicit FrameLoop(GLFWwindow* window);
    ~FrameLoop();
    FrameLoop(const FrameLoop&) = delete;
    FrameLoop& operator=(const FrameLoop&) = delete;

    // Processes the window's events; sleeps until one comes unless a frame is due (continuous:
    // the caller draws every frame).
    void waitForEvents(bool continuous);
    bool frameDue(bool continuous) const;
    void frameDrawn();
    // At least `count` more frames; wakes the event wait (safe from any thread).
    void requestFrames(int count = 1);

private:
    void owe(int count);  // at least `count` frames
    void input();
    bool heldDown() const;  // a mouse button or a key other than a modifier
    bool settling() const { return std::chrono::steady_clock::now() - lastInput_ < kSettleAfterInput; }

    GLFWwindow* window_;
    std::atomic<int> owed_{kFramesAfterInput};  // the first frames show the window
    std::chrono::steady_clock::time_point lastInput_ = std::chrono::steady_clock::now();
    std::bitset<512> keysDown_;  // GLFW key codes < 512, modifiers excluded
};

}  // namespace mf
