// A model's texture images as pixels and as files: the step between
// tools::EmbeddedTexture (what a model or document carries) and imaging.
#pragma once

#include "imaging/image.hpp"
#include "tools/mesh_io.hpp"

namespace app {

/// RGBA8 pixels of a texture embedded in a model file (decoded, or raw BGRA
/// texels reordered). \throw std::runtime_error when it cannot be decoded.
[[nodiscard]] imaging::RgbaImage embedded_texture_image(const tools::EmbeddedTexture& texture);

/// The texture as an image file: compressed ones as they are, raw texels
/// encoded as PNG. \throw std::runtime_error when it cannot be decoded.
[[nodiscard]] tools::EmbeddedTexture encoded_texture(tools::EmbeddedTexture texture);

}  // namespace app
