// Private to tools: the memory an algorithm's scratch arrays come from.
//
// A bump allocator that frees everything at once when it goes away: the cut
// draws some sixty arrays per call, most of them a few dozen bytes for the
// small components users cut interactively, where one heap allocation each
// would cost more than the cut. The first kInline bytes sit inside the
// object; beyond that, blocks from the heap, each at least twice the last.
// (std::pmr::monotonic_buffer_resource does the same, at about three times
// the cost per allocation in libstdc++ 12.)
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory_resource>
#include <new>

namespace tools::detail {

class ScratchArena final : public std::pmr::memory_resource {
 public:
  static constexpr std::size_t kInline = 16384;

  ScratchArena() = default;
  ScratchArena(const ScratchArena&) = delete;
  ScratchArena& operator=(const ScratchArena&) = delete;
  ~ScratchArena() override {
    while (blocks_ != nullptr) {
      Block* next = blocks_->next;
      ::operator delete(blocks_, blocks_->bytes);
      blocks_ = next;
    }
  }

 private:
  struct Block {
    Block* next;
    std::size_t bytes;  // including this header
  };

  void* do_allocate(std::size_t bytes, std::size_t alignment) override {
    auto at = (reinterpret_cast<std::uintptr_t>(next_) + alignment - 1) & ~std::uintptr_t(alignment - 1);
    if (at + bytes > reinterpret_cast<std::uintptr_t>(end_)) [[unlikely]] {
      grow(bytes + alignment);
      at = (reinterpret_cast<std::uintptr_t>(next_) + alignment - 1) & ~std::uintptr_t(alignment - 1);
    }
    next_ = reinterpret_cast<std::byte*>(at + bytes);
    return reinterpret_cast<void*>(at);
  }
  void do_deallocate(void*, std::size_t, std::size_t) override {}
  [[nodiscard]] bool do_is_equal(const std::pmr::memory_resource& other) const noexcept override {
    return this == &other;
  }

  void grow(std::size_t at_least) {
    block_bytes_ = std::max(2 * block_bytes_, at_least + sizeof(Block));
    auto* block = static_cast<Block*>(::operator new(block_bytes_));
    *block = {blocks_, block_bytes_};
    blocks_ = block;
    next_ = reinterpret_cast<std::byte*>(block + 1);
    end_ = reinterpret_cast<std::byte*>(block) + block_bytes_;
  }

  alignas(std::max_align_t) std::byte inline_[kInline];
  std::byte* next_ = inline_;
  std::byte* end_ = inline_ + kInline;
  Block* blocks_ = nullptr;
  std::size_t block_bytes_ = kInline;
};

}  // namespace tools::detail
