#include "tools/attachable_face.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

namespace tools {

namespace {

// Whether b lies on the straight continuation a -> b -> c (a vertex a grid
// subdivision left on a straight boundary edge).
bool is_straight(const Vec3& a, const Vec3& b, const Vec3& c, double min_length) {
  const Vec3 ab = b - a, bc = c - b;
  const double lab = glm::length(ab), lbc = glm::length(bc);
  if (lab <= min_length || lbc <= min_length) return true;  // a repeated vertex
  return glm::dot(ab, bc) > 0.0 && glm::length(glm::cross(ab, bc)) <= 1e-10 * lab * lbc;
}

std::vector<Vec3> simplify_loop(const std::vector<Vec3>& loop, double min_length) {
  std::vector<Vec3> out;
  out.reserve(loop.size());
  for (const Vec3& p : loop) {
    while (out.size() >= 2 && is_straight(out[out.size() - 2], out.back(), p, min_length)) out.pop_back();
    if (!out.empty() && glm::length(p - out.back()) <= min_length) continue;
    out.push_back(p);
  }
  // Close the loop: the seam vertices may be straight too.
  bool changed = true;
  while (changed && out.size() >= 3) {
    changed = false;
    if (is_straight(out[out.size() - 2], out.back(), out.front(), min_length)) {
      out.pop_back();
      changed = true;
    } else if (is_straight(out.back(), out.front(), out[1], min_length)) {
      out.erase(out.begin());
      changed = true;
    }
  }
  if (out.size() < 3) out.clear();
  return out;
}

// Seed face where the line from `from` through `to` (local frame) leaves
// `self` towards `to`; see the header for the rule.
std::optional<RayHit> exit_towards(const SnapComponent& self, const Vec3& from, const Vec3& to) {
  const Vec3 direction = to - from;
  const auto hits = self.bvh.cast_all(from, direction);
  std::optional<RayHit> before, beyond;
  for (const RayHit& hit : hits) {
    if (hit.front) continue;  // entering, not leaving
    if (hit.t <= 1.0)
      before = hit;  // hits are sorted: the last one is nearest `to`
    else if (!beyond)
      beyond = hit;
  }
  return before ? before : beyond;
}

// Fallback 1: the first front-facing hit coming from `to` towards `from` and on past it.
std::optional<RayHit> entry_from(const SnapComponent& self, const Vec3& from, const Vec3& to) {
  RayCastOptions options;
  options.both_sided = false;
  return self.bvh.cast(to, from - to, options);
}

// Fallback 2: the region nearest the line among those turned towards it.
PolygonMesh::Index fallback_region(const SnapComponent& self, const Transform& placement, const Vec3& from_world,
                                   const Vec3& toward_world) {
  const Vec3 line = toward_world - from_world;
  const double line_length2 = glm::dot(line, line);
  const Vec3 line_dir = line / std::sqrt(line_length2);
  PolygonMesh::Index best = SnapComponent::kNoRegion;
  double best_line = std::numeric_limits<double>::infinity(), best_other = best_line;
  bool best_aligned = false;
  for (PolygonMesh::Index r = 0; r < self.regions.size(); ++r) {
    if (self.region_outlines[r].empty()) continue;
    const Vec3 n = placement.apply_normal(self.regions[r].normal);
    const Vec3 c = placement.apply_point(self.regions[r].centroid);
    if (glm::dot(n, toward_world - c) <= 0.0) continue;
    // Regions turned towards the line's direction beat regions merely facing the other centroid.
    const bool aligned = glm::dot(n, line_dir) >= 0.5;
    if (best_aligned && !aligned) continue;
    const double s = std::clamp(glm::dot(c - from_world, line) / line_length2, 0.0, 1.0);
    const double to_line = glm::length(c - (from_world + s * line));
    const double to_other = glm::length(c - toward_world);
    if ((aligned && !best_aligned) || to_line < best_line || (to_line == best_line && to_other < best_other)) {
      best = r;
      best_aligned = aligned;
      best_line = to_line;
      best_other = to_other;
    }
  }
  return best;
}

void check_transform(const Transform& t, const char* which) {
  const bool finite = std::isfinite(t.translation.x) && std::isfinite(t.translation.y) &&
                      std::isfinite(t.translation.z) && std::isfinite(t.rotation.w) && std::isfinite(t.rotation.x) &&
                      std::isfinite(t.rotation.y) && std::isfinite(t.rotation.z);
  const bool positive = t.scale.x > 0.0 && t.scale.y > 0.0 && t.scale.z > 0.0 && std::isfinite(t.scale.x) &&
                        std::isfinite(t.scale.y) && std::isfinite(t.scale.z);
  const double q = glm::length(t.rotation);
  if (!finite || !positive || !(std::abs(q - 1.0) < 1e-6))
    throw std::invalid_argument(std::string("the ") + which +
                                "'s transform is not a placement snapping can use (NaN or infinite values, a scale "
                                "that is not positive, or a rotation quaternion that is not unit length)");
}

}  // namespace

SnapComponent make_snap_component(const PolygonMesh& mesh, const Transform& transform,
                                  const PlanarRegionOptions& regions) {
  if (mesh.face_count() == 0) throw std::invalid_argument("cannot snap a component without faces");
  SnapComponent c;
  c.mesh = &mesh;
  c.transform = transform;
  c.bvh = FaceBvh(mesh);  // validates the coordinates
  c.topology = build_edge_topology(mesh);
  c.local_centroid = mesh.vertex_centroid();
  c.regions = find_planar_regions(mesh, c.topology, regions);
  c.region_of_face = c.regions.region_of_faces();
  const double min_length = 1e-12 * mesh.bounding_box().diagonal();
  c.region_outlines.resize(c.regions.size());
  for (std::size_t r = 0; r < c.regions.size(); ++r) {
    for (const auto& loop : c.regions[r].boundary_loops) {
      std::vector<Vec3> positions;
      positions.reserve(loop.size());
      for (PolygonMesh::Index v : loop) positions.push_back(mesh.position(v));
      // Collinearity survives any affine placement, so this is done once, here.
      auto simple = simplify_loop(positions, min_length);
      if (!simple.empty()) c.region_outlines[r].push_back(std::move(simple));
    }
  }
  return c;
}

AttachableFace find_attachable_face(const SnapComponent& self, const Transform& placement, const Vec3& toward) {
  if (self.mesh == nullptr) throw std::invalid_argument("snap component was not built (use make_snap_component)");
  const Vec3 from_world = placement.apply_point(self.local_centroid);
  if (!(glm::length(toward - from_world) > 0.0))
    throw std::invalid_argument("the two components' centroids coincide, so no centroid line picks faces to snap");

  AttachableFace face;
  const Vec3 toward_local = placement.apply_inverse_point(toward);
  auto region_of = [&](PolygonMesh::Index f) { return self.region_of_face[f]; };
  if (const auto hit = exit_towards(self, self.local_centroid, toward_local)) {
    face.seed_face = hit->face;
    face.region = region_of(hit->face);
    face.hit_point = placement.apply_point(hit->point);
  } else if (const auto entry = entry_from(self, self.local_centroid, toward_local)) {
    face.seed_face = entry->face;
    face.region = region_of(entry->face);
    face.hit_point = placement.apply_point(entry->point);
    face.source = AttachableFace::Source::entry_hit;
  } else {
    face.region = fallback_region(self, placement, from_world, toward);
    if (face.region == SnapComponent::kNoRegion)
      throw std::invalid_argument("no face of the component faces the other component, so there is nothing to snap");
    face.seed_face = self.regions[face.region].faces.front();
    face.hit_point = placement.apply_point(self.regions[face.region].centroid);
    face.source = AttachableFace::Source::nearest_facing;
  }
  if (face.region == SnapComponent::kNoRegion)
    throw std::invalid_argument("the centroid line hit a degenerate face, which has no plane to snap to");

  const auto region = self.regions[face.region];
  face.normal = placement.apply_normal(region.normal);
  face.centroid = placement.apply_point(region.centroid);
  face.area = region.area * placement.area_factor(region.normal);
  Aabb box;
  face.boundary.reserve(self.region_outlines[face.region].size());
  for (const auto& loop : self.region_outlines[face.region]) {
    std::vector<Vec3> world;
    world.reserve(loop.size());
    for (const Vec3& p : loop) {
      world.push_back(placement.apply_point(p));
      box.extend(world.back());
    }
    face.boundary.push_back(std::move(world));
  }
  face.diameter = box.diagonal();
  return face;
}

AttachableFaces find_attachable_faces(const SnapComponent& master, const Transform& master_transform,
                                      const SnapComponent& slave, const Transform& slave_transform) {
  if (master.mesh == nullptr || slave.mesh == nullptr)
    throw std::invalid_argument("snap component was not built (use make_snap_component)");
  check_transform(master_transform, "master");
  check_transform(slave_transform, "slave");
  AttachableFaces faces;
  faces.master_centroid = master_transform.apply_point(master.local_centroid);
  faces.slave_centroid = slave_transform.apply_point(slave.local_centroid);
  faces.master = find_attachable_face(master, master_transform, faces.slave_centroid);
  faces.slave = find_attachable_face(slave, slave_transform, faces.master_centroid);
  return faces;
}

}  // namespace tools
