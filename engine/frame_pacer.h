#pragma once
// Frames in flight: per frame slot a command pool and buffer, a fence, the semaphore its swapchain
// image is acquired with and a pipeline-statistics query (where the device has them). Frames are
// numbered from 1 as they are submitted. Whatever a submitted frame may still use is retired to a
// deletion queue and destroyed once that frame has finished, so that replacing GPU objects waits
// for nothing; a frame's slot is only reused after its previous frame has finished.

#include "engine/context.h"
#include "engine/deletion_queue.h"

#include <array>
#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

namespace mf {

// What the face's surfaces' draws produced in one frame (pipeline statistics; 0 without them).
struct FrameStatistics {
    uint64_t triangles = 0;                // clipping invocations: the primitives drawn
    uint64_t tessellationEvaluations = 0;  // evaluation-shader invocations (the tessellation path)
};

class FramePacer {
public:
    static constexpr int kMaxFramesInFlight = 2;
    using Clock = std::chrono::steady_clock;

    struct Frame {
        int slot = 0;
        uint64_t number = 0;  // of the frame last submitted from this slot (0: none yet)
        vk::UniqueCommandPool pool;
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        vk::UniqueFence done;
        vk::UniqueSemaphore imageAcquired;
        vk::UniqueQueryPool statistics;
        bool statisticsPending = false;
    };

    FramePacer(Context& context, int framesInFlight);
    ~FramePacer();  // waits for every submitted frame
    FramePacer(const FramePacer&) = delete;
    FramePacer& operator=(const FramePacer&) = delete;

    int framesInFlight() const { return static_cast<int>(frames_.size()); }
    // The next frame's slot: waits until its previous frame has finished, releases what only
    // finished frames used, and begins its command buffer. Until submit(), begin() again restarts it.
    Frame& begin();
    // Submits the frame begun, after `wait` at `waitStage` when given (an acquired image),
    // signalling `signal` when given (for presentation).
    void submit(VkSemaphore wait = VK_NULL_HANDLE, VkPipelineStageFlags waitStage = 0,
                VkSemaphore signal = VK_NULL_HANDLE);
    // Waits until frame `number` (and so every frame before it) has finished.
    void wait(uint64_t number);
    void waitAll() { wait(submitted_); }

    // Keeps `object` until every frame submitted so far has finished.
    template <class T>
    void retire(T object) {
        deletions_.retire(std::move(object), submitted_);
    }

    // The pipeline-statistics query of a frame (outside a render pass: reset; inside: begin, end).
    void resetStatistics(Frame& frame) const;
    void beginStatistics(Frame& frame) const;
    void endStatistics(Frame& frame) const;
    // Of the last frame whose statistics came back.
    const FrameStatistics& statistics() const { return statistics_; }

    uint64_t submitted() const { return submitted_; }
    uint64_t finished() const { return finished_; }
    // When this process learnt that frame `number` had finished (a fence wait returned), for the
    // last few frames; empty when it has not finished or is too old.
    std::optional<Clock::time_point> finishedAt(uint64_t number) const;

private:
    // Notes a frame that has finished (waiting for it when `block`) and reads its statistics;
    // false when it has not finished.
    bool collect(Frame& frame, bool block);
    std::vector<Frame*> oldestFirst();
    void noteFinished(uint64_t number);

    Context& context_;
    std::vector<Frame> frames_;
    int next_ = 0;  // the slot of the next frame
    uint64_t submitted_ = 0, finished_ = 0;
    DeletionQueue deletions_;
    FrameStatistics statistics_;
    struct Finished {
        uint64_t number = 0;
        Clock::time_point at{};
    };
    std::array<Finished, 8> finishedTimes_{};  // a ring of the latest
    size_t nextFinished_ = 0;
};

}  // namespace mf
