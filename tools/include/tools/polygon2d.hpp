// Small facts about 2D polygons (closed loops of points), shared by the cut
// caps, snapping and the built-in buildings.
#pragma once

#include <cmath>
#include <span>

#include <glm/geometric.hpp>

#include "tools/polygon_mesh.hpp"

namespace tools {

/// Two unit axes spanning the plane of unit normal n, (u, v, n) right-handed:
/// where a planar face is seen as a 2D polygon. The same n always gives the
/// same frame.
struct PlaneFrame {
  Vec3 u, v;
  [[nodiscard]] Vec2 flat(const Vec3& p) const { return {glm::dot(p, u), glm::dot(p, v)}; }
};
[[nodiscard]] inline PlaneFrame plane_frame(const Vec3& n) {
  const Vec3 helper = std::abs(n.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 u = glm::normalize(glm::cross(helper, n));
  return {u, glm::cross(n, u)};
}

/// Shoelace area of the closed loop: positive when counter-clockwise.
[[nodiscard]] inline double signed_area(std::span<const Vec2> loop) {
  double a = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2& p = loop[i];
    const Vec2& q = loop[(i + 1) % loop.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

}  // namespace tools
