// What an image file claims to be, read from its header alone.
//
// Texture files come from models anyone can make: before a byte of one is
// kept, copied or uploaded it must be an image of a format the renderer
// decodes, of a size it can hold. Reading the header is enough to refuse a
// file that is not an image, or one whose pixels would take gigabytes, and
// costs nothing next to decoding it.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

namespace tools {

struct ImageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Limits on the textures a model may bring.
struct ImageLimits {
  std::uint64_t max_file_bytes = 64ull << 20;  ///< 64 MiB of encoded image
  std::uint32_t max_side = 16384;             ///< Vulkan's guaranteed image size on lavapipe and most GPUs
  std::uint64_t max_pixels = 64ull << 20;      ///< 64 Mpx: 256 MiB once decoded to RGBA
};

struct ImageProbe {
  std::string format;  ///< "png", "jpg", "bmp", "tga", "gif", "psd", "hdr", "pic" or "pnm"
  std::uint32_t width = 0;
  std::uint32_t height = 0;
};

/// The format and size of an encoded image.
/// \throw ImageError when the bytes are no image the renderer decodes (stb_image's
/// formats), or the image is over `limits`.
[[nodiscard]] ImageProbe probe_image(std::span<const std::uint8_t> bytes, const ImageLimits& limits = {});

}  // namespace tools
