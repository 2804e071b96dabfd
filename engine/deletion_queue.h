#pragma once
// Objects that submitted frames may still use when they are replaced (a compute grid's buffers,
// the renderers of a model opened in place of another): each is kept, tagged with the number of
// the last frame submitted when it was retired, until that frame has finished. A queue's frames
// finish in submission order, so a frame's fence stands for every frame before it.

#include <cstdint>
#include <deque>
#include <memory>
#include <utility>

namespace mf {

class DeletionQueue {
public:
    // `object` is destroyed once frame `lastSubmitted` has finished (0: no frame was submitted).
    template <class T>
    void retire(T object, uint64_t lastSubmitted) {
        entries_.push_back({lastSubmitted, std::make_unique<Holder<T>>(std::move(object))});
    }
    // Destroys, in the order retired, what only frames up to `finished` may have used.
    void release(uint64_t finished) {
        while (!entries_.empty() && entries_.front().frame <= finished) entries_.pop_front();
    }
    size_t size() const { return entries_.size(); }

private:
    struct Retired {
        virtual ~Retired() = default;
    };
    template <class T>
    struct Holder final : Retired {
        explicit Holder(T o) : object(std::move(o)) {}
        T object;
    };
    struct Entry {
        uint64_t frame;
        std::unique_ptr<Retired> object;
    };
    std::deque<Entry> entries_;  // in retirement order, so their frames ascend
};

}  // namespace mf
