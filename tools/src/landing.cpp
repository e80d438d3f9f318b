#include "tools/landing.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "tools/edge_topology.hpp"
#include "tools/planar_regions.hpp"
#include "tools/polygon2d.hpp"
#include "tools/triangulate.hpp"

namespace tools {

namespace {

// How far the mesh reaches along unit d (its farthest vertex), and its depth that way.
std::pair<double, double> extent_along(const PolygonMesh& mesh, const Vec3& d) {
  double hi = -std::numeric_limits<double>::infinity(), lo = std::numeric_limits<double>::infinity();
  for (const Vec3& p : mesh.positions()) {
    hi = std::max(hi, glm::dot(p, d));
    lo = std::min(lo, glm::dot(p, d));
  }
  return {hi, hi - lo};
}

// The largest of the regions whose normal passes `looks_the_way` that lies
// at the mesh's extreme along its normal.
std::optional<PlanarRegionSet::View> largest_outermost_region(const PolygonMesh& mesh, const PlanarRegionSet& regions,
                                                              const std::function<bool(const Vec3&)>& looks_the_way,
                                                              const LandingOptions& options) {
  std::vector<std::size_t> facing;
  for (std::size_t r = 0; r < regions.size(); ++r)
    if (looks_the_way(regions[r].normal)) facing.push_back(r);
  std::sort(facing.begin(), facing.end(), [&](std::size_t a, std::size_t b) { return regions[a].area > regions[b].area; });
  for (std::size_t k = 0; k < facing.size() && k < options.faces_tried; ++k) {
    const auto region = regions[facing[k]];
    const auto [farthest, depth] = extent_along(mesh, region.normal);
    if (glm::dot(region.centroid, region.normal) >= farthest - options.depth_fraction * depth) return region;
  }
  return std::nullopt;
}

// The region's centroid if it lies on one of the region's triangles (seen
// along the normal), else the centroid of its triangle nearest it.
std::optional<Vec3> point_on_region(const PolygonMesh& mesh, const PlanarRegionSet::View& region) {
  const PlaneFrame frame = plane_frame(region.normal);
  auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  const Triangulation tris = triangulate(mesh);
  const Vec2 target = frame.flat(region.centroid);
  std::optional<Vec3> nearest;
  for (std::size_t t = 0; t < tris.triangles.size(); ++t) {
    if (!std::binary_search(region.faces.begin(), region.faces.end(), tris.triangle_face[t])) continue;
    const auto& [a, b, c] = tris.triangles[t];
    const Vec3 &pa = mesh.position(a), &pb = mesh.position(b), &pc = mesh.position(c);
    const Vec2 qa = frame.flat(pa), qb = frame.flat(pb), qc = frame.flat(pc);
    const double d1 = cross(qa, qb, target), d2 = cross(qb, qc, target), d3 = cross(qc, qa, target);
    if ((d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0)) return region.centroid;
    const Vec3 centre = (pa + pb + pc) / 3.0;
    if (!nearest || glm::distance(centre, region.centroid) < glm::distance(*nearest, region.centroid)) nearest = centre;
  }
  return nearest;
}

std::optional<Landing> landing_where(const PolygonMesh& mesh, const std::function<bool(const Vec3&)>& looks_the_way,
                                     const LandingOptions& options) {
  const PlanarRegionSet regions = find_planar_regions(mesh, build_edge_topology(mesh));
  const auto region = largest_outermost_region(mesh, regions, looks_the_way, options);
  if (!region) return std::nullopt;
  const auto point = point_on_region(mesh, *region);
  if (!point) return std::nullopt;
  return Landing{*point, region->normal};
}

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

}  // namespace

std::optional<Landing> find_landing(const PolygonMesh& mesh, const Vec3& direction, const LandingOptions& options) {
  const double len = glm::length(direction);
  if (!(len > 0.0) || !std::isfinite(len)) throw std::invalid_argument("landing: the direction must be non-zero and finite");
  const Vec3 d = direction / len;
  const double cos_max_tilt = std::cos(radians(options.max_tilt_degrees));
  return landing_where(mesh, [&](const Vec3& n) { return glm::dot(n, d) >= cos_max_tilt; }, options);
}

std::optional<Landing> find_side_landing(const PolygonMesh& mesh, const LandingOptions& options) {
  const double sin_max_tilt = std::sin(radians(options.max_tilt_degrees));
  return landing_where(mesh, [&](const Vec3& n) { return std::abs(n.y) <= sin_max_tilt; }, options);
}

}  // namespace tools
