// Internal: the depth-darkening post-process of RenderStyle::depth_darkening. Two full-screen
// fragment passes after the scene pass: a horizontal Gaussian of linearised depth into an
// R32F image, then the vertical Gaussian and the unsharp mask, multiplied into the image.
#pragma once

#include "engine/camera.hpp"
#include "engine/image.hpp"
#include "engine/pipeline.hpp"
#include "engine/render_style.hpp"

#include <optional>
#include <vector>

namespace engine {

/// \throw std::invalid_argument when a setting is negative or not finite, or max_darkening > 1.
void check_depth_darkening_settings(const DepthDarkeningSettings& settings);

class DepthDarkeningPass {
 public:
  /// \throw std::runtime_error when the depth format cannot be sampled on this device.
  DepthDarkeningPass(const Context& context, VkFormat colour_format, uint32_t frames_in_flight, VkPipelineCache cache);
  ~DepthDarkeningPass();
  DepthDarkeningPass(const DepthDarkeningPass&) = delete;
  DepthDarkeningPass& operator=(const DepthDarkeningPass&) = delete;

  /// Makes frame slot `frame`'s images `extent`-sized. With `multisampled`, returns the
  /// single-sample depth image the scene pass resolves into (already recorded into
  /// DEPTH_ATTACHMENT_OPTIMAL on `cmd`); else VK_NULL_HANDLE.
  VkImageView begin_frame(VkCommandBuffer cmd, uint32_t frame, VkExtent2D extent, bool multisampled);

  /// Records both passes. `depth_image`/`depth_view`: the single-sample depth of the frame,
  /// in DEPTH_ATTACHMENT_OPTIMAL (left so again); null to use the resolve image from
  /// begin_frame(). `colour`: the final image, in COLOR_ATTACHMENT_OPTIMAL, darkened in place.
  void record(VkCommandBuffer cmd, uint32_t frame, VkImage depth_image, VkImageView depth_view, VkImageView colour,
              const Camera& camera, const Bounds& scene_bounds, const DepthDarkeningSettings& settings);

 private:
  void make_pipelines();
  struct FrameImages {
    VkExtent2D extent{};
    GpuImage blurred_rows;   // R32F, horizontal blur of linearised depth
    GpuImage depth_resolve;  // single-sample depth when the scene pass is multisampled
  };
  const Context& context_;
  VkFormat colour_format_;
  VkPipelineCache cache_;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkSampler sampler_ = VK_NULL_HANDLE;
  std::vector<FrameImages> frames_;
  std::optional<Pipeline> blur_, darken_;
};

}  // namespace engine
