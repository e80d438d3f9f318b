#include "depth_darkening.hpp"

#include "vk_check.hpp"

#include <shaders/depth_blur_frag.h>
#include <shaders/depth_darken_frag.h>
#include <shaders/fullscreen_vert.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace engine {
namespace {

/// Mirror of `Darkening` in shaders/depth_darkening.glsl.
struct DarkeningConstants {
  float near_plane;
  float far_plane;
  float orthographic;
  float depth_min;
  float inv_depth_extent;
  float sigma;
  float strength;
  float max_darkening;
  int32_t radius;
  float darken_background;
};

constexpr VkFormat blurred_format = VK_FORMAT_R32_SFLOAT;  // normalised depth steps at intersections are small
constexpr int max_radius_px = 64;                           // bounds the cost at any image size
constexpr VkPipelineStageFlags2 fragment_tests =
    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;

template <std::size_t N>
std::span<const uint32_t> spirv(const uint32_t (&code)[N]) {
  return {code, N};
}

void begin_fullscreen(VkCommandBuffer cmd, VkImageView view, VkExtent2D extent, VkAttachmentLoadOp load) {
  VkRenderingAttachmentInfo colour{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  colour.imageView = view;
  colour.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  colour.loadOp = load;
  colour.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, extent};
  ri.layerCount = 1;
  ri.colorAttachmentCount = 1;
  ri.pColorAttachments = &colour;
  vkCmdBeginRendering(cmd, &ri);
  const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

// The shaders' constants: depth scaled to the scene's own range, so strength
// means the same for a chair and a city; the blur radius in pixels of a frame
// `height` pixels high.
DarkeningConstants darkening_constants(const Camera& camera, const Bounds& scene_bounds,
                                       const DepthDarkeningSettings& settings, uint32_t height) {
  const glm::vec3 eye = camera.eye(), forward = camera.forward();
  float nearest = std::numeric_limits<float>::max(), farthest = std::numeric_limits<float>::lowest();
  if (scene_bounds.valid()) {
    for (int i = 0; i < 8; ++i) {
      const glm::vec3 c{(i & 1) ? scene_bounds.max.x : scene_bounds.min.x, (i & 2) ? scene_bounds.max.y : scene_bounds.min.y,
                        (i & 4) ? scene_bounds.max.z : scene_bounds.min.z};
      const float z = glm::dot(c - eye, forward);
      nearest = std::min(nearest, z);
      farthest = std::max(farthest, z);
    }
  } else {
    nearest = camera.near_plane();
    farthest = camera.far_plane();
  }
  const int radius =
      std::clamp(int(std::lround(settings.radius * float(height))), 1, max_radius_px);
  DarkeningConstants pc{};
  pc.near_plane = camera.near_plane();
  pc.far_plane = camera.far_plane();
  pc.orthographic = camera.orthographic ? 1.0f : 0.0f;
  pc.depth_min = nearest;
  pc.inv_depth_extent = 1.0f / std::max(farthest - nearest, 1e-6f);
  pc.sigma = std::max(float(radius) / 3.0f, 0.5f);
  pc.strength = settings.strength;
  pc.max_darkening = settings.max_darkening;
  pc.radius = radius;
  pc.darken_background = settings.darken_background ? 1.0f : 0.0f;
  return pc;
}

// Depth becomes readable; the scene pass's colour (and its resolve) must land before the
// darkening pass blends into it. One barrier for all three.
void barrier_before_blur(VkCommandBuffer cmd, VkImage depth_image, VkImage blurred_rows) {
  VkImageMemoryBarrier2 images[2]{};
  images[0] = {VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  images[0].srcStageMask = fragment_tests;
  images[0].srcAccessMask = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  images[0].dstStageMask = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
  images[0].dstAccessMask = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
  images[0].oldLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  images[0].newLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  images[0].srcQueueFamilyIndex = images[0].dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  images[0].image = depth_image;
  images[0].subresourceRange = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
  images[1] = images[0];
  images[1].srcStageMask = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;  // this slot's last frame read it
  images[1].srcAccessMask = VK_ACCESS_2_NONE;
  images[1].dstStageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  images[1].dstAccessMask = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  images[1].oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  images[1].newLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  images[1].image = blurred_rows;
  images[1].subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  VkMemoryBarrier2 colour_written{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  colour_written.srcStageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  colour_written.srcAccessMask = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  colour_written.dstStageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  colour_written.dstAccessMask = VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &colour_written;
  dep.imageMemoryBarrierCount = 2;
  dep.pImageMemoryBarriers = images;
  vkCmdPipelineBarrier2(cmd, &dep);

}

}  // namespace

void check_depth_darkening_settings(const DepthDarkeningSettings& s) {
  auto bad = [](float v) { return !std::isfinite(v) || v < 0.0f; };
  if (bad(s.radius) || bad(s.strength) || bad(s.max_darkening) || s.max_darkening > 1.0f)
    throw std::invalid_argument(
        "engine: depth-darkening settings must be finite and not negative, max_darkening at most 1");
}

DepthDarkeningPass::DepthDarkeningPass(const Context& context, VkFormat colour_format, uint32_t frames_in_flight,
                                       VkPipelineCache cache)
    : context_(context), colour_format_(colour_format), cache_(cache), frames_(frames_in_flight) {
  VkFormatProperties props{};
  vkGetPhysicalDeviceFormatProperties(context.physical_device(), context.depth_format(), &props);
  if (!(props.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT))
    throw std::runtime_error("engine: the depth-darkening style needs a depth format the shaders can read; "
                             "this device's depth format cannot be sampled");
  VkDescriptorSetLayoutBinding bindings[2]{};
  bindings[0] = {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  bindings[1] = {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  li.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
  li.bindingCount = 2;
  li.pBindings = bindings;
  VK_CHECK(vkCreateDescriptorSetLayout(context.device(), &li, nullptr, &set_layout_));
  // Every read is a texelFetch; the sampler exists because combined descriptors need one.
  VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  si.magFilter = si.minFilter = VK_FILTER_NEAREST;
  si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  if (vkCreateSampler(context.device(), &si, nullptr, &sampler_) != VK_SUCCESS) {
    vkDestroyDescriptorSetLayout(context.device(), set_layout_, nullptr);
    throw std::runtime_error("engine: cannot create the depth-darkening sampler");
  }
}

DepthDarkeningPass::~DepthDarkeningPass() {
  vkDestroySampler(context_.device(), sampler_, nullptr);
  vkDestroyDescriptorSetLayout(context_.device(), set_layout_, nullptr);
}

VkImageView DepthDarkeningPass::begin_frame(VkCommandBuffer cmd, uint32_t frame, VkExtent2D extent, bool multisampled) {
  FrameImages& f = frames_.at(frame);
  if (f.extent.width != extent.width || f.extent.height != extent.height || bool(f.depth_resolve) != multisampled) {
    f.blurred_rows = GpuImage(context_, {.extent = extent,
                                         .format = blurred_format,
                                         .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT});
    f.depth_resolve = multisampled ? GpuImage(context_, {.extent = extent,
                                                         .format = context_.depth_format(),
                                                         .usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
                                                                  VK_IMAGE_USAGE_SAMPLED_BIT,
                                                         .aspect = VK_IMAGE_ASPECT_DEPTH_BIT})
                                   : GpuImage();
    f.extent = extent;
  }
  if (!multisampled) return VK_NULL_HANDLE;
  // The resolve writes it in the late fragment tests; this slot's last frame read it in a shader.
  transition_images(cmd, {{.image = f.depth_resolve.handle(),
                           .aspect = VK_IMAGE_ASPECT_DEPTH_BIT,
                           .new_layout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                           .src_stage = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                           .dst_stage = fragment_tests,
                           .dst_access = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT}});
  return f.depth_resolve.view();
}

// The blur and darken pipelines, made on the first depth-darkened frame.
void DepthDarkeningPass::make_pipelines() {
  if (blur_ && darken_) return;
  PipelineCreateInfo pi;
  pi.vertex_spirv = spirv(spirv_fullscreen_vert);
  pi.depth_format = VK_FORMAT_UNDEFINED;
  pi.depth_test = pi.depth_write = false;
  pi.set_layouts = {set_layout_};
  pi.push_constants = {{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(DarkeningConstants)}};
  pi.fragment_spirv = spirv(spirv_depth_blur_frag);
  pi.colour_format = blurred_format;
  blur_.emplace(context_, pi, cache_);
  pi.fragment_spirv = spirv(spirv_depth_darken_frag);
  pi.colour_format = colour_format_;
  pi.multiply_blend = true;
  darken_.emplace(context_, pi, cache_);
}

void DepthDarkeningPass::record(VkCommandBuffer cmd, uint32_t frame, VkImage depth_image, VkImageView depth_view,
                                VkImageView colour, const Camera& camera, const Bounds& scene_bounds,
                                const DepthDarkeningSettings& settings) {
  check_depth_darkening_settings(settings);
  FrameImages& f = frames_.at(frame);
  if (!depth_image) {
    depth_image = f.depth_resolve.handle();
    depth_view = f.depth_resolve.view();
  }
  if (!depth_image || !f.blurred_rows)
    throw std::logic_error("engine::DepthDarkeningPass::record: no depth image (call begin_frame first)");

  make_pipelines();

  const DarkeningConstants pc = darkening_constants(camera, scene_bounds, settings, f.extent.height);

  barrier_before_blur(cmd, depth_image, f.blurred_rows.handle());

  VkDescriptorImageInfo depth_info{sampler_, depth_view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkDescriptorImageInfo rows_info{sampler_, f.blurred_rows.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet writes[2]{};
  writes[0] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, VK_NULL_HANDLE, 0, 0, 1,
               VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &depth_info, nullptr, nullptr};
  writes[1] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, nullptr, VK_NULL_HANDLE, 1, 0, 1,
               VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, &rows_info, nullptr, nullptr};

  // Horizontal pass: reads only the depth (binding 1 is not yet readable and not used).
  begin_fullscreen(cmd, f.blurred_rows.view(), f.extent, VK_ATTACHMENT_LOAD_OP_DONT_CARE);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, blur_->handle());
  context_.cmd_push_descriptor_set(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, blur_->layout(), 0, 1, writes);
  vkCmdPushConstants(cmd, blur_->layout(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(pc), &pc);
  vkCmdDraw(cmd, 3, 1, 0, 0);
  vkCmdEndRendering(cmd);

  transition_images(cmd, {{.image = f.blurred_rows.handle(),
                           .old_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                           .new_layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                           .src_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                           .src_access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                           .dst_stage = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                           .dst_access = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT}});

  // Vertical pass and the mask, blended (multiplied) into the final image.
  begin_fullscreen(cmd, colour, f.extent, VK_ATTACHMENT_LOAD_OP_LOAD);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, darken_->handle());
  context_.cmd_push_descriptor_set(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, darken_->layout(), 0, 2, writes);
  vkCmdPushConstants(cmd, darken_->layout(), VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(pc), &pc);
  vkCmdDraw(cmd, 3, 1, 0, 0);
  vkCmdEndRendering(cmd);

  // Back to an attachment, as the targets expect to find it (they discard it next frame).
  transition_images(cmd, {{.image = depth_image,
                           .aspect = VK_IMAGE_ASPECT_DEPTH_BIT,
                           .old_layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                           .new_layout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                           .src_stage = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                           .dst_stage = fragment_tests,
                           .dst_access = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                                         VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT}});
}

}  // namespace engine
