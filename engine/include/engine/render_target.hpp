// The one interface both render targets share: draw a scene seen by a camera.
#pragma once

#include "engine/camera.hpp"
#include "engine/scene.hpp"

#include <vulkan/vulkan.h>

namespace engine {

class RenderTarget {
 public:
  virtual ~RenderTarget() = default;
  /// Size in pixels of what render() draws into (0x0 while a window is minimised).
  virtual VkExtent2D extent() const = 0;
  /// Draws one frame. Returns false when nothing could be drawn (minimised window).
  virtual bool render(const Scene& scene, const Camera& camera) = 0;

  float aspect() const {
    const VkExtent2D e = extent();
    return e.height ? float(e.width) / float(e.height) : 1.0f;
  }
};

}  // namespace engine
