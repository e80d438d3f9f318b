#include "tools/plane_outline.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include <glm/geometric.hpp>

namespace tools {

namespace {

// How far a box reaches from its centre along the unit direction d.
double reach(const Vec3& half_size, const Vec3& d) {
  return std::abs(d.x) * half_size.x + std::abs(d.y) * half_size.y + std::abs(d.z) * half_size.z;
}

// A closed box of square section 2t x 2t from a to b (t past each end),
// its section's sides along `across` and across both.
void add_bar(PolygonMesh& mesh, const Vec3& a, const Vec3& b, const Vec3& across, double t) {
  const Vec3 d = glm::normalize(b - a);
  const Vec3 u = glm::normalize(across) * t, w = glm::normalize(glm::cross(d, across)) * t;
  const auto base = static_cast<PolygonMesh::Index>(mesh.vertex_count());
  for (const Vec3& end : {a - d * t, b + d * t})
    for (const Vec3& corner : {-u - w, u - w, u + w, -u + w}) mesh.add_vertex(end + corner);
  const Vec3 centre = 0.5 * (a + b);
  // Each side turned to face away from the bar's centre.
  auto quad = [&](std::array<PolygonMesh::Index, 4> q) {
    for (auto& i : q) i += base;
    const Vec3 n = glm::cross(mesh.position(q[1]) - mesh.position(q[0]), mesh.position(q[2]) - mesh.position(q[0]));
    if (glm::dot(n, mesh.position(q[0]) - centre) < 0) std::swap(q[1], q[3]);
    mesh.add_face(q);
  };
  quad({0, 1, 2, 3});
  quad({4, 5, 6, 7});
  for (PolygonMesh::Index k = 0; k < 4; ++k) quad({k, (k + 1) % 4, 4 + (k + 1) % 4, 4 + k});
}

}  // namespace

std::array<Vec3, 4> plane_outline(const CutPlane& plane, const Aabb& box, double margin) {
  if (box.empty()) throw std::invalid_argument("plane outline: the model's bounding box is empty");
  if (!(margin > 0.0) || !std::isfinite(margin)) throw std::invalid_argument("plane outline: margin must be positive");
  const PlaneAxes axes = plane_axes(plane);
  Vec3 centre = axes.origin;
  double half_width = 0.0, half_height = 0.0;
  if (plane.rectangle) {
    half_width = plane.rectangle->half_width;
    half_height = plane.rectangle->half_height;
  } else {
    const Vec3 half_size = 0.5 * margin * box.size();
    half_width = reach(half_size, axes.right);
    half_height = reach(half_size, axes.up);
    const Vec3 to_centre = box.center() - axes.origin;
    centre += to_centre - glm::dot(to_centre, axes.normal) * axes.normal;
  }
  const Vec3 r = axes.right * half_width, u = axes.up * half_height;
  return {centre - r - u, centre + r - u, centre + r + u, centre - r + u};
}

PolygonMesh plane_outline_mesh(const CutPlane& plane, const Aabb& box, double thickness, const Material& material,
                               double margin) {
  if (!(thickness > 0.0) || !std::isfinite(thickness))
    throw std::invalid_argument("plane outline: thickness must be positive and finite");
  const std::array<Vec3, 4> corner = plane_outline(plane, box, margin);
  const Vec3 normal = glm::normalize(plane.normal);
  PolygonMesh mesh(std::vector<Material>{material});
  for (int k = 0; k < 4; ++k) add_bar(mesh, corner[k], corner[(k + 1) % 4], normal, thickness);
  return mesh;
}

}  // namespace tools
