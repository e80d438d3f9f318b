#include "engine/swapchain.hpp"

#include "vk_check.hpp"

#include <algorithm>

namespace engine {

Swapchain::Swapchain(const Context& context, const SwapchainCreateInfo& info) : device_(context.device()) {
  VkPhysicalDevice gpu = context.physical_device();
  VkSurfaceCapabilitiesKHR caps;
  VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(gpu, info.surface, &caps));

  const auto formats = detail::vk_enumerate<VkSurfaceFormatKHR>(
      "vkGetPhysicalDeviceSurfaceFormatsKHR", [&](uint32_t* n, VkSurfaceFormatKHR* out) {
        return vkGetPhysicalDeviceSurfaceFormatsKHR(gpu, info.surface, n, out);
      });
  if (formats.empty()) throw std::runtime_error("the window surface offers no image formats");
  // UNORM, like the offscreen target, so windows and PNGs look the same.
  VkSurfaceFormatKHR chosen = formats.front();
  for (const VkSurfaceFormatKHR& f : formats)
    if ((f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM) &&
        f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
      chosen = f;
      break;
    }
  format_ = chosen.format;

  const auto modes = detail::vk_enumerate<VkPresentModeKHR>(
      "vkGetPhysicalDeviceSurfacePresentModesKHR", [&](uint32_t* n, VkPresentModeKHR* out) {
        return vkGetPhysicalDeviceSurfacePresentModesKHR(gpu, info.surface, n, out);
      });
  VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;  // always available
  if (!info.vsync) {
    for (VkPresentModeKHR m : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR})
      if (std::find(modes.begin(), modes.end(), m) != modes.end()) {
        mode = m;
        break;
      }
  }

  if (caps.currentExtent.width != UINT32_MAX) {
    extent_ = caps.currentExtent;
  } else {
    extent_.width = std::clamp(info.extent.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent_.height = std::clamp(info.extent.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  uint32_t image_count = caps.minImageCount + 1;
  if (caps.maxImageCount > 0) image_count = std::min(image_count, caps.maxImageCount);
  transfer_source_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;

  VkSwapchainCreateInfoKHR ci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  ci.surface = info.surface;
  ci.minImageCount = image_count;
  ci.imageFormat = chosen.format;
  ci.imageColorSpace = chosen.colorSpace;
  ci.imageExtent = extent_;
  ci.imageArrayLayers = 1;
  ci.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | (transfer_source_ ? VK_IMAGE_USAGE_TRANSFER_SRC_BIT : 0);
  ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ci.preTransform = caps.currentTransform;
  ci.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                          ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                          : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
  ci.presentMode = mode;
  ci.clipped = VK_TRUE;
  ci.oldSwapchain = info.old_swapchain;
  VK_CHECK(vkCreateSwapchainKHR(device_, &ci, nullptr, &swapchain_));

  try {
    images_ = detail::vk_enumerate<VkImage>("vkGetSwapchainImagesKHR", [&](uint32_t* n, VkImage* out) {
      return vkGetSwapchainImagesKHR(device_, swapchain_, n, out);
    });
    for (VkImage image : images_) {
      VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
      vi.image = image;
      vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
      vi.format = format_;
      vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
      VkImageView view = VK_NULL_HANDLE;
      VK_CHECK(vkCreateImageView(device_, &vi, nullptr, &view));
      views_.push_back(view);
    }
  } catch (...) {
    for (VkImageView v : views_) vkDestroyImageView(device_, v, nullptr);
    vkDestroySwapchainKHR(device_, swapchain_, nullptr);
    throw;
  }
}

Swapchain::~Swapchain() {
  for (VkImageView v : views_) vkDestroyImageView(device_, v, nullptr);
  vkDestroySwapchainKHR(device_, swapchain_, nullptr);
}

}  // namespace engine
