#include "engine/frame_pacer.h"

#include "engine/vk/check.h"

#include <algorithm>

namespace mf {

FramePacer::FramePacer(Context& context, int framesInFlight) : context_(context) {
    const VkDevice device = context.device();
    frames_.resize(static_cast<size_t>(std::clamp(framesInFlight, 1, kMaxFramesInFlight)));
    for (size_t s = 0; s < frames_.size(); ++s) {
        Frame& f = frames_[s];
        f.slot = static_cast<int>(s);
        VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        poolInfo.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
        poolInfo.queueFamilyIndex = context.queueFamily();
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
        if (context.enabledFeatures().pipelineStatisticsQuery) {
            VkQueryPoolCreateInfo queryInfo{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
            queryInfo.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
            queryInfo.queryCount = 1;
            queryInfo.pipelineStatistics = VK_QUERY_PIPELINE_STATISTIC_CLIPPING_INVOCATIONS_BIT |
                                           VK_QUERY_PIPELINE_STATISTIC_TESSELLATION_EVALUATION_SHADER_INVOCATIONS_BIT;
            VkQueryPool queries = VK_NULL_HANDLE;
            vk::check(vkCreateQueryPool(device, &queryInfo, nullptr, &queries), "vkCreateQueryPool");
            f.statistics = vk::UniqueQueryPool(device, queries);
        }
    }
}

FramePacer::~FramePacer() {
    waitAll();
}

void FramePacer::noteFinished(uint64_t number) {
    if (number <= finished_) return;
    finished_ = number;
    finishedTimes_[nextFinished_] = {number, Clock::now()};
    nextFinished_ = (nextFinished_ + 1) % finishedTimes_.size();
}

bool FramePacer::collect(Frame& frame, bool block) {
    if (frame.number > finished_) {
        const VkFence fence = frame.done.get();
        if (block)
            vk::check(vkWaitForFences(context_.device(), 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
        else if (vkGetFenceStatus(context_.device(), fence) != VK_SUCCESS)
            return false;
        noteFinished(frame.number);
    }
    if (frame.statisticsPending) {
        uint64_t counts[2] = {0, 0};  // results come in ascending bit order: clipping, then evaluations
        if (vkGetQueryPoolResults(context_.device(), frame.statistics.get(), 0, 1, sizeof counts, counts, sizeof counts,
                                  VK_QUERY_RESULT_64_BIT) == VK_SUCCESS)
            statistics_ = {counts[0], counts[1]};
        frame.statisticsPending = false;
    }
    return true;
}

std::vector<FramePacer::Frame*> FramePacer::oldestFirst() {
    std::vector<Frame*> slots;
    for (Frame& frame : frames_) slots.push_back(&frame);
    std::sort(slots.begin(), slots.end(), [](const Frame* a, const Frame* b) { return a->number < b->number; });
    return slots;
}

FramePacer::Frame& FramePacer::begin() {
    // What has finished by now, without waiting (fresher statistics and finish times), then the
    // slot's own previous frame, waiting.
    for (Frame* done : oldestFirst())
        if (!collect(*done, false)) break;
    Frame& frame = frames_[static_cast<size_t>(next_)];
    collect(frame, true);
    deletions_.release(finished_);
    vk::check(vkResetCommandPool(context_.device(), frame.pool.get(), 0), "vkResetCommandPool");
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    vk::check(vkBeginCommandBuffer(frame.cmd, &begin), "vkBeginCommandBuffer");
    return frame;
}

void FramePacer::submit(VkSemaphore wait, VkPipelineStageFlags waitStage, VkSemaphore signal) {
    Frame& frame = frames_[static_cast<size_t>(next_)];
    vk::check(vkEndCommandBuffer(frame.cmd), "vkEndCommandBuffer");
    const VkFence fence = frame.done.get();
    vk::check(vkResetFences(context_.device(), 1, &fence), "vkResetFences");
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    if (wait != VK_NULL_HANDLE) {
        submit.waitSemaphoreCount = 1;
        submit.pWaitSemaphores = &wait;
        submit.pWaitDstStageMask = &waitStage;
    }
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &frame.cmd;
    if (signal != VK_NULL_HANDLE) {
        submit.signalSemaphoreCount = 1;
        submit.pSignalSemaphores = &signal;
    }
    vk::check(vkQueueSubmit(context_.queue(), 1, &submit, fence), "vkQueueSubmit");
    frame.number = ++submitted_;
    next_ = (next_ + 1) % framesInFlight();
}

void FramePacer::wait(uint64_t number) {
    // Oldest first, so that the statistics kept are those of the latest frame waited for.
    const uint64_t upTo = std::max(number, finished_);
    for (Frame* frame : oldestFirst())
        if (frame->number <= upTo) collect(*frame, true);
    deletions_.release(finished_);
}

void FramePacer::resetStatistics(Frame& frame) const {
    if (frame.statistics) vkCmdResetQueryPool(frame.cmd, frame.statistics.get(), 0, 1);
}

void FramePacer::beginStatistics(Frame& frame) const {
    if (frame.statistics) vkCmdBeginQuery(frame.cmd, frame.statistics.get(), 0, 0);
}

void FramePacer::endStatistics(Frame& frame) const {
    if (!frame.statistics) return;
    vkCmdEndQuery(frame.cmd, frame.statistics.get(), 0);
    frame.statisticsPending = true;
}

std::optional<FramePacer::Clock::time_point> FramePacer::finishedAt(uint64_t number) const {
    std::optional<Clock::time_point> earliest;
    if (number == 0 || number > finished_) return earliest;
    for (const Finished& f : finishedTimes_)
        if (f.number >= number && (!earliest || f.at < *earliest)) earliest = f.at;
    return earliest;
}

}  // namespace mf
