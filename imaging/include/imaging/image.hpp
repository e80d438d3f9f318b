// RGBA8 images in memory and their file encodings (stb_image /
// stb_image_write): the one place images are encoded and decoded, used by
// the renderer (screenshots, textures), the document (a part's texture
// images) and the composer. It knows neither Vulkan nor meshes.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace imaging {

/// Tightly packed RGBA8 pixels, rows top to bottom.
struct RgbaImage {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> pixels;

  std::array<uint8_t, 4> at(uint32_t x, uint32_t y) const {
    const std::size_t i = (std::size_t(y) * width + x) * 4;
    return {pixels[i], pixels[i + 1], pixels[i + 2], pixels[i + 3]};
  }
};

/// Writes in place, not atomically: for tests and scratch images. What the
/// program saves goes through tools::write_file_atomically(encode_png(...)).
/// \throw std::runtime_error naming the file when it cannot be written.
void write_png(const std::filesystem::path& path, const RgbaImage& image);
/// The image as PNG file bytes, for writing elsewhere (a database, an atomic save).
/// \throw std::runtime_error when the image is empty or inconsistent.
std::vector<uint8_t> encode_png(const RgbaImage& image);
/// Decodes PNG/JPEG/... bytes held in memory. \throw std::runtime_error when they are not an image.
RgbaImage decode_image(const std::vector<uint8_t>& bytes);
/// Any format stb_image reads (PNG, JPEG, ...), converted to RGBA8.
/// \throw std::runtime_error naming the file when it is missing or not a readable image.
RgbaImage read_image(const std::filesystem::path& path);

}  // namespace imaging
