#include "tools/closest_point.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "tools/triangulate.hpp"

namespace tools {

Vec3 closest_point_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = glm::dot(ab, ab);
  if (!(length2 > 0.0)) return a;
  return a + ab * std::clamp(glm::dot(p - a, ab) / length2, 0.0, 1.0);
}

namespace {

Vec3 closest_point_on_edges(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  Vec3 best = closest_point_on_segment(p, a, b);
  for (const Vec3& q : {closest_point_on_segment(p, b, c), closest_point_on_segment(p, c, a)})
    if (glm::distance(p, q) < glm::distance(p, best)) best = q;
  return best;
}

}  // namespace

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const Vec3 n = glm::cross(ab, ac);
  if (!(glm::dot(n, n) > 0.0)) return closest_point_on_edges(p, a, b, c);
  // Vertex regions, then edge regions (projection onto the edge), else the face.
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  const Vec3 q = a + ab * (vb * denom) + ac * (vc * denom);
  // A sliver whose area rounds away: its edges answer.
  return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) ? q : closest_point_on_edges(p, a, b, c);
}

FaceAtPoint face_at_point(const PolygonMesh& mesh, const Vec3& point) {
  if (mesh.face_count() == 0) throw std::invalid_argument("the mesh has no faces to pick");
  const Triangulation tri = triangulate(mesh);
  FaceAtPoint best{0, std::numeric_limits<double>::infinity()};
  for (std::size_t t = 0; t < tri.triangles.size(); ++t) {
    const auto& v = tri.triangles[t];
    const Vec3 q = closest_point_on_triangle(point, mesh.position(v[0]), mesh.position(v[1]), mesh.position(v[2]));
    const double d = glm::length(q - point);
    if (d < best.distance) best = {tri.triangle_face[t], d};
  }
  return best;
}

}  // namespace tools
