#pragma once
// When the editor draws: a frame only when something changed, so that an editor left alone
// sleeps in the window system's event wait and uses no CPU. Any input event (mouse, wheel, keys,
// text, focus, the pointer entering or leaving, resize, expose, iconify) owes a few frames, which
// let Dear ImGui settle (a hovered button lights up, a window that sizes itself to its content,
// a click's press and release); anything else that changes what is drawn asks for frames with
// requestFrames, from any thread. Some states draw every frame: playback, a running script, and a
// held mouse button or key (a drag, an orbit, a step button or an arrow key held down).

#include <atomic>
#include <bitset>

struct GLFWwindow;

namespace mf {

class FrameLoop {
public:
    static constexpr int kFramesAfterInput = 3;

    // Installs the window's input callbacks; ImGui's GLFW backend, initialised after, chains them.
    explicit FrameLoop(GLFWwindow* window);
    ~FrameLoop();
    FrameLoop(const FrameLoop&) = delete;
    FrameLoop& operator=(const FrameLoop&) = delete;

    // Processes the window's events; sleeps until one comes unless a frame is due (continuous:
    // the caller draws every frame).
    void waitForEvents(bool continuous);
    bool frameDue(bool continuous) const { return continuous || heldDown() || owed_ > 0; }
    void frameDrawn();
    // At least `count` more frames; wakes the event wait (safe from any thread).
    void requestFrames(int count = 1);

private:
    void owe(int count);  // at least `count` frames
    void input() { owe(kFramesAfterInput); }
    bool heldDown() const;  // a mouse button or a key other than a modifier

    GLFWwindow* window_;
    std::atomic<int> owed_{kFramesAfterInput};  // the first frames show the window
    std::bitset<512> keysDown_;                 // GLFW key codes < 512, modifiers excluded
};

}  // namespace mf
