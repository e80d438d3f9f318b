#include "face_at_point.hpp"

#include <limits>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "tools/triangulate.hpp"

namespace app {

namespace {

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
tools::Vec3 closest_on_triangle(const tools::Vec3& p, const tools::Vec3& a, const tools::Vec3& b, const tools::Vec3& c) {
  const tools::Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const tools::Vec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const tools::Vec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

}  // namespace

FaceAtPoint face_at_point(const tools::PolygonMesh& mesh, const tools::Vec3& point) {
  if (mesh.face_count() == 0) throw std::invalid_argument("the mesh has no faces to pick");
  const tools::Triangulation tri = tools::triangulate(mesh);
  FaceAtPoint best{0, std::numeric_limits<double>::infinity()};
  for (std::size_t t = 0; t < tri.triangles.size(); ++t) {
    const auto& v = tri.triangles[t];
    const tools::Vec3 q = closest_on_triangle(point, mesh.position(v[0]), mesh.position(v[1]), mesh.position(v[2]));
    const double d = glm::length(q - point);
    if (d < best.distance) best = {tri.triangle_face[t], d};
  }
  return best;
}

}  // namespace app
