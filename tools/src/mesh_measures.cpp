#include "tools/mesh_measures.hpp"

#include <glm/geometric.hpp>

namespace tools {

double mesh_volume(const PolygonMesh& mesh, const Vec3& reference) {
  double six_volume = 0.0;
  for (PolygonMesh::Index f = 0; f < mesh.face_count(); ++f) {
    const auto verts = mesh.face(f);
    const Vec3 a = mesh.position(verts[0]) - reference;
    for (std::size_t i = 1; i + 1 < verts.size(); ++i) {
      const Vec3 b = mesh.position(verts[i]) - reference;
      const Vec3 c = mesh.position(verts[i + 1]) - reference;
      six_volume += glm::dot(a, glm::cross(b, c));
    }
  }
  return six_volume / 6.0;
}

double mesh_volume(const PolygonMesh& mesh) { return mesh_volume(mesh, mesh.bounding_box().center()); }

double mesh_area(const PolygonMesh& mesh) {
  double area = 0.0;
  for (PolygonMesh::Index f = 0; f < mesh.face_count(); ++f) area += mesh.face_area(f);
  return area;
}

}  // namespace tools
