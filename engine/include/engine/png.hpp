// The renderer's images are imaging's (imaging/image.hpp): these names keep
// engine code and its users reading engine::RgbaImage.
#pragma once

#include "imaging/image.hpp"

namespace engine {

using imaging::decode_image;
using imaging::encode_png;
using imaging::read_image;
using imaging::RgbaImage;
using imaging::write_png;

}  // namespace engine
