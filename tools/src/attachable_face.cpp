#include "tools/attachable_face.hpp"
#include "tools/polygon2d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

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

// Normal, centroid, area and outline of face.region, placed in the world.
void fill_from_region(const SnapComponent& self, const Transform& placement, AttachableFace& face) {
  const auto region = self.regions[face.region];
  face.normal = placement.apply_normal(region.normal);
  face.centroid = placement.apply_point(region.centroid);
  face.area = region.area * placement.area_factor(region.normal);
  Aabb box;
  face.boundary.clear();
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
}

// A region placed in the world, for the contact search.
struct PlacedRegion {
  PolygonMesh::Index region;
  Vec3 normal, centroid;
  double radius;  // of the outline about the centroid
};

std::vector<PlacedRegion> placed_regions(const SnapComponent& self, const Transform& placement) {
  std::vector<PlacedRegion> out;
  out.reserve(self.regions.size());
  for (PolygonMesh::Index r = 0; r < self.regions.size(); ++r) {
    if (self.region_outlines[r].empty()) continue;
    const Vec3 c = placement.apply_point(self.regions[r].centroid);
    double radius = 0.0;
    for (const Vec3& p : self.region_outlines[r].front()) radius = std::max(radius, glm::length(placement.apply_point(p) - c));
    out.push_back({r, placement.apply_normal(self.regions[r].normal), c, radius});
  }
  return out;
}

// The outer outline's bounding rectangle in the plane frame (e1, e2).
void outline_box(const SnapComponent& self, const Transform& placement, PolygonMesh::Index region, const Vec3& e1,
                 const Vec3& e2, Vec2& lo, Vec2& hi) {
  lo = Vec2(std::numeric_limits<double>::infinity());
  hi = -lo;
  for (const Vec3& p : self.region_outlines[region].front()) {
    const Vec3 w = placement.apply_point(p);
    const Vec2 q(glm::dot(w, e1), glm::dot(w, e2));
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
  }
}

