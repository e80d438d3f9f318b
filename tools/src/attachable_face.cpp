#include "tools/attachable_face.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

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

PolygonMesh::Index fallback_seed(const SnapComponent& self, const Transform& placement, const Vec3& from_world,
                                 const Vec3& toward_world) {
  const PolygonMesh& mesh = *self.mesh;
  const Vec3 line = toward_world - from_world;
  const double line_length2 = glm::dot(line, line);
  const Vec3 line_dir = line / std::sqrt(line_length2);
  PolygonMesh::Index best = ~PolygonMesh::Index(0);
  double best_line = std::numeric_limits<double>::infinity(), best_other = best_line;
  bool best_aligned = false;
  for (PolygonMesh::Index f = 0; f < mesh.face_count(); ++f) {
    const Vec3 n = placement.apply_normal(mesh.face_normal(f));
    const Vec3 c = placement.apply_point(self.face_centroids[f]);
    if (glm::dot(n, toward_world - c) <= 0.0) continue;
    // Faces turned towards the line's direction beat faces merely facing the other centroid.
    const bool aligned = glm::dot(n, line_dir) >= 0.5;
    if (best_aligned && !aligned) continue;
    const double s = std::clamp(glm::dot(c - from_world, line) / line_length2, 0.0, 1.0);
    const double to_line = glm::length(c - (from_world + s * line));
    const double to_other = glm::length(c - toward_world);
    if ((aligned && !best_aligned) || to_line < best_line || (to_line == best_line && to_other < best_other)) {
      best = f;
      best_aligned = aligned;
      best_line = to_line;
      best_other = to_other;
    }
  }
  return best;
}

}  // namespace

SnapComponent make_snap_component(const PolygonMesh& mesh, const Transform& transform) {
  if (mesh.face_count() == 0) throw std::invalid_argument("cannot snap a component without faces");
  SnapComponent c;
  c.mesh = &mesh;
  c.transform = transform;
  c.bvh = FaceBvh(mesh);  // validates the coordinates
  c.topology = build_edge_topology(mesh);
  c.local_centroid = mesh.vertex_centroid();
  c.face_centroids.resize(mesh.face_count());
  for (PolygonMesh::Index f = 0; f < mesh.face_count(); ++f) c.face_centroids[f] = mesh.face_centroid(f);
  return c;
}

AttachableFace find_attachable_face(const SnapComponent& self, const Transform& placement, const Vec3& toward,
                                    const AttachableFaceOptions& options) {
  if (self.mesh == nullptr) throw std::invalid_argument("snap component was not built (use make_snap_component)");
  const PolygonMesh& mesh = *self.mesh;
  const Vec3 from_world = placement.apply_point(self.local_centroid);
  if (!(glm::length(toward - from_world) > 0.0))
    throw std::invalid_argument("the two components' centroids coincide, so no centroid line picks faces to snap");

  AttachableFace face;
  const Vec3 toward_local = placement.apply_inverse_point(toward);
  if (const auto hit = exit_towards(self, self.local_centroid, toward_local)) {
    face.seed_face = hit->face;
    face.hit_point = placement.apply_point(hit->point);
  } else if (const auto entry = entry_from(self, self.local_centroid, toward_local)) {
    face.seed_face = entry->face;
    face.hit_point = placement.apply_point(entry->point);
    face.source = AttachableFace::Source::entry_hit;
  } else {
    face.seed_face = fallback_seed(self, placement, from_world, toward);
    if (face.seed_face >= mesh.face_count())
      throw std::invalid_argument("no face of the component faces the other component, so there is nothing to snap");
    face.hit_point = placement.apply_point(self.face_centroids[face.seed_face]);
    face.source = AttachableFace::Source::nearest_facing;
  }

  face.region = grow_planar_region(mesh, self.topology, face.seed_face, options.region);
  face.normal = placement.apply_normal(face.region.normal);
  face.centroid = placement.apply_point(face.region.centroid);
  face.area = face.region.area * placement.area_factor(face.region.normal);

  Aabb box;
  for (const auto& loop : face.region.boundary_loops)
    for (PolygonMesh::Index v : loop) box.extend(placement.apply_point(mesh.position(v)));
  face.diameter = box.diagonal();
  const double min_length = 1e-12 * face.diameter;
  for (const auto& loop : face.region.boundary_loops) {
    std::vector<Vec3> world;
    world.reserve(loop.size());
    for (PolygonMesh::Index v : loop) world.push_back(placement.apply_point(mesh.position(v)));
    auto simple = simplify_loop(world, min_length);
    if (!simple.empty()) face.boundary.push_back(std::move(simple));
  }
  return face;
}

AttachableFaces find_attachable_faces(const SnapComponent& master, const Transform& master_transform,
                                      const SnapComponent& slave, const Transform& slave_transform,
                                      const AttachableFaceOptions& options) {
  if (master.mesh == nullptr || slave.mesh == nullptr)
    throw std::invalid_argument("snap component was not built (use make_snap_component)");
  AttachableFaces faces;
  faces.master_centroid = master_transform.apply_point(master.local_centroid);
  faces.slave_centroid = slave_transform.apply_point(slave.local_centroid);
  faces.master = find_attachable_face(master, master_transform, faces.slave_centroid, options);
  faces.slave = find_attachable_face(slave, slave_transform, faces.master_centroid, options);
  return faces;
}

}  // namespace tools
