#include "model_source.hpp"

#include <cmath>
#include <map>

#include "component_source.hpp"
#include "composition.hpp"
#include "composition_geometry.hpp"
#include "paints.hpp"
#include "render_bridge.hpp"
#include "tools/atomic_file.hpp"
#include "tools/mesh_blob.hpp"
#include "tools/mesh_io.hpp"

namespace app {

std::vector<LoadedDrawable> load_drawables(const std::filesystem::path& path, std::vector<std::string>* notes) {
  std::vector<LoadedDrawable> out;
  if (is_composition_file(path)) {
    const Composition doc = load_composition(path);
    if (notes)
      for (std::string& n : unknown_paint_notes(doc)) notes->push_back(std::move(n));
    for (const Instance& i : doc.instances()) {
      const Paint* paint = find_paint(i.texture);
      tools::PolygonMesh mesh = paint ? instance_painted_world_mesh(doc, i.id, *paint) : instance_world_mesh(doc, i.id);
      out.push_back({i.name, std::move(mesh), doc.asset(i.component).textures, paint});
    }
    if (out.empty()) throw CompositionError(path.string() + ": the composition has no instances to draw");
  } else {
    tools::ImportedModel model = import_model_file(path);
    if (notes) {
      for (const std::string& m : model.report.missing_textures) notes->push_back("texture not shown (file missing, drawn in its colour): " + m);
      for (const std::string& m : model.report.refused_files) notes->push_back("not read (drawn in its colour): " + m);
    }
    out.push_back({path.filename().string(), std::move(model.mesh), std::move(model.textures)});
  }
  return out;
}

engine::RgbaImage load_material_texture(const std::string& path, const std::vector<tools::EmbeddedTexture>& embedded) {
  if (const auto n = tools::embedded_texture_index(path)) {
    if (*n >= embedded.size()) throw std::runtime_error("texture " + path + " is not among the model's textures");
    return embedded_texture_image(embedded[*n]);
  }
  // Only the importer reads image files (confined to the model's folder);
  // a path here came from a document or an old library, and is not read.
  throw std::runtime_error("texture " + path + " is a file name, not an image the model or document carries; not read");
}

std::string texture_key(const std::string& path, const std::vector<tools::EmbeddedTexture>& embedded) {
  const auto n = tools::embedded_texture_index(path);
  return n && *n < embedded.size() ? "image " + tools::content_hash(embedded[*n].bytes) : path;
}

DrawableScene make_scene(const engine::Context& context, const std::vector<LoadedDrawable>& drawables, bool wireframe) {
  DrawableScene s;
  tools::Aabb box;
  std::map<const content::PaintTexture*, const engine::Texture*> paint_textures;  // one upload per paint
  std::map<std::string, const engine::Texture*> loaded;  // one upload per image (texture_key)
  for (const LoadedDrawable& d : drawables) {
    const auto element = std::uint32_t(&d - drawables.data());  // one element per instance (collage styles)
    box.extend(d.mesh.bounding_box());
    const engine::Texture* paint_texture = nullptr;
    if (d.paint) {
      const engine::Texture*& shared = paint_textures[d.paint];
      if (!shared) {
        const content::PaintImage& image = paint_image(*d.paint);
        s.textures.push_back(std::make_unique<engine::Texture>(context, image.width, image.height, image.rgba,
                                                               engine::TextureOptions{.mipmaps = true}));
        shared = s.textures.back().get();
      }
      paint_texture = shared;
    }
    for (MaterialBatch& batch : to_material_batches(d.mesh)) {
      engine::DrawItem item;
      const std::string& texture_path = d.mesh.materials()[batch.material].texture_path;
      if (paint_texture) {
        item.texture = paint_texture;
      } else if (!texture_path.empty() && d.mesh.has_uvs()) {
        const std::string key = texture_key(texture_path, d.textures);
        auto it = loaded.find(key);
        if (it == loaded.end()) {
          const engine::Texture* texture = nullptr;
          try {
            const engine::RgbaImage image = load_material_texture(texture_path, d.textures);
            s.textures.push_back(std::make_unique<engine::Texture>(context, image.width, image.height, image.pixels));
            texture = s.textures.back().get();
          } catch (const std::exception& e) {
            s.missing_textures.push_back(d.name + ": " + e.what());
          }
          it = loaded.emplace(key, texture).first;
        }
        item.texture = it->second;
      }
      s.meshes.push_back(std::make_unique<engine::GpuMesh>(context, batch.data));
      item.mesh = s.meshes.back().get();
      item.colour = glm::vec4(1.0f);
      item.wireframe = wireframe;
      item.element = element;
      s.scene.items.push_back(item);
    }
  }
  // Grid lines every power of ten that gives about ten lines across the model.
  const double size = std::max(box.size().x, box.size().z);
  s.scene.grid.spacing = size > 0 ? static_cast<float>(std::pow(10.0, std::floor(std::log10(size / 2.0)))) : 1.0f;
  return s;
}

}  // namespace app
