// Image layout transitions: every barrier asked for is recorded.
#include "engine_test_support.hpp"

#include <engine/buffer.hpp>
#include <engine/image.hpp>

#include <cstring>
#include <vector>

using namespace engine;

namespace {

class ImageTransitions : public enginetest::EngineTest {};

// Twelve images move UNDEFINED -> TRANSFER_DST -> TRANSFER_SRC in two calls
// of twelve transitions each, are cleared to twelve colours in between and
// read back. A transition left out leaves its image in the wrong layout for
// the clear or the copy: the validation layer reports it (which fails the
// fixture) and the read-back colour is not assured.
TEST_F(ImageTransitions, MoreThanEightImagesInOneCallAllChangeLayout) {
  constexpr int kImages = 12;
  const VkExtent2D extent{4, 4};
  std::vector<GpuImage> images;
  std::vector<Buffer> readbacks;
  for (int i = 0; i < kImages; ++i) {
    images.emplace_back(context(), ImageCreateInfo{.extent = extent,
                                                   .usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                                            VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    readbacks.emplace_back(context(), BufferCreateInfo{.size = 4ull * extent.width * extent.height,
                                                       .usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                                       .host_visible = true});
  }
  auto all = [&](VkImageLayout from, VkImageLayout to, VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                 VkAccessFlags2 dst_access) {
    std::vector<ImageTransition> t;
    for (const GpuImage& image : images)
      t.push_back({.image = image.handle(), .old_layout = from, .new_layout = to, .src_stage = src_stage,
                   .src_access = src_access, .dst_stage = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                   .dst_access = dst_access});
    return t;
  };
  const auto to_dst = all(VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE,
                          VK_ACCESS_2_NONE, VK_ACCESS_2_TRANSFER_WRITE_BIT);
  const auto to_src = all(VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                          VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                          VK_ACCESS_2_TRANSFER_READ_BIT);
  static_assert(kImages == 12, "the initializer lists below name twelve transitions");
  context().immediate_submit([&](VkCommandBuffer cmd) {
    const auto& d = to_dst;
    transition_images(cmd, {d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7], d[8], d[9], d[10], d[11]});
    for (int i = 0; i < kImages; ++i) {
      const VkClearColorValue colour{{float(i) / 11.0f, 1.0f - float(i) / 11.0f, 0.5f, 1.0f}};
      const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
      vkCmdClearColorImage(cmd, images[i].handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &colour, 1, &range);
    }
    const auto& s = to_src;
    transition_images(cmd, {s[0], s[1], s[2], s[3], s[4], s[5], s[6], s[7], s[8], s[9], s[10], s[11]});
    for (int i = 0; i < kImages; ++i) record_readback(cmd, images[i].handle(), extent, readbacks[i].handle());
  });
  for (int i = 0; i < kImages; ++i) {
    std::uint8_t pixel[4];
    std::memcpy(pixel, static_cast<const std::uint8_t*>(readbacks[i].mapped()) + 4 * 5, 4);  // pixel (1, 1)
    EXPECT_NEAR(pixel[0], 255.0 * i / 11.0, 1.5) << "image " << i;
    EXPECT_NEAR(pixel[1], 255.0 * (11 - i) / 11.0, 1.5) << "image " << i;
    EXPECT_NEAR(pixel[2], 127.5, 1.0) << "image " << i;
  }
}

}  // namespace
