#include "tools/box_uvs.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tools {

void project_box_uvs(PolygonMesh& mesh, double repeat_size) {
  if (!(repeat_size > 0.0) || !std::isfinite(repeat_size))
    throw std::invalid_argument("texture repeat size must be positive and finite, got " + std::to_string(repeat_size));
  const Aabb box = mesh.bounding_box();
  const Vec3 origin = box.empty() ? Vec3(0.0) : box.min;
  const double scale = 1.0 / repeat_size;
  std::vector<Vec2> uvs(mesh.corner_count());
  for (PolygonMesh::Index f = 0; f < mesh.face_count(); ++f) {
    const Vec3 n = newell_vector(mesh, f);
    const Vec3 a(std::abs(n.x), std::abs(n.y), std::abs(n.z));
    const std::size_t first = mesh.first_corner(f);
    const auto verts = mesh.face(f);
    for (std::size_t i = 0; i < verts.size(); ++i) {
      const Vec3 p = (mesh.position(verts[i]) - origin) * scale;
      Vec2 uv;
      if (a.y >= a.x && a.y >= a.z)  // floors and roofs (and faces of no area)
        uv = {p.x, n.y > 0.0 ? -p.z : p.z};
      else if (a.x >= a.z)  // walls facing +-x: u runs right as seen from outside
        uv = {n.x > 0.0 ? -p.z : p.z, p.y};
      else
        uv = {n.z > 0.0 ? p.x : -p.x, p.y};
      uvs[first + i] = uv;
    }
  }
  mesh.set_corner_uvs(std::move(uvs));
}

}  // namespace tools