// The pair of faces the slave is held against, if any (see the header).
//
// Candidates are found without comparing every pair of regions: master
// regions are bucketed by normal (a grid of 1/8 on each coordinate, so a
// normal within 5 degrees of another lies in its cell or a neighbouring
// one), grouped within a bucket by equal normals (walls and floors share a
// few), and sorted within a group by their plane's offset from a common
// origin; a slave region then looks only at the groups near its reversed
// normal, within the offsets its plane could touch.
std::optional<std::pair<PolygonMesh::Index, PolygonMesh::Index>> contact_pair(const SnapComponent& master,
                                                                             const Transform& master_transform,
                                                                             const SnapComponent& slave,
                                                                             const Transform& slave_transform) {
  const double min_cos = std::cos(kContactMaxAngleRadians);
  // |a - b| for unit normals at most kContactMaxAngleRadians apart.
  const double normal_slack = 2.0 * std::sin(0.5 * kContactMaxAngleRadians);
  const auto masters = placed_regions(master, master_transform);
  const auto slaves = placed_regions(slave, slave_transform);
  const Vec3 origin = master_transform.apply_point(master.local_centroid);

  constexpr double kCells = 8.0;
  auto cell_of = [&](const Vec3& n) {
    return glm::ivec3(static_cast<int>(std::lround(n.x * kCells)), static_cast<int>(std::lround(n.y * kCells)),
                      static_cast<int>(std::lround(n.z * kCells)));
  };
  auto key_of = [](const glm::ivec3& c) {
    return (std::uint64_t(std::uint32_t(c.x + 64)) << 16) | (std::uint64_t(std::uint32_t(c.y + 64)) << 8) |
           std::uint64_t(std::uint32_t(c.z + 64));
  };
  struct Entry {
    double offset;        // of the region's plane from `origin`, along its normal
    std::uint32_t index;  // into masters
  };
  // Regions of one normal; past kGroups distinct normals in a bucket (a
  // curved surface) the last group takes the rest and any normal of the cell.
  struct Group {
    Vec3 normal;
    bool mixed = false;
    std::vector<Entry> entries;
  };
  constexpr std::size_t kGroups = 16;
  std::unordered_map<std::uint64_t, std::vector<Group>> buckets;
  for (std::uint32_t i = 0; i < masters.size(); ++i) {
    const Vec3& n = masters[i].normal;
    std::vector<Group>& groups = buckets[key_of(cell_of(n))];
    auto g = std::find_if(groups.begin(), groups.end(),
                          [&](const Group& x) { return x.mixed || glm::length(x.normal - n) <= 1e-12; });
    if (g == groups.end()) {
      groups.push_back({n, groups.size() + 1 == kGroups, {}});
      g = groups.end() - 1;
    }
    g->entries.push_back({glm::dot(n, masters[i].centroid - origin), i});
  }
  for (auto& [key, groups] : buckets)
    for (Group& g : groups)
      std::sort(g.entries.begin(), g.entries.end(), [](const Entry& a, const Entry& b) { return a.offset < b.offset; });

  std::optional<std::pair<PolygonMesh::Index, PolygonMesh::Index>> best;
  double best_overlap = 0.0, best_gap = 0.0, best_offset = 0.0;
  auto consider = [&](const PlacedRegion& m, const PlacedRegion& s) {
    if (glm::dot(m.normal, s.normal) > -min_cos) return;  // not facing each other
    const double reach = kContactMaxGap * 2.0 * std::min(m.radius, s.radius);
    const double gap = glm::dot(s.centroid - m.centroid, m.normal);
    if (gap < -reach || gap > reach) return;
    // Far apart along the plane: the outlines' circles do not meet.
    const Vec3 along = (s.centroid - m.centroid) - gap * m.normal;
    if (glm::length(along) >= m.radius + s.radius) return;
    // The outlines' rectangles in the master face's plane.
    // (The rectangles' overlap does not depend on which way the axes run.)
    const auto [e1, e2] = plane_frame(m.normal);
    Vec2 mlo, mhi, slo, shi;
    outline_box(master, master_transform, m.region, e1, e2, mlo, mhi);
    outline_box(slave, slave_transform, s.region, e1, e2, slo, shi);
    const Vec2 size = glm::min(mhi, shi) - glm::max(mlo, slo);
    if (!(size.x > 0.0) || !(size.y > 0.0)) return;
    // In contact when a good part of the smaller face lies on the larger one
    // (a canopy's thin back edge against a wall); ranked by intersection over
    // union, so that faces of one size beat a small face inside a large one
    // (an island cap inside a ring cap's box).
    const Vec2 ms = mhi - mlo, ss = shi - slo;
    const double common = size.x * size.y, either = ms.x * ms.y + ss.x * ss.y - common;
    const double smaller = std::min(ms.x * ms.y, ss.x * ss.y);
    if (!(smaller > 0.0) || common / smaller < kContactMinOverlap) return;
    const double overlap = either > 0.0 ? common / either : 0.0;
    const double offset = glm::length(along);
    // The nearest across; between equally near, the most overlap, then the nearest along the plane.
    const double band = 1e-9 * (m.radius + s.radius);
    const bool as_near = std::abs(std::abs(gap) - best_gap) <= band;
    const bool same_overlap = std::abs(overlap - best_overlap) <= 1e-9;
    if (!best || (!as_near && std::abs(gap) < best_gap) ||
        (as_near && (overlap > best_overlap + 1e-9 || (same_overlap && offset < best_offset)))) {
      best = std::pair{m.region, s.region};
      best_overlap = overlap;
      best_gap = std::abs(gap);
      best_offset = offset;
    }
  };
  // The groups near each reversed normal cell, looked up once per cell.
  std::unordered_map<std::uint64_t, std::vector<const Group*>> near_groups;
  for (const PlacedRegion& s : slaves) {
    const Vec3 facing = -s.normal;
    const glm::ivec3 cell = cell_of(facing);
    auto [found, inserted] = near_groups.try_emplace(key_of(cell));
    if (inserted)
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz)
            if (const auto b = buckets.find(key_of(cell + glm::ivec3(dx, dy, dz))); b != buckets.end())
              for (const Group& g : b->second) found->second.push_back(&g);
    const double at = glm::dot(facing, s.centroid - origin);
    const double from_origin = glm::length(s.centroid - origin);
    for (const Group* g : found->second) {
      // A master plane this region could touch lies within the gap allowed
      // (at most half the slave face's radius) of its offset, up to the error
      // of measuring along -s.normal instead of the master's own normal.
      const double deviation = g->mixed ? normal_slack : glm::length(g->normal - facing);
      if (deviation > normal_slack) continue;
      const double window = 0.5 * s.radius + deviation * from_origin;
      auto it = std::lower_bound(g->entries.begin(), g->entries.end(), at - window,
                                 [](const Entry& e, double v) { return e.offset < v; });
      for (; it != g->entries.end() && it->offset <= at + window; ++it) consider(masters[it->index], s);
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
  fill_from_region(self, placement, face);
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
  if (const auto contact = contact_pair(master, master_transform, slave, slave_transform)) {
    auto in_contact = [](const SnapComponent& self, const Transform& placement, PolygonMesh::Index region) {
      AttachableFace face;
      face.region = region;
      face.seed_face = self.regions[region].faces.front();
      face.source = AttachableFace::Source::contact;
      fill_from_region(self, placement, face);
      face.hit_point = face.centroid;
      return face;
    };
    faces.master = in_contact(master, master_transform, contact->first);
    faces.slave = in_contact(slave, slave_transform, contact->second);
    return faces;
  }
  faces.master = find_attachable_face(master, master_transform, faces.slave_centroid);
  faces.slave = find_attachable_face(slave, slave_transform, faces.master_centroid);
  return faces;
}

}  // namespace tools
