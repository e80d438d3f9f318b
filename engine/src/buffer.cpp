#include "engine/buffer.hpp"

#include "vk_check.hpp"

#include <cstring>
#include <utility>

namespace engine {
namespace {

constexpr VkMemoryPropertyFlags host_flags = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;

}  // namespace

Buffer::Buffer(const Context& context, const BufferCreateInfo& info) : device_(context.device()), size_(info.size) {
  if (info.size == 0) throw std::invalid_argument("engine::Buffer: size must be positive");
  VkBufferCreateInfo bi{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bi.size = info.size;
  bi.usage = info.usage;
  bi.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VK_CHECK(vkCreateBuffer(device_, &bi, nullptr, &buffer_));
  try {
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device_, buffer_, &req);
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.allocationSize = req.size;
    if (info.host_visible) {
      // Prefer memory that is also device-local (UMA / resizable BAR) for per-frame data.
      const VkMemoryPropertyFlags both = host_flags | VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
      ai.memoryTypeIndex = context.has_memory_type(req.memoryTypeBits, both)
                               ? context.find_memory_type(req.memoryTypeBits, both)
                               : context.find_memory_type(req.memoryTypeBits, host_flags);
    } else {
      ai.memoryTypeIndex = context.find_memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    }
    VK_CHECK(vkAllocateMemory(device_, &ai, nullptr, &memory_));
    VK_CHECK(vkBindBufferMemory(device_, buffer_, memory_, 0));
    if (info.host_visible) VK_CHECK(vkMapMemory(device_, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
  } catch (...) {
    release();
    throw;
  }
}

Buffer Buffer::with_data(const Context& context, VkBufferUsageFlags usage, const void* bytes, VkDeviceSize size) {
  // Probe the memory types this usage allows; direct writes avoid a copy on UMA devices.
  VkBufferCreateInfo probe_info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  probe_info.size = size;
  probe_info.usage = usage;
  VkBuffer probe = VK_NULL_HANDLE;
  VK_CHECK(vkCreateBuffer(context.device(), &probe_info, nullptr, &probe));
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(context.device(), probe, &req);
  vkDestroyBuffer(context.device(), probe, nullptr);

  if (context.has_memory_type(req.memoryTypeBits, host_flags | VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT)) {
    Buffer direct(context, {.size = size, .usage = usage, .host_visible = true});
    std::memcpy(direct.mapped(), bytes, size);
    return direct;
  }
  Buffer staging(context, {.size = size, .usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT, .host_visible = true});
  std::memcpy(staging.mapped(), bytes, size);
  Buffer target(context, {.size = size, .usage = usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT});
  context.immediate_submit([&](VkCommandBuffer cmd) {
    VkBufferCopy region{0, 0, size};
    vkCmdCopyBuffer(cmd, staging.handle(), target.handle(), 1, &region);
  });
  return target;
}

Buffer::~Buffer() { release(); }

Buffer::Buffer(Buffer&& other) noexcept { *this = std::move(other); }

Buffer& Buffer::operator=(Buffer&& other) noexcept {
  if (this != &other) {
    release();
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
    memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
    size_ = std::exchange(other.size_, 0);
    mapped_ = std::exchange(other.mapped_, nullptr);
  }
  return *this;
}

void Buffer::release() {
  if (buffer_) vkDestroyBuffer(device_, buffer_, nullptr);
  if (memory_) vkFreeMemory(device_, memory_, nullptr);
  buffer_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
  mapped_ = nullptr;
}

}  // namespace engine
