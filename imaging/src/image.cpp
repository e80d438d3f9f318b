#include "imaging/image.hpp"

#include <stdexcept>

// The one translation unit that holds the stb implementations.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STBI_FAILURE_USERMSG
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

namespace imaging {
namespace {

// One row filter at zlib level 2 instead of stb's default (all five filters at level 8):
// about the same size on rendered images, in a fraction of the time (docs/performance.md).
void use_fast_png_settings() {
  stbi_write_png_compression_level = 2;
  stbi_write_force_png_filter = 1;
}

}  // namespace

void write_png(const std::filesystem::path& path, const RgbaImage& image) {
  if (image.width == 0 || image.height == 0 || image.pixels.size() != std::size_t(image.width) * image.height * 4)
    throw std::runtime_error("cannot write " + path.string() + ": image is empty or its pixel buffer has the wrong size");
  use_fast_png_settings();
  if (!stbi_write_png(path.string().c_str(), int(image.width), int(image.height), 4, image.pixels.data(),
                      int(image.width * 4)))
    throw std::runtime_error("cannot write PNG file " + path.string() + " (folder missing or not writable?)");
}

std::vector<uint8_t> encode_png(const RgbaImage& image) {
  if (image.width == 0 || image.height == 0 || image.pixels.size() != std::size_t(image.width) * image.height * 4)
    throw std::runtime_error("cannot encode PNG: image is empty or its pixel buffer has the wrong size");
  use_fast_png_settings();
  std::vector<uint8_t> out;
  const auto append = [](void* context, void* data, int size) {
    auto* bytes = static_cast<std::vector<uint8_t>*>(context);
    bytes->insert(bytes->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
  };
  if (!stbi_write_png_to_func(append, &out, int(image.width), int(image.height), 4, image.pixels.data(),
                              int(image.width * 4)))
    throw std::runtime_error("cannot encode PNG (out of memory?)");
  return out;
}

RgbaImage decode_image(const std::vector<uint8_t>& bytes) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* data = stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels, 4);
  if (!data) throw std::runtime_error(std::string("cannot decode image: ") + stbi_failure_reason());
  RgbaImage image{uint32_t(w), uint32_t(h), std::vector<uint8_t>(data, data + std::size_t(w) * h * 4)};
  stbi_image_free(data);
  return image;
}

RgbaImage read_image(const std::filesystem::path& path) {
  int w = 0, h = 0, channels = 0;
  stbi_uc* data = stbi_load(path.string().c_str(), &w, &h, &channels, 4);
  if (!data) throw std::runtime_error("cannot read image " + path.string() + ": " + stbi_failure_reason());
  RgbaImage image{uint32_t(w), uint32_t(h), std::vector<uint8_t>(data, data + std::size_t(w) * h * 4)};
  stbi_image_free(data);
  return image;
}

}  // namespace imaging
