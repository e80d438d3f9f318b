// Graphics pipelines for dynamic rendering, built from a create-info with usable defaults.
#pragma once

#include "engine/context.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace engine {

struct PipelineCreateInfo {
  std::span<const uint32_t> vertex_spirv;
  std::span<const uint32_t> fragment_spirv;
  std::vector<VkVertexInputBindingDescription> vertex_bindings;
  std::vector<VkVertexInputAttributeDescription> vertex_attributes;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPolygonMode polygon_mode = VK_POLYGON_MODE_FILL;
  /// Architectural models rarely have consistent winding: draw both sides by default.
  VkCullModeFlags cull_mode = VK_CULL_MODE_NONE;
  bool depth_test = true;
  bool depth_write = true;
  VkCompareOp depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
  bool alpha_blend = false;
  /// Result = destination colour * source colour: passes that darken what is already drawn.
  bool multiply_blend = false;
  /// Off for passes that only write depth.
  bool colour_write = true;
  bool dynamic_line_width = false;
  VkFormat colour_format = VK_FORMAT_R8G8B8A8_UNORM;
  VkFormat depth_format = VK_FORMAT_D32_SFLOAT;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  std::vector<VkDescriptorSetLayout> set_layouts;
  std::vector<VkPushConstantRange> push_constants;
  /// 32-bit specialisation constants of the fragment shader; element i sets constant_id i.
  std::vector<uint32_t> fragment_constants;
};

/// Move-only owner of a VkPipeline and its VkPipelineLayout.
class Pipeline {
 public:
  Pipeline() = default;
  Pipeline(const Context& context, const PipelineCreateInfo& info, VkPipelineCache cache = VK_NULL_HANDLE);
  ~Pipeline();
  Pipeline(Pipeline&& other) noexcept;
  Pipeline& operator=(Pipeline&& other) noexcept;
  Pipeline(const Pipeline&) = delete;
  Pipeline& operator=(const Pipeline&) = delete;

  VkPipeline handle() const { return pipeline_; }
  VkPipelineLayout layout() const { return layout_; }
  explicit operator bool() const { return pipeline_ != VK_NULL_HANDLE; }

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
};

}  // namespace engine
