#include "tools/oriented_box.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/optimal_bounding_box.h>
#include <glm/geometric.hpp>

namespace tools {
namespace {

// Exact predicates: the convex hull the box is fitted to is then a true
// hull even of nearly coplanar points (with plain doubles CGAL's own
// postcondition checks fail on such input in a debug build).
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

OrientedBox axis_aligned(std::span<const Vec3> points) {
  Aabb box;
  for (const Vec3& p : points) box.extend(p);
  OrientedBox out;
  out.center = box.center();
  out.half_extents = box.size() * 0.5;
  return out;
}

}  // namespace

double OrientedBox::diagonal() const { return 2.0 * glm::length(half_extents); }

std::array<Vec3, 8> OrientedBox::corners() const {
  std::array<Vec3, 8> c;
  for (int i = 0; i < 8; ++i) {
    Vec3 p = center;
    for (int a = 0; a < 3; ++a) p += axes[a] * (((i >> a) & 1) ? half_extents[a] : -half_extents[a]);
    c[i] = p;
  }
  return c;
}

OrientedBox oriented_bounding_box(std::span<const Vec3> points, std::uint32_t seed) {
  if (points.empty()) throw std::invalid_argument("oriented_bounding_box: no points");
  for (const Vec3& p : points)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw std::invalid_argument("oriented_bounding_box: a coordinate is not finite");
  const OrientedBox aabb = axis_aligned(points);
  if (points.size() < 4) return aabb;

  std::vector<Kernel::Point_3> pts;
  pts.reserve(points.size());
  for (const Vec3& p : points) pts.emplace_back(p.x, p.y, p.z);
  // A flat set has no volume to minimise (the hull is degenerate): the
  // axis-aligned box is returned rather than whatever the optimiser makes of it.
  const double scale = aabb.diagonal();
  {
    const Vec3 a = points[0];
    Vec3 normal(0.0);
    double best = 0.0;
    std::size_t far = 0;
    for (std::size_t i = 1; i < points.size(); ++i) {
      const double d = glm::length(points[i] - a);
      if (d > best) best = d, far = i;
    }
    const Vec3 u = points[far] - a;
    for (std::size_t i = 1; i < points.size(); ++i) {
      const Vec3 n = glm::cross(u, points[i] - a);
      if (glm::length(n) > glm::length(normal)) normal = n;
    }
    bool flat = !(glm::length(normal) > 1e-12 * scale * scale);
    if (!flat) {
      const Vec3 nn = glm::normalize(normal);
      flat = true;
      for (const Vec3& p : points)
        if (std::abs(glm::dot(p - a, nn)) > 1e-9 * scale) { flat = false; break; }
    }
    if (flat) return aabb;
  }

  Kernel::Aff_transformation_3 rotation;
  CGAL::oriented_bounding_box(pts, rotation, CGAL::parameters::random_seed(seed).use_convex_hull(true));
  // `rotation` takes the points into a frame where their axis-aligned box is
  // the optimal box; its rows are the box's axes.
  OrientedBox box;
  std::array<Vec3, 3> axes;
  for (int r = 0; r < 3; ++r) axes[r] = Vec3(rotation.m(r, 0), rotation.m(r, 1), rotation.m(r, 2));
  for (auto& a : axes) a = glm::normalize(a);
  if (glm::dot(glm::cross(axes[0], axes[1]), axes[2]) < 0.0) axes[2] = -axes[2];
  Vec3 lo(1e300), hi(-1e300);
  for (const Vec3& p : points)
    for (int a = 0; a < 3; ++a) {
      const double t = glm::dot(p, axes[a]);
      lo[a] = std::min(lo[a], t);
      hi[a] = std::max(hi[a], t);
    }
  box.axes = axes;
  box.half_extents = (hi - lo) * 0.5;
  const Vec3 mid = (hi + lo) * 0.5;
  box.center = axes[0] * mid[0] + axes[1] * mid[1] + axes[2] * mid[2];
  // The optimiser is a heuristic: never report a box worse than the axis-aligned one.
  const auto volume = [](const OrientedBox& b) { return b.half_extents.x * b.half_extents.y * b.half_extents.z; };
  if (volume(box) > volume(aabb)) return aabb;
  return box;
}

OrientedBox oriented_bounding_box(const PolygonMesh& mesh, std::uint32_t seed) {
  return oriented_bounding_box(std::span<const Vec3>(mesh.positions()), seed);
}

}  // namespace tools
