#include "gui_geometry.hpp"

#include "composition_geometry.hpp"
#include "model_source.hpp"
#include "render_bridge.hpp"

namespace app {

InstanceGeometry::Meshes& InstanceGeometry::get(InstanceId id, const Paint* paint) {
  const Instance& inst = doc_.instance(id);
  const std::string colour_key = paint ? paint->name : std::string();
  auto& slot = meshes_[id];
  if (!slot) slot = std::make_unique<Meshes>();
  Meshes& g = *slot;
  if (!g.local || g.component != inst.component || g.deformations_version != inst.deformations.version()) {
    rebuild_local(g, inst);
    g.gpu_stale = true;
  }
  if (g.gpu_stale || g.colour_key != colour_key) upload(g, inst, paint);
  return g;
}

void InstanceGeometry::rebuild_local(Meshes& g, const Instance& inst) {
  retire(g);
  g.error.clear();
  try {
    g.local = std::make_unique<tools::PolygonMesh>(instance_local_mesh(doc_, inst.id));
  } catch (const std::exception& e) {
    g.error = inst.name + ": " + e.what();
    g.local = std::make_unique<tools::PolygonMesh>(doc_.mesh_of(inst.id));
  }
  try {
    g.snap = tools::make_snap_component(*g.local, inst.transform);
  } catch (const std::exception& e) {
    g.snap = {};
    if (g.error.empty()) g.error = inst.name + ": " + e.what();
  }
  g.component = inst.component;
  g.deformations_version = inst.deformations.version();
}

void InstanceGeometry::upload(Meshes& g, const Instance& inst, const Paint* paint) {
  retire(g);
  if (g.local->face_count() > 0) {
    if (paint) {
      g.gpu.push_back(std::make_unique<engine::GpuMesh>(gpu_, to_mesh_data(painted_mesh(*g.local, *paint))));
      g.gpu_texture.push_back(&paint_texture(*paint));
    } else {
      // Source colours: each material as the model had it, with its texture.
      const ComponentAsset& asset = doc_.asset(inst.component);
      for (const MaterialBatch& b : to_material_batches(*g.local)) {
        g.gpu.push_back(std::make_unique<engine::GpuMesh>(gpu_, b.data));
        const std::string& path = g.local->materials()[b.material].texture_path;
        g.gpu_texture.push_back(g.local->has_uvs() && !path.empty() ? source_texture(asset, path) : nullptr);
      }
    }
  }
  g.colour_key = paint ? paint->name : std::string();
  g.gpu_stale = false;
}

const InstanceGeometry::Meshes* InstanceGeometry::built(InstanceId id) const {
  const auto it = meshes_.find(id);
  return it == meshes_.end() ? nullptr : it->second.get();
}

tools::Aabb InstanceGeometry::world_box(InstanceId id, const Paint* paint) {
  const tools::Aabb local = get(id, paint).local->bounding_box();
  const tools::Transform& t = doc_.instance(id).transform;
  tools::Aabb box;
  if (local.empty()) return box;
  for (int c = 0; c < 8; ++c)
    box.extend(t.apply_point({c & 1 ? local.max.x : local.min.x, c & 2 ? local.max.y : local.min.y,
                              c & 4 ? local.max.z : local.min.z}));
  return box;
}

void InstanceGeometry::retire(Meshes& g) {
  for (auto& mesh : g.gpu) retire_(std::move(mesh));
  g.gpu_texture.clear();
  g.gpu.clear();
}

void InstanceGeometry::drop_stale() {
  bool stale = false;
  for (const auto& [id, g] : meshes_)
    if (!doc_.find(id)) stale = true;
  if (!stale) return;
  for (auto& [id, g] : meshes_)
    if (!doc_.find(id)) retire(*g);
  std::erase_if(meshes_, [&](const auto& entry) { return !doc_.find(entry.first); });
}

void InstanceGeometry::clear() {
  for (auto& [id, g] : meshes_) retire(*g);
  meshes_.clear();
}

std::optional<std::pair<InstanceId, tools::RayHit>> InstanceGeometry::pick(
    const tools::Vec3& origin, const tools::Vec3& direction, const std::function<const Paint*(const Instance&)>& paint_of) {
  std::optional<std::pair<InstanceId, tools::RayHit>> best;
  for (const Instance& inst : doc_.instances()) {
    Meshes& g = get(inst.id, paint_of(inst));
    if (g.snap.bvh.empty()) continue;
    // Cast in the component's frame; t stays comparable since the direction is not renormalised.
    const tools::Vec3 o = inst.transform.apply_inverse_point(origin);
    const tools::Vec3 d = inst.transform.apply_inverse_vector(direction);
    if (auto hit = g.snap.bvh.cast(o, d))
      if (!best || hit->t < best->second.t) best = std::make_pair(inst.id, *hit);
  }
  return best;
}

// A file, or ("*N") one of the textures the component carries (from its
// source model, kept in the library and in the composition file); the parts
// of one model share one GPU texture (texture_key).
const engine::Texture* InstanceGeometry::source_texture(const ComponentAsset& asset, const std::string& path) {
  const std::string key = texture_key(path, asset.textures);
  auto it = source_textures_.find(key);
  if (it == source_textures_.end()) {
    std::unique_ptr<engine::Texture> texture;
    try {
      const engine::RgbaImage image = load_material_texture(path, asset.textures);
      texture = std::make_unique<engine::Texture>(gpu_, image.width, image.height, image.pixels);
    } catch (const std::exception& e) {
      report_("texture not shown: " + std::string(e.what()), true);  // the part keeps its material's colour
    }
    it = source_textures_.emplace(key, std::move(texture)).first;
  }
  return it->second.get();
}

const engine::Texture& InstanceGeometry::paint_texture(const Paint& paint) {
  std::unique_ptr<engine::Texture>& texture = paint_textures_[paint.name];
  if (!texture) {
    const content::PaintImage& image = paint_image(paint);
    texture = std::make_unique<engine::Texture>(gpu_, image.width, image.height, image.rgba,
                                                engine::TextureOptions{.mipmaps = true});
  }
  return *texture;
}

}  // namespace app
