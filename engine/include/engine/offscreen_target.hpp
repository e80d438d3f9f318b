// Headless rendering into GPU images with CPU readback; needs no display.
#pragma once

#include "engine/buffer.hpp"
#include "engine/image.hpp"
#include "engine/png.hpp"
#include "engine/render_target.hpp"
#include "engine/renderer.hpp"

#include <filesystem>

namespace engine {

struct OffscreenTargetCreateInfo {
  uint32_t width = 1280;
  uint32_t height = 720;
  /// Upper bound on MSAA; the device maximum is used when lower. 1 disables MSAA.
  VkSampleCountFlagBits max_samples = VK_SAMPLE_COUNT_4_BIT;
};

/// \code
///   engine::OffscreenTarget target(context, {.width = 1280, .height = 720});
///   target.render(scene, camera);   // blocks until the GPU has finished
///   target.render(scene, camera, {.style = engine::RenderStyle::depth_darkening});
///   target.save_png("view.png");
/// \endcode
class OffscreenTarget final : public RenderTarget {
 public:
  /// \throw std::invalid_argument when width or height is 0 or above 16384.
  OffscreenTarget(const Context& context, const OffscreenTargetCreateInfo& info = {});
  ~OffscreenTarget() override;
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  VkExtent2D extent() const override { return extent_; }
  /// Records, submits and waits for one frame (RenderStyle::standard); always returns true.
  bool render(const Scene& scene, const Camera& camera) override { return render(scene, camera, RenderOptions{}); }
  /// The same in a collage style: `target.render(scene, camera, {.style = RenderStyle::back_to_front})`.
  /// \throw std::invalid_argument for depth-darkening settings that are negative or not finite.
  bool render(const Scene& scene, const Camera& camera, const RenderOptions& options);
  /// The last rendered frame as RGBA8. \throw std::logic_error before the first render().
  RgbaImage read_pixels();
  /// read_pixels() written as PNG. \throw std::runtime_error naming the file on failure.
  void save_png(const std::filesystem::path& path);

  VkSampleCountFlagBits samples() const { return renderer_.samples(); }
  Renderer& renderer() { return renderer_; }

 private:
  const Context& context_;
  VkExtent2D extent_;
  Renderer renderer_;
  GpuImage colour_;       // final single-sample image, read back
  PassAttachments attachments_;
  Buffer readback_;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  bool rendered_ = false;
};

}  // namespace engine
