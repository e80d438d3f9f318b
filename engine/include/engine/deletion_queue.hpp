// GPU objects that were replaced while frames in flight may still use them
// (a mesh an edit rebuilt, a texture a document no longer needs): each is
// kept with the serial of the last frame that may have recorded it, and
// destroyed once that frame's fence has signalled — no device-wide wait.
//
// A Window owns one (Window::retire) and releases it as each frame's fence
// is waited on before the frame slot is reused; frames signal in submission
// order on the one queue, so a signalled frame means all before it are done.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>

namespace engine {

class DeletionQueue {
 public:
  DeletionQueue() = default;
  DeletionQueue(const DeletionQueue&) = delete;
  DeletionQueue& operator=(const DeletionQueue&) = delete;
  ~DeletionQueue() { release_all(); }

  /// Keeps `object` until frame `last_use` is done (release(n) with n >= last_use).
  template <typename T>
  void retire(std::unique_ptr<T> object, std::uint64_t last_use) {
    if (!object) return;
    entries_.push_back({last_use, Owned(object.release(), [](void* p) { delete static_cast<T*>(p); })});
  }
  /// Destroys, oldest first, what only frames up to `completed` used.
  void release(std::uint64_t completed) {
    while (!entries_.empty() && entries_.front().last_use <= completed) entries_.pop_front();
  }
  /// Destroys everything (the device must be idle).
  void release_all() { entries_.clear(); }
  [[nodiscard]] std::size_t size() const { return entries_.size(); }

 private:
  using Owned = std::unique_ptr<void, void (*)(void*)>;
  struct Entry {
    std::uint64_t last_use;
    Owned object;
  };
  std::deque<Entry> entries_;  // in retirement order, so last_use never decreases
};

}  // namespace engine
