// Internal: turns VkResult failures into exceptions that name the call.
#pragma once

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>

namespace engine::detail {

const char* vk_result_name(VkResult result);

[[noreturn]] inline void throw_vk_error(VkResult result, const char* what) {
  throw std::runtime_error(std::string("Vulkan call failed: ") + what + " returned " + vk_result_name(result));
}

inline void vk_check(VkResult result, const char* what) {
  if (result != VK_SUCCESS) throw_vk_error(result, what);
}

}  // namespace engine::detail

#define VK_CHECK(call) ::engine::detail::vk_check((call), #call)
