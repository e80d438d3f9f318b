#include "engine/offscreen_target.hpp"

#include "vk_check.hpp"

#include <algorithm>
#include <cstring>

namespace engine {
namespace {

constexpr VkFormat offscreen_format = VK_FORMAT_R8G8B8A8_UNORM;

VkExtent2D checked_extent(const OffscreenTargetCreateInfo& info) {
  if (info.width == 0 || info.height == 0 || info.width > 16384 || info.height > 16384)
    throw std::invalid_argument("engine::OffscreenTarget: size " + std::to_string(info.width) + "x" +
                                std::to_string(info.height) + " is outside 1..16384");
  return {info.width, info.height};
}

VkSampleCountFlagBits pick_samples(const Context& context, VkSampleCountFlagBits wanted) {
  return VkSampleCountFlagBits(std::min<int>(wanted, context.device_info().max_msaa_samples));
}

}  // namespace

OffscreenTarget::OffscreenTarget(const Context& context, const OffscreenTargetCreateInfo& info)
    : context_(context),
      extent_(checked_extent(info)),
      renderer_(context, {.colour_format = offscreen_format, .samples = pick_samples(context, info.max_samples)}) {
  colour_ = GpuImage(context, {.extent = extent_,
                               .format = offscreen_format,
                               .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
  const VkSampleCountFlagBits samples = renderer_.samples();
  attachments_ = make_pass_attachments(context, extent_, offscreen_format, samples);
  readback_ = Buffer(context, {.size = VkDeviceSize(extent_.width) * extent_.height * 4,
                               .usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               .host_visible = true});

  VkCommandPoolCreateInfo pi{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pi.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pi.queueFamilyIndex = context.queue_family();
  VK_CHECK(vkCreateCommandPool(context.device(), &pi, nullptr, &pool_));
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = pool_;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkFenceCreateInfo fi{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  if (vkAllocateCommandBuffers(context.device(), &ai, &cmd_) != VK_SUCCESS ||
      vkCreateFence(context.device(), &fi, nullptr, &fence_) != VK_SUCCESS) {
    vkDestroyCommandPool(context.device(), pool_, nullptr);
    throw std::runtime_error("engine::OffscreenTarget: cannot allocate a command buffer or fence");
  }
}

OffscreenTarget::~OffscreenTarget() {
  vkDestroyFence(context_.device(), fence_, nullptr);
  vkDestroyCommandPool(context_.device(), pool_, nullptr);
}

bool OffscreenTarget::render(const Scene& scene, const Camera& camera, const RenderOptions& options) {
  VK_CHECK(vkResetCommandBuffer(cmd_, 0));
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd_, &bi));

  // Previous contents are never needed (the pass clears), so every frame starts from UNDEFINED.
  // The source scope covers the last frame's readback copy of the colour image.
  const ImageTransition to_colour{.image = VK_NULL_HANDLE,
                                  .new_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                                  .src_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                                  .src_access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                                  .dst_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                  .dst_access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT};
  ImageTransition final_colour = to_colour;
  final_colour.image = colour_.handle();
  ImageTransition depth{.image = attachments_.depth.handle(),
                        .aspect = VK_IMAGE_ASPECT_DEPTH_BIT,
                        .new_layout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                        .src_stage = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                        .src_access = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                        .dst_stage = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                        .dst_access = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT};
  if (attachments_.multisample) {
    ImageTransition ms = to_colour;
    ms.image = attachments_.multisample.handle();
    transition_images(cmd_, {final_colour, ms, depth});
  } else {
    transition_images(cmd_, {final_colour, depth});
  }

  FrameAttachments attachments;
  attachments.extent = extent_;
  attachments.colour = attachments_.multisample ? attachments_.multisample.view() : colour_.view();
  attachments.resolve = attachments_.multisample ? colour_.view() : VK_NULL_HANDLE;
  attachments.depth = attachments_.depth.view();
  attachments.depth_image = attachments_.depth.handle();
  try {
    renderer_.record(cmd_, 0, attachments, scene, camera, options);
  } catch (...) {
    vkEndCommandBuffer(cmd_);  // not left recording: the next render() resets it
    throw;
  }

  transition_images(cmd_, {{.image = colour_.handle(),
                            .old_layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                            .new_layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                            .src_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                            .src_access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                            .dst_stage = VK_PIPELINE_STAGE_2_COPY_BIT,
                            .dst_access = VK_ACCESS_2_TRANSFER_READ_BIT}});
  VK_CHECK(vkEndCommandBuffer(cmd_));

  VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cbi.commandBuffer = cmd_;
  VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  si.commandBufferInfoCount = 1;
  si.pCommandBufferInfos = &cbi;
  VK_CHECK(vkQueueSubmit2(context_.queue(), 1, &si, fence_));
  VK_CHECK(vkWaitForFences(context_.device(), 1, &fence_, VK_TRUE, UINT64_MAX));
  VK_CHECK(vkResetFences(context_.device(), 1, &fence_));
  rendered_ = true;
  return true;
}

RgbaImage OffscreenTarget::read_pixels() {
  if (!rendered_) throw std::logic_error("engine::OffscreenTarget::read_pixels: call render() first");
  context_.immediate_submit(
      [&](VkCommandBuffer cmd) { record_readback(cmd, colour_.handle(), extent_, readback_.handle()); });
  RgbaImage image{extent_.width, extent_.height, {}};
  image.pixels.resize(std::size_t(extent_.width) * extent_.height * 4);
  std::memcpy(image.pixels.data(), readback_.mapped(), image.pixels.size());
  return image;
}

void OffscreenTarget::save_png(const std::filesystem::path& path) { write_png(path, read_pixels()); }

}  // namespace engine
