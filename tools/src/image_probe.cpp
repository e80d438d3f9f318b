#include "tools/image_probe.hpp"

#include <climits>
#include <cstring>

// stb_image's own header parsers, private to this file (STB_IMAGE_STATIC),
// so they cannot clash with the decoder the renderer links.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_STDIO
#define STBI_FAILURE_USERMSG
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb/stb_image.h>
#pragma GCC diagnostic pop

namespace tools {

namespace {

bool starts_with(std::span<const std::uint8_t> b, const char* magic, std::size_t n) {
  return b.size() >= n && std::memcmp(b.data(), magic, n) == 0;
}

// The format by its signature; TGA has none, so it is what stb accepts last.
std::string format_of(std::span<const std::uint8_t> b) {
  if (starts_with(b, "\x89PNG\r\n\x1a\n", 8)) return "png";
  if (starts_with(b, "\xff\xd8\xff", 3)) return "jpg";
  if (starts_with(b, "BM", 2)) return "bmp";
  if (starts_with(b, "GIF8", 4)) return "gif";
  if (starts_with(b, "8BPS", 4)) return "psd";
  if (starts_with(b, "#?RADIANCE", 10) || starts_with(b, "#?RGBE", 6)) return "hdr";
  if (starts_with(b, "\x53\x80\xF6\x34", 4)) return "pic";
  if (b.size() >= 2 && b[0] == 'P' && (b[1] == '5' || b[1] == '6')) return "pnm";
  return "tga";
}

}  // namespace

ImageProbe probe_image(std::span<const std::uint8_t> bytes, const ImageLimits& limits) {
  if (bytes.empty()) throw ImageError("is empty, not an image");
  if (bytes.size() > limits.max_file_bytes)
    throw ImageError("is " + std::to_string(bytes.size()) + " bytes, more than the " +
                     std::to_string(limits.max_file_bytes) + " a texture may have");
  if (bytes.size() > std::size_t(INT_MAX)) throw ImageError("is too large to be read as an image");
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &channels) || w <= 0 || h <= 0)
    throw ImageError("is not an image the renderer reads (PNG, JPEG, BMP, TGA, GIF, PSD, HDR, PNM)");
  ImageProbe probe{format_of(bytes), std::uint32_t(w), std::uint32_t(h)};
  if (probe.width > limits.max_side || probe.height > limits.max_side ||
      std::uint64_t(probe.width) * probe.height > limits.max_pixels)
    throw ImageError("is " + std::to_string(w) + " x " + std::to_string(h) + " pixels, more than a texture may have (" +
                     std::to_string(limits.max_side) + " a side, " + std::to_string(limits.max_pixels >> 20) +
                     " Mpx in all)");
  return probe;
}

}  // namespace tools
