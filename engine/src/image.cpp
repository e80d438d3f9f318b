#include "engine/image.hpp"

#include "engine/buffer.hpp"
#include "vk_check.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

namespace engine {

GpuImage::GpuImage(const Context& context, const ImageCreateInfo& info)
    : device_(context.device()),
      format_(info.format),
      extent_(info.extent),
      aspect_(info.aspect),
      mip_levels_(info.mip_levels) {
  if (info.extent.width == 0 || info.extent.height == 0)
    throw std::invalid_argument("engine::GpuImage: width and height must be positive");
  VkImageCreateInfo ci{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ci.imageType = VK_IMAGE_TYPE_2D;
  ci.format = info.format;
  ci.extent = {info.extent.width, info.extent.height, 1};
  ci.mipLevels = info.mip_levels;
  ci.arrayLayers = 1;
  ci.samples = info.samples;
  ci.tiling = VK_IMAGE_TILING_OPTIMAL;
  ci.usage = info.usage | (info.transient ? VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT : 0);
  ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ci.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VK_CHECK(vkCreateImage(device_, &ci, nullptr, &image_));
  try {
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device_, image_, &req);
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.allocationSize = req.size;
    const VkMemoryPropertyFlags lazy = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT | VK_MEMORY_PROPERTY_LAZILY_ALLOCATED_BIT;
    ai.memoryTypeIndex = info.transient && context.has_memory_type(req.memoryTypeBits, lazy)
                             ? context.find_memory_type(req.memoryTypeBits, lazy)
                             : context.find_memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    VK_CHECK(vkAllocateMemory(device_, &ai, nullptr, &memory_));
    VK_CHECK(vkBindImageMemory(device_, image_, memory_, 0));

    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = image_;
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.format = info.format;
    vi.subresourceRange = {info.aspect, 0, info.mip_levels, 0, 1};
    VK_CHECK(vkCreateImageView(device_, &vi, nullptr, &view_));
  } catch (...) {
    release();
    throw;
  }
}

GpuImage::~GpuImage() { release(); }

GpuImage::GpuImage(GpuImage&& other) noexcept { *this = std::move(other); }

GpuImage& GpuImage::operator=(GpuImage&& other) noexcept {
  if (this != &other) {
    release();
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    image_ = std::exchange(other.image_, VK_NULL_HANDLE);
    memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
    view_ = std::exchange(other.view_, VK_NULL_HANDLE);
    format_ = other.format_;
    extent_ = other.extent_;
    aspect_ = other.aspect_;
    mip_levels_ = other.mip_levels_;
  }
  return *this;
}

void GpuImage::release() {
  if (view_) vkDestroyImageView(device_, view_, nullptr);
  if (image_) vkDestroyImage(device_, image_, nullptr);
  if (memory_) vkFreeMemory(device_, memory_, nullptr);
  view_ = VK_NULL_HANDLE;
  image_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
}

void transition_images(VkCommandBuffer cmd, std::initializer_list<ImageTransition> transitions) {
  std::vector<VkImageMemoryBarrier2> barriers;
  barriers.reserve(transitions.size());
  for (const ImageTransition& t : transitions) {
    VkImageMemoryBarrier2& b = barriers.emplace_back(VkImageMemoryBarrier2{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2});
    b.srcStageMask = t.src_stage;
    b.srcAccessMask = t.src_access;
    b.dstStageMask = t.dst_stage;
    b.dstAccessMask = t.dst_access;
    b.oldLayout = t.old_layout;
    b.newLayout = t.new_layout;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = t.image;
    b.subresourceRange = {t.aspect, 0, VK_REMAINING_MIP_LEVELS, 0, 1};
  }
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = static_cast<uint32_t>(barriers.size());
  dep.pImageMemoryBarriers = barriers.data();
  vkCmdPipelineBarrier2(cmd, &dep);
}

namespace {

// The levels below the first, each half the last (box filter, rounding down;
// an odd last row or column folds into the one before), back to back after
// the image itself.
struct MipChain {
  std::vector<uint8_t> bytes;
  std::vector<VkExtent2D> extents;
  std::vector<std::size_t> offsets;
};
MipChain make_mip_chain(uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba) {
  MipChain chain;
  chain.bytes = rgba;
  chain.extents.push_back({width, height});
  chain.offsets.push_back(0);
  while (width > 1 || height > 1) {
    const uint32_t w = std::max(1u, width / 2), h = std::max(1u, height / 2);
    const std::size_t from = chain.offsets.back(), to = chain.bytes.size();
    chain.bytes.resize(to + std::size_t(w) * h * 4);
    for (uint32_t y = 0; y < h; ++y)
      for (uint32_t x = 0; x < w; ++x)
        for (int k = 0; k < 4; ++k) {
          unsigned sum = 0, n = 0;
          for (uint32_t sy = 2 * y; sy < std::min(height, 2 * y + (y + 1 == h ? 3 : 2)); ++sy)
            for (uint32_t sx = 2 * x; sx < std::min(width, 2 * x + (x + 1 == w ? 3 : 2)); ++sx, ++n)
              sum += chain.bytes[from + (std::size_t(sy) * width + sx) * 4 + k];
          chain.bytes[to + (std::size_t(y) * w + x) * 4 + k] = static_cast<uint8_t>((sum + n / 2) / n);
        }
    chain.extents.push_back({w, h});
    chain.offsets.push_back(to);
    width = w, height = h;
  }
  return chain;
}

}  // namespace

Texture::Texture(const Context& context, uint32_t width, uint32_t height, const std::vector<uint8_t>& rgba,
                 const TextureOptions& options)
    : device_(context.device()) {
  if (width == 0 || height == 0) throw std::invalid_argument("engine::Texture: width and height must be positive");
  if (rgba.size() != std::size_t(width) * height * 4)
    throw std::invalid_argument("engine::Texture: expected " + std::to_string(std::size_t(width) * height * 4) +
                                " bytes of RGBA8, got " + std::to_string(rgba.size()));
  // Without mipmaps the image is staged as it is, not copied into a chain first.
  const MipChain chain = options.mipmaps ? make_mip_chain(width, height, rgba) : MipChain{{}, {{width, height}}, {0}};
  const std::vector<uint8_t>& bytes = options.mipmaps ? chain.bytes : rgba;
  const auto levels = static_cast<uint32_t>(chain.extents.size());
  image_ = GpuImage(context, {.extent = {width, height},
                              .format = VK_FORMAT_R8G8B8A8_UNORM,
                              .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                              .mip_levels = levels});
  Buffer staging(context, {.size = bytes.size(), .usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT, .host_visible = true});
  std::memcpy(staging.mapped(), bytes.data(), bytes.size());
  std::vector<VkBufferImageCopy> regions(levels);
  for (uint32_t level = 0; level < levels; ++level) {
    regions[level].bufferOffset = chain.offsets[level];
    regions[level].imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
    regions[level].imageExtent = {chain.extents[level].width, chain.extents[level].height, 1};
  }
  context.immediate_submit([&](VkCommandBuffer cmd) {
    transition_images(cmd, {{.image = image_.handle(),
                             .new_layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                             .dst_stage = VK_PIPELINE_STAGE_2_COPY_BIT,
                             .dst_access = VK_ACCESS_2_TRANSFER_WRITE_BIT}});
    vkCmdCopyBufferToImage(cmd, staging.handle(), image_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, levels,
                           regions.data());
    transition_images(cmd, {{.image = image_.handle(),
                             .old_layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                             .new_layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                             .src_stage = VK_PIPELINE_STAGE_2_COPY_BIT,
                             .src_access = VK_ACCESS_2_TRANSFER_WRITE_BIT,
                             .dst_stage = VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                             .dst_access = VK_ACCESS_2_SHADER_SAMPLED_READ_BIT}});
  });
  VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  si.magFilter = VK_FILTER_LINEAR;
  si.minFilter = VK_FILTER_LINEAR;
  si.mipmapMode = options.mipmaps ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
  const VkSamplerAddressMode mode =
      options.repeat ? VK_SAMPLER_ADDRESS_MODE_REPEAT : VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  si.addressModeU = si.addressModeV = si.addressModeW = mode;
  si.maxLod = static_cast<float>(levels - 1);
  VK_CHECK(vkCreateSampler(device_, &si, nullptr, &sampler_));
}

Texture::~Texture() {
  if (sampler_) vkDestroySampler(device_, sampler_, nullptr);
}

PassAttachments make_pass_attachments(const Context& context, VkExtent2D extent, VkFormat colour_format,
                                      VkSampleCountFlagBits samples) {
  PassAttachments a;
  if (samples != VK_SAMPLE_COUNT_1_BIT)
    a.multisample = GpuImage(context, {.extent = extent,
                                       .format = colour_format,
                                       .usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                                       .samples = samples,
                                       .transient = true});
  // Single-sample depth is what the depth-darkening style reads (multisampled depth is
  // resolved into the renderer's own image instead), so it cannot be transient.
  VkFormatProperties props{};
  vkGetPhysicalDeviceFormatProperties(context.physical_device(), context.depth_format(), &props);
  const bool single = samples == VK_SAMPLE_COUNT_1_BIT && (props.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT);
  a.depth = GpuImage(context, {.extent = extent,
                               .format = context.depth_format(),
                               .usage = VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | (single ? VK_IMAGE_USAGE_SAMPLED_BIT : 0u),
                               .samples = samples,
                               .aspect = VK_IMAGE_ASPECT_DEPTH_BIT,
                               .transient = !single});
  return a;
}

void record_readback(VkCommandBuffer cmd, VkImage image, VkExtent2D extent, VkBuffer buffer) {
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {extent.width, extent.height, 1};
  vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer, 1, &region);
  VkMemoryBarrier2 to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  to_host.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
  to_host.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
  to_host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
  to_host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &to_host;
  vkCmdPipelineBarrier2(cmd, &dep);
}

}  // namespace engine
