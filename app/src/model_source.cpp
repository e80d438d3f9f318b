#include "model_source.hpp"

#include <cmath>

#include "composition.hpp"
#include "render_bridge.hpp"
#include "tools/mesh_io.hpp"

namespace app {

bool is_composition_file(const std::filesystem::path& path) { return path.extension() == ".archcollage"; }

std::vector<LoadedDrawable> load_drawables(const std::filesystem::path& path) {
  std::vector<LoadedDrawable> out;
  if (is_composition_file(path)) {
    const Composition doc = load_composition(path);
    for (const Instance& i : doc.instances())
      out.push_back({i.name, transformed(*doc.asset(i.component).mesh, i.transform)});
    if (out.empty()) throw CompositionError(path.string() + ": the composition has no instances to draw");
  } else {
    out.push_back({path.filename().string(), tools::import_mesh(path).mesh});
  }
  return out;
}

DrawableScene make_scene(const engine::Context& context, const std::vector<LoadedDrawable>& drawables, bool wireframe) {
  DrawableScene s;
  tools::Aabb box;
  for (const LoadedDrawable& d : drawables) {
    box.extend(d.mesh.bounding_box());
    s.meshes.push_back(std::make_unique<engine::GpuMesh>(context, to_mesh_data(d.mesh)));
    engine::DrawItem item;
    item.mesh = s.meshes.back().get();
    item.colour = glm::vec4(1.0f);
    item.wireframe = wireframe;
    s.scene.items.push_back(item);
  }
  // Grid lines every power of ten that gives about ten lines across the model.
  const double size = std::max(box.size().x, box.size().z);
  s.scene.grid.spacing = size > 0 ? static_cast<float>(std::pow(10.0, std::floor(std::log10(size / 2.0)))) : 1.0f;
  return s;
}

}  // namespace app
