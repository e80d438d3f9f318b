#include "paints.hpp"

#include <algorithm>
#include <map>
#include <mutex>

#include "tools/box_uvs.hpp"

namespace app {

const std::vector<Paint>& paints() { return content::paint_textures(); }

const Paint* find_paint(const std::string& name) { return content::find_paint_texture(name); }

std::optional<glm::vec4> paint_colour(const std::string& name) {
  const Paint* p = find_paint(name);
  if (!p) return std::nullopt;
  return p->colour;
}

const content::PaintImage& paint_image(const Paint& paint) {
  static std::mutex mutex;
  static std::map<std::string, content::PaintImage> images;
  const std::lock_guard lock(mutex);
  auto it = images.find(paint.name);
  if (it == images.end()) it = images.emplace(paint.name, content::make_paint_image(paint.name)).first;
  return it->second;
}

tools::PolygonMesh painted_mesh(const tools::PolygonMesh& mesh, const Paint& paint, const std::string& texture_path) {
  tools::PolygonMesh out = mesh;
  tools::Material material;
  material.name = "paint " + paint.name;
  material.base_color = glm::vec4(1.0f);  // the texture carries the colour
  material.texture_path = texture_path;
  out.materials() = {material};
  for (tools::PolygonMesh::Index f = 0; f < out.face_count(); ++f) out.set_face_material(f, 0);
  const tools::Vec3 size = mesh.bounding_box().size();
  const double extent = std::max({size.x, size.y, size.z});
  double repeat = paint.repeat_size;
  if (extent > 0.0) repeat = std::clamp(repeat, extent / 64.0, extent);
  tools::project_box_uvs(out, repeat);
  return out;
}

}  // namespace app
