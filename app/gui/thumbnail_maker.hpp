// Component thumbnails, drawn offscreen as `render` draws a model.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/engine.hpp"
#include "tools/mesh_io.hpp"
#include "tools/polygon_mesh.hpp"

namespace app {

/// Renders component thumbnails offscreen (one context and target, reused).
class ThumbnailMaker {
 public:
  explicit ThumbnailMaker(engine::Context& context, std::uint32_t width = 160, std::uint32_t height = 120);
  /// The textures embedded in the model the next meshes come from, which
  /// their materials name "*N" (file textures need nothing).
  void set_embedded_textures(std::vector<tools::EmbeddedTexture> textures) { embedded_ = std::move(textures); }
  /// The mesh from the iso view, framed, as PNG bytes.
  [[nodiscard]] std::vector<std::uint8_t> operator()(const tools::PolygonMesh& mesh);

 private:
  engine::Context& context_;
  engine::OffscreenTarget target_;
  std::vector<tools::EmbeddedTexture> embedded_;
};

}  // namespace app
