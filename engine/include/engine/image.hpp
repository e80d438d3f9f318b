// GPU images (attachments, textures) and the layout-transition helper (synchronization2).
#pragma once

#include "engine/context.hpp"

#include <cstdint>
#include <vector>

namespace engine {

struct ImageCreateInfo {
  VkExtent2D extent{1, 1};
  VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
  VkImageUsageFlags usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
  uint32_t mip_levels = 1;
  /// Multisampled/depth attachments that never leave the GPU: uses lazily allocated
  /// memory where the device has it (tilers), plain device memory elsewhere.
  bool transient = false;
};

/// Move-only owner of a VkImage, its memory and one view of the whole image.
class GpuImage {
 public:
  GpuImage() = default;
  GpuImage(const Context& context, const ImageCreateInfo& info);
  ~GpuImage();
  GpuImage(GpuImage&& other) noexcept;
  GpuImage& operator=(GpuImage&& other) noexcept;
  GpuImage(const GpuImage&) = delete;
  GpuImage& operator=(const GpuImage&) = delete;

  VkImage handle() const { return image_; }
  VkImageView view() const { return view_; }
  VkFormat format() const { return format_; }
  VkExtent2D extent() const { return extent_; }
  VkImageAspectFlags aspect() const { return aspect_; }
  uint32_t mip_levels() const { return mip_levels_; }
  explicit operator bool() const { return image_ != VK_NULL_HANDLE; }

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkImage image_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{};
  VkImageAspectFlags aspect_ = VK_IMAGE_ASPECT_COLOR_BIT;
  uint32_t mip_levels_ = 1;
};

/// One image memory barrier (synchronization2) over the whole image, every mip level.
struct ImageTransition {
  VkImage image = VK_NULL_HANDLE;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
  VkImageLayout old_layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImageLayout new_layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkPipelineStageFlags2 src_stage = VK_PIPELINE_STAGE_2_NONE;
  VkAccessFlags2 src_access = VK_ACCESS_2_NONE;
  VkPipelineStageFlags2 dst_stage = VK_PIPELINE_STAGE_2_NONE;
  VkAccessFlags2 dst_access = VK_ACCESS_2_NONE;
};
/// Records all `transitions` in one vkCmdPipelineBarrier2.
void transition_images(VkCommandBuffer cmd, std::initializer_list<ImageTransition> transitions);

/// Records a copy of a colour image (already in TRANSFER_SRC_OPTIMAL) into a
/// host-visible buffer, and the barrier that makes it readable on the host
/// once the submission's fence has signalled. Readback of offscreen renders
/// and window captures alike.
void record_readback(VkCommandBuffer cmd, VkImage image, VkExtent2D extent, VkBuffer buffer);

struct TextureOptions {
  bool repeat = true;  ///< wrap coordinates outside [0, 1] (else clamp to the edge)
  /// Sample from a mip chain (box-filtered on the CPU): for patterns tiled
  /// many times across a surface, which would shimmer and alias without.
  /// Off for palette textures, whose small swatches must not blend.
  bool mipmaps = false;
};

/// A sampled RGBA8 texture (e.g. a material's base colour), uploaded once, with its sampler.
/// \throw std::invalid_argument when `rgba` does not hold width*height*4 bytes or a size is 0.
class Texture {
 public:
  Texture(const Context& context, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba,
          const TextureOptions& options = {});
  ~Texture();
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;

  VkImageView view() const { return image_.view(); }
  VkSampler sampler() const { return sampler_; }
  uint32_t width() const { return image_.extent().width; }
  uint32_t height() const { return image_.extent().height; }

 private:
  VkDevice device_;
  GpuImage image_;
  VkSampler sampler_ = VK_NULL_HANDLE;
};

/// What a scene pass draws into besides its final colour image: a transient
/// multisampled colour image (empty without MSAA, resolved into the final one)
/// and the depth buffer, both at `samples`. Offscreen and window targets share it.
/// Single-sample depth can also be sampled (where the format allows), for depth-darkening.
struct PassAttachments {
  GpuImage multisample;
  GpuImage depth;
};
PassAttachments make_pass_attachments(const Context& context, VkExtent2D extent, VkFormat colour_format,
                                      VkSampleCountFlagBits samples);

}  // namespace engine
