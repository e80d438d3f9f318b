// GPU buffers: one VkBuffer with its own memory (the renderer holds few, large ones).
#pragma once

#include "engine/context.hpp"

#include <cstddef>

namespace engine {

struct BufferCreateInfo {
  VkDeviceSize size = 0;
  VkBufferUsageFlags usage = 0;
  /// Host-visible, coherent and persistently mapped (per-frame data), instead of device-local.
  bool host_visible = false;
};

/// Move-only owner of a VkBuffer and its VkDeviceMemory.
class Buffer {
 public:
  Buffer() = default;
  Buffer(const Context& context, const BufferCreateInfo& info);
  ~Buffer();
  Buffer(Buffer&& other) noexcept;
  Buffer& operator=(Buffer&& other) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  /// A device-local buffer holding `bytes`: written directly where device memory is
  /// host-visible (integrated GPUs, lavapipe), otherwise through a staging copy.
  static Buffer with_data(const Context& context, VkBufferUsageFlags usage, const void* bytes, VkDeviceSize size);

  VkBuffer handle() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  /// Mapped pointer of a host-visible buffer, nullptr otherwise.
  void* mapped() const { return mapped_; }
  explicit operator bool() const { return buffer_ != VK_NULL_HANDLE; }

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
};

}  // namespace engine
