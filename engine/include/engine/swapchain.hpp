// VkSwapchainKHR with its image views; recreated by Window on resize.
#pragma once

#include "engine/context.hpp"

#include <vector>

namespace engine {

struct SwapchainCreateInfo {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VkExtent2D extent{};  ///< wanted size (framebuffer pixels); clamped to what the surface allows
  bool vsync = true;    ///< FIFO; otherwise MAILBOX or IMMEDIATE where available
  VkSwapchainKHR old_swapchain = VK_NULL_HANDLE;
};

class Swapchain {
 public:
  Swapchain(const Context& context, const SwapchainCreateInfo& info);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  VkSwapchainKHR handle() const { return swapchain_; }
  VkFormat format() const { return format_; }
  VkExtent2D extent() const { return extent_; }
  const std::vector<VkImage>& images() const { return images_; }
  const std::vector<VkImageView>& views() const { return views_; }
  /// Whether images can be copied from (window screenshots).
  bool transfer_source() const { return transfer_source_; }

 private:
  VkDevice device_;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{};
  std::vector<VkImage> images_;
  std::vector<VkImageView> views_;
  bool transfer_source_ = false;
};

}  // namespace engine
