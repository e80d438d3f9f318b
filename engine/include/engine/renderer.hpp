// Records a Scene into a command buffer as one dynamic-rendering pass: lit opaque meshes,
// wireframe overlay, ground grid, lines and points, composed in one of the RenderStyles
// (depth-darkening adds two full-screen passes). Used by both render targets.
#pragma once

#include "engine/buffer.hpp"
#include "engine/camera.hpp"
#include "engine/image.hpp"
#include "engine/pipeline.hpp"
#include "engine/render_style.hpp"
#include "engine/scene.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace engine {

struct RendererCreateInfo {
  VkFormat colour_format = VK_FORMAT_R8G8B8A8_UNORM;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  /// Per-frame buffers are kept this many times so the CPU can fill one while the GPU reads another.
  uint32_t frames_in_flight = 1;
};

/// The attachments of one frame. The target has put them in COLOR_ATTACHMENT_OPTIMAL /
/// DEPTH_ATTACHMENT_OPTIMAL; their previous contents are discarded (cleared).
struct FrameAttachments {
  VkExtent2D extent{};
  VkImageView colour = VK_NULL_HANDLE;   ///< multisampled image when samples > 1, else the final image
  VkImageView resolve = VK_NULL_HANDLE;  ///< final single-sample image when samples > 1
  VkImageView depth = VK_NULL_HANDLE;
  /// The depth image itself. RenderStyle::depth_darkening without MSAA reads it in a shader
  /// (make_pass_attachments gives single-sample depth the SAMPLED usage for this) and
  /// needs it; with MSAA the renderer resolves depth into an image of its own.
  VkImage depth_image = VK_NULL_HANDLE;
};

class DepthDarkeningPass;

class Renderer {
 public:
  Renderer(const Context& context, const RendererCreateInfo& info);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Fills frame slot `frame` (whose previous submission must have completed) with this
  /// frame's uniforms and line vertices, then records the pass into `cmd`. The final image
  /// is left in COLOR_ATTACHMENT_OPTIMAL, the depth in DEPTH_ATTACHMENT_OPTIMAL.
  /// \throw std::invalid_argument for depth-darkening without MSAA and without
  ///        `target.depth_image`, or with settings that are negative or not finite.
  void record(VkCommandBuffer cmd, uint32_t frame, const FrameAttachments& target, const Scene& scene,
              const Camera& camera, const RenderOptions& options = {});

  VkSampleCountFlagBits samples() const { return info_.samples; }
  VkFormat colour_format() const { return info_.colour_format; }
  VkFormat depth_format() const;

 private:
  struct FrameData {
    Buffer uniforms;
    Buffer lines;  // line + point vertices, grows on demand
  };
  const Pipeline& pipeline(std::optional<Pipeline>& slot, int kind);
  // record's steps, in order.
  glm::mat4 write_frame_uniforms(FrameData& frame, const Scene& scene, const Camera& camera, float aspect);
  /// The grid's, the lines' and the points' vertices, in that order in one buffer; returns the grid's count.
  uint32_t write_line_vertices(FrameData& frame, const Scene& scene, const Camera& camera, uint32_t height);
  void begin_rendering(VkCommandBuffer cmd, uint32_t frame_index, const FrameAttachments& target, const Scene& scene,
                       bool darken, bool multisampled);
  class PassRecorder;  // the pass's draws (renderer.cpp)

  const Context& context_;
  RendererCreateInfo info_;
  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineCache cache_ = VK_NULL_HANDLE;
  std::unique_ptr<Texture> white_;
  std::vector<FrameData> frames_;
  // Built on first use: pipeline compilation dominates start-up on CPU devices.
  std::optional<Pipeline> mesh_, mesh_textured_, wire_edges_, wire_triangles_, lines_, lines_on_top_, points_,
      points_on_top_, depth_reset_;
  std::unique_ptr<DepthDarkeningPass> darkening_;  // made on the first depth-darkened frame
};

}  // namespace engine
