// Private to tools: a hash map from 64-bit keys (edge keys, vertex ids) to
// small values, stored in two flat arrays with linear probing.
//
// The cut looks up every edge the plane crosses; std::unordered_map spends
// most of that time allocating one node per entry, and on virtual machines
// fresh memory is expensive. Here an entry costs a slot in an array that is
// allocated a few times at most (doubling), and iteration runs in slot order,
// which is deterministic.
#pragma once

#include <cstdint>
#include <memory_resource>
#include <utility>
#include <vector>

namespace tools::detail {

template <class Value>
class FlatKeyMap {
 public:
  /// The one key that cannot be stored (marks empty slots).
  static constexpr std::uint64_t kEmpty = ~std::uint64_t(0);

  /// Arrays come from `memory` (an arena, for scratch maps). With
  /// `expected` 0 nothing is allocated until the first insertion or reserve:
  /// a small cut sizes its maps once it knows what it needs.
  explicit FlatKeyMap(std::size_t expected = 16,
                      std::pmr::memory_resource* memory = std::pmr::get_default_resource())
      : keys_(memory), values_(memory) {
    if (expected > 0) rehash(capacity_for(expected));
  }

  /// The value stored under `key`, default-constructed first if new; second
  /// tells whether it was inserted. The reference is valid until the next insertion.
  /// \pre key != kEmpty
  std::pair<Value&, bool> try_emplace(std::uint64_t key, const Value& initial = Value{}) {
    std::size_t slot = 0;
    if (!keys_.empty()) {
      for (slot = home(key); keys_[slot] != kEmpty; slot = (slot + 1) & mask_)
        if (keys_[slot] == key) return {values_[slot], false};
    }
    // Grown only when inserting, so a map reserved for n keys takes n
    // insertions and any number of lookups without rehashing.
    if (2 * (size_ + 1) > keys_.size()) {
      rehash(keys_.empty() ? capacity_for(1) : 2 * keys_.size());
      for (slot = home(key); keys_[slot] != kEmpty;) slot = (slot + 1) & mask_;
    }
    keys_[slot] = key;
    values_[slot] = initial;
    ++size_;
    return {values_[slot], true};
  }
  Value& operator[](std::uint64_t key) { return try_emplace(key).first; }

  /// Null when absent.
  [[nodiscard]] const Value* find(std::uint64_t key) const {
    if (keys_.empty()) return nullptr;
    for (std::size_t slot = home(key); keys_[slot] != kEmpty; slot = (slot + 1) & mask_)
      if (keys_[slot] == key) return &values_[slot];
    return nullptr;
  }

  [[nodiscard]] std::size_t size() const { return size_; }

  /// Room for `expected` entries in all without growing.
  void reserve(std::size_t expected) {
    if (expected == 0) return;
    const std::size_t capacity = capacity_for(expected);
    if (capacity > keys_.size()) rehash(capacity);
  }

  /// Calls f(key, value) for every entry, in slot order.
  template <class F>
  void for_each(F&& f) const {
    for (std::size_t slot = 0; slot < keys_.size(); ++slot)
      if (keys_[slot] != kEmpty) f(keys_[slot], values_[slot]);
  }

 private:
  static std::size_t capacity_for(std::size_t expected) {
    std::size_t c = 16;
    while (c < 2 * expected) c *= 2;
    return c;
  }
  // Fibonacci hashing: edge keys pack two vertex ids, whose low bits alone
  // would crowd neighbouring edges into neighbouring slots.
  [[nodiscard]] std::size_t home(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
  }
  void rehash(std::size_t capacity) {
    std::pmr::vector<std::uint64_t> old_keys(capacity, kEmpty, keys_.get_allocator());
    std::pmr::vector<Value> old_values(capacity, values_.get_allocator());
    old_keys.swap(keys_);
    old_values.swap(values_);
    mask_ = capacity - 1;
    shift_ = 64;
    for (std::size_t c = capacity; c > 1; c >>= 1) --shift_;
    for (std::size_t i = 0; i < old_keys.size(); ++i) {
      if (old_keys[i] == kEmpty) continue;
      std::size_t slot = home(old_keys[i]);
      while (keys_[slot] != kEmpty) slot = (slot + 1) & mask_;
      keys_[slot] = old_keys[i];
      values_[slot] = std::move(old_values[i]);
    }
  }

  std::pmr::vector<std::uint64_t> keys_;
  std::pmr::vector<Value> values_;
  std::size_t mask_ = 0;
  int shift_ = 64;
  std::size_t size_ = 0;
};

}  // namespace tools::detail
