// What render and view accept: a model file (any format Assimp reads) or a
// composition file, loaded into meshes ready to draw.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "content/paint_textures.hpp"
#include "engine/engine.hpp"
#include "texture_images.hpp"
#include "tools/mesh_io.hpp"
#include "tools/polygon_mesh.hpp"

namespace app {

struct LoadedDrawable {
  std::string name;
  tools::PolygonMesh mesh;                      ///< in world space
  std::vector<tools::EmbeddedTexture> textures;  ///< what materials' "*N" texture paths name
  /// Texture-mode paint: `mesh` is then painted with it (painted_mesh) and drawn with its image.
  const content::PaintTexture* paint = nullptr;
};

/// Loads a model as one drawable, or a composition as one drawable per
/// instance; what it had to leave out (paints this version lacks) goes to `notes`.
/// \throw the importer's or the composition loader's error naming the file.
[[nodiscard]] std::vector<LoadedDrawable> load_drawables(const std::filesystem::path& path,
                                                         std::vector<std::string>* notes = nullptr);

/// RGBA8 pixels of a material's texture, an embedded one ("*N", from
/// `embedded`); a file name is refused (only the importer reads files).
/// \throw std::runtime_error naming the texture when it cannot be read.
[[nodiscard]] engine::RgbaImage load_material_texture(const std::string& path,
                                                      const std::vector<tools::EmbeddedTexture>& embedded);

/// What a material's texture is cached under, so that one image is uploaded
/// once however many parts name it: an embedded one ("*N") by its content
/// (hashing costs about a millisecond a megabyte), a file by its path.
[[nodiscard]] std::string texture_key(const std::string& path, const std::vector<tools::EmbeddedTexture>& embedded);

/// GPU meshes for the drawables plus the scene that draws them, with a ground
/// grid sized to the model. The meshes must outlive the scene. Each drawable's
/// items share its index as DrawItem::element (one element per instance).
struct DrawableScene {
  std::vector<std::unique_ptr<engine::GpuMesh>> meshes;
  std::vector<std::unique_ptr<engine::Texture>> textures;
  std::vector<std::string> missing_textures;  ///< named by materials but not loadable (drawn in their colour)
  engine::Scene scene;
};
[[nodiscard]] DrawableScene make_scene(const engine::Context& context, const std::vector<LoadedDrawable>& drawables,
                                       bool wireframe);

}  // namespace app
