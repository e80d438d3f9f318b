#include "texture_images.hpp"

#include <utility>

namespace app {

imaging::RgbaImage embedded_texture_image(const tools::EmbeddedTexture& t) {
  if (t.compressed()) return imaging::decode_image(t.bytes);
  imaging::RgbaImage image{t.width, t.height, t.bytes};
  for (std::size_t i = 0; i + 3 < image.pixels.size(); i += 4) std::swap(image.pixels[i], image.pixels[i + 2]);
  return image;
}

tools::EmbeddedTexture encoded_texture(tools::EmbeddedTexture t) {
  if (t.compressed()) return t;
  t.bytes = imaging::encode_png(embedded_texture_image(t));
  t.format_hint = "png";
  t.width = t.height = 0;
  return t;
}

}  // namespace app
