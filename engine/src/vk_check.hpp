// Internal: turns VkResult failures into exceptions that name the call.
#pragma once

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <cstdint>
#include <string>
#include <vector>

namespace engine::detail {

const char* vk_result_name(VkResult result);

[[noreturn]] inline void throw_vk_error(VkResult result, const char* what) {
  throw std::runtime_error(std::string("Vulkan call failed: ") + what + " returned " + vk_result_name(result));
}

inline void vk_check(VkResult result, const char* what) {
  if (result != VK_SUCCESS) throw_vk_error(result, what);
}

/// The two-call idiom of vkEnumerate* and vkGet*KHR: asks for the count, then
/// the items, and asks again while the answer is VK_INCOMPLETE (the list grew
/// between the calls, as layers and devices can). `call(count, items)` wraps
/// the Vulkan function. \throw std::runtime_error naming `what` on any error.
template <typename T, typename Call>
std::vector<T> vk_enumerate(const char* what, Call&& call) {
  constexpr int kAttempts = 8;
  for (int attempt = 1;; ++attempt) {
    uint32_t count = 0;
    vk_check(call(&count, static_cast<T*>(nullptr)), what);
    std::vector<T> items(count);
    const VkResult result = call(&count, items.data());
    if (result == VK_INCOMPLETE && attempt < kAttempts) continue;
    vk_check(result, what);
    items.resize(count);
    return items;
  }
}

}  // namespace engine::detail

#define VK_CHECK(call) ::engine::detail::vk_check((call), #call)
