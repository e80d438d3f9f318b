#include "tools/attachable_face.hpp"
#include "tools/polygon2d.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vector_relational.hpp>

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

PlacedRegion place_region(const SnapComponent& self, const Transform& placement, PolygonMesh::Index r) {
  const Vec3 c = placement.apply_point(self.regions[r].centroid);
  double radius = 0.0;
  for (const Vec3& p : self.region_outlines[r].front()) radius = std::max(radius, glm::length(placement.apply_point(p) - c));
  return {r, placement.apply_normal(self.regions[r].normal), c, radius};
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

// Which of 54 cells of the directions a normal lies in: the cube face its
// largest coordinate points at, in a 3 x 3 grid.
std::uint32_t direction_cell(const Vec3& n) {
  const Vec3 m = glm::abs(n);
  const int axis = m.x >= m.y && m.x >= m.z ? 0 : (m.y >= m.z ? 1 : 2);
  const double big = std::max(m[axis], 1e-300);
  auto third = [&](double v) { return std::min(2u, static_cast<std::uint32_t>((v / big + 1.0) * 1.5)); };
  const std::uint32_t face = 2 * std::uint32_t(axis) + (n[axis] < 0.0 ? 1u : 0u);
  return face * 9 + 3 * third(n[(axis + 1) % 3]) + third(n[(axis + 2) % 3]);
}

// A region while the tree is built.
struct TreeItem {
  RegionTree::Entry entry;
  std::uint32_t cell;
};

// Builds the tree over items, which it reorders by index (order) rather
// than moving them about.
class RegionTreeBuilder {
 public:
  explicit RegionTreeBuilder(std::vector<TreeItem> items) : items_(std::move(items)), order_(items_.size()) {
    for (std::uint32_t i = 0; i < order_.size(); ++i) order_[i] = i;
    std::stable_sort(order_.begin(), order_.end(), [&](std::uint32_t a, std::uint32_t b) { return items_[a].cell < items_[b].cell; });
    // A binary tree over n leaves of one or two items has fewer than 2n nodes.
    nodes_.resize(std::max<std::size_t>(1, 2 * items_.size()));
  }

  RegionTree build() {
    RegionTree tree;
    if (items_.empty()) return tree;
    used_ = 1;
    build_node(0, 0, static_cast<std::uint32_t>(order_.size()));
    nodes_.resize(used_);
    nodes_.shrink_to_fit();
    tree.nodes = std::move(nodes_);
    tree.entries.reserve(order_.size());
    for (std::uint32_t i : order_) tree.entries.push_back(items_[i].entry);
    return tree;
  }

 private:
  static constexpr std::uint32_t kLeafRegions = 2;

  // Splits order_[begin, end), sorted by direction cell: between cells while
  // it spans several (at the cell boundary nearest its middle), then at the
  // median centroid along the longest axis of their box, until leaves hold a
  // region or two.
  void build_node(std::uint32_t node, std::uint32_t begin, std::uint32_t end) {
    RegionTree::Node n;
    n.begin = begin;
    n.end = end;
    // Min and max in place (Aabb::extend is a call per point).
    for (std::uint32_t i = begin; i < end; ++i) {
      const RegionTree::Entry& e = items_[order_[i]].entry;
      n.normals.min = glm::min(n.normals.min, e.normal);
      n.normals.max = glm::max(n.normals.max, e.normal);
      n.centroids.min = glm::min(n.centroids.min, e.centroid);
      n.centroids.max = glm::max(n.centroids.max, e.centroid);
      n.reach.min = glm::min(n.reach.min, e.centroid - e.reach);
      n.reach.max = glm::max(n.reach.max, e.centroid + e.reach);
      n.largest_reach = glm::max(n.largest_reach, e.reach);
      n.largest_radius = std::max(n.largest_radius, e.radius);
    }
    const auto first = order_.begin();
    auto cell = [&](std::uint32_t item) { return items_[item].cell; };
    std::uint32_t middle = begin + (end - begin) / 2;
    if (cell(order_[begin]) != cell(order_[end - 1])) {
      // The cell boundary nearest the middle: where the middle item's cell starts, or ends.
      const std::uint32_t c = cell(order_[middle]);
      const auto lo = std::partition_point(first + begin, first + end, [&](std::uint32_t t) { return cell(t) < c; });
      const auto hi = std::partition_point(first + begin, first + end, [&](std::uint32_t t) { return cell(t) <= c; });
      const auto at_lo = static_cast<std::uint32_t>(lo - first), at_hi = static_cast<std::uint32_t>(hi - first);
      middle = at_lo > begin && (at_hi == end || middle - at_lo <= at_hi - middle) ? at_lo : at_hi;
    } else if (end - begin > kLeafRegions) {
      // Of the three axes, the one whose halves' reaches are smallest (their
      // boxes' half areas added), so that fewer pairs of boxes overlap.
      auto split_at = [&](int axis) {
        std::nth_element(first + begin, first + middle, first + end, [&](std::uint32_t a, std::uint32_t b) {
          return items_[a].entry.centroid[axis] < items_[b].entry.centroid[axis];
        });
      };
      auto half_area = [&](std::uint32_t from, std::uint32_t to) {
        Vec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
        for (std::uint32_t i = from; i < to; ++i) {
          const RegionTree::Entry& e = items_[order_[i]].entry;
          lo = glm::min(lo, e.centroid - e.reach);
          hi = glm::max(hi, e.centroid + e.reach);
        }
        const Vec3 d = hi - lo;
        return d.x * d.y + d.y * d.z + d.z * d.x;
      };
      int best_axis = 0;
      double best_cost = std::numeric_limits<double>::infinity();
      for (int axis = 0; axis < 3; ++axis) {
        split_at(axis);
        const double cost = half_area(begin, middle) + half_area(middle, end);
        if (cost < best_cost) best_cost = cost, best_axis = axis;
      }
      if (best_axis != 2) split_at(best_axis);
    } else {
      nodes_[node] = n;  // a leaf
      return;
    }
    n.first_child = used_;
    used_ += 2;
    nodes_[node] = n;
    build_node(n.first_child, begin, middle);
    build_node(n.first_child + 1, middle, end);
  }

  std::vector<TreeItem> items_;
  std::vector<std::uint32_t> order_;
  std::vector<RegionTree::Node> nodes_;
  std::uint32_t used_ = 0;
};

RegionTree build_region_tree(const SnapComponent& c) {
  std::vector<TreeItem> items;
  items.reserve(c.regions.size());
  for (PolygonMesh::Index r = 0; r < c.regions.size(); ++r) {
    if (c.region_outlines[r].empty()) continue;
    const auto region = c.regions[r];
    double radius = 0.0;
    for (const Vec3& p : c.region_outlines[r].front()) radius = std::max(radius, glm::length(p - region.centroid));
    // A hair more against rounding, in the normal and in the products.
    const double padded = radius * (1.0 + 1e-9);
    const Vec3 reach = padded * glm::sqrt(glm::max(Vec3(0.0), Vec3(1.0) - region.normal * region.normal)) +
                       Vec3(1e-9 * padded);
    items.push_back({{region.centroid, region.normal, reach, radius, r}, direction_cell(region.normal)});
  }
  return RegionTreeBuilder(std::move(items)).build();
}

// A pair of regions in contact and what ranks it.
struct ContactCandidate {
  PolygonMesh::Index master, slave;
  double gap;      // across the master face's plane, unsigned
  double band;     // gaps closer than this are as near
  double overlap;  // of the rectangles, intersection over union
  double offset;   // between the centroids along the plane
};

// Whether placed regions m (of the master) and s (of the slave) are in
// contact (see the header), and how closely.
std::optional<ContactCandidate> contact_between(const SnapComponent& master, const Transform& master_transform,
                                                const PlacedRegion& m, const SnapComponent& slave,
                                                const Transform& slave_transform, const PlacedRegion& s) {
  if (glm::dot(m.normal, s.normal) > -std::cos(kContactMaxAngleRadians)) return std::nullopt;  // not facing each other
  const double reach = kContactMaxGap * 2.0 * std::min(m.radius, s.radius);
  const double gap = glm::dot(s.centroid - m.centroid, m.normal);
  if (gap < -reach || gap > reach) return std::nullopt;
  // Far apart along the plane: the outlines' circles do not meet.
  const Vec3 along = (s.centroid - m.centroid) - gap * m.normal;
  if (glm::length(along) >= m.radius + s.radius) return std::nullopt;
  // The outlines' rectangles in the master face's plane.
  // (The rectangles' overlap does not depend on which way the axes run.)
  const auto [e1, e2] = plane_frame(m.normal);
  Vec2 mlo, mhi, slo, shi;
  outline_box(master, master_transform, m.region, e1, e2, mlo, mhi);
  outline_box(slave, slave_transform, s.region, e1, e2, slo, shi);
  const Vec2 size = glm::min(mhi, shi) - glm::max(mlo, slo);
  if (!(size.x > 0.0) || !(size.y > 0.0)) return std::nullopt;
  // In contact when a good part of the smaller face lies on the larger one
  // (a canopy's thin back edge against a wall); ranked by intersection over
  // union, so that faces of one size beat a small face inside a large one
  // (an island cap inside a ring cap's box).
  const Vec2 ms = mhi - mlo, ss = shi - slo;
  const double common = size.x * size.y, either = ms.x * ms.y + ss.x * ss.y - common;
  const double smaller = std::min(ms.x * ms.y, ss.x * ss.y);
  if (!(smaller > 0.0) || common / smaller < kContactMinOverlap) return std::nullopt;
  return ContactCandidate{m.region, s.region, std::abs(gap), 1e-9 * (m.radius + s.radius),
                          either > 0.0 ? common / either : 0.0, glm::length(along)};
}

// The nearest across; of those as near, the most overlap; then the nearest
// along the plane; then the lowest region numbers: whatever order the
// candidates were found in.
std::optional<ContactCandidate> best_contact(const std::vector<ContactCandidate>& candidates) {
  double nearest = std::numeric_limits<double>::infinity(), most = -1.0;
  for (const ContactCandidate& c : candidates) nearest = std::min(nearest, c.gap);
  auto as_near = [&](const ContactCandidate& c) { return c.gap - nearest <= c.band; };
  for (const ContactCandidate& c : candidates)
    if (as_near(c)) most = std::max(most, c.overlap);
  std::optional<ContactCandidate> best;
  for (const ContactCandidate& c : candidates) {
    if (!as_near(c) || c.overlap < most - 1e-9) continue;
    if (!best || c.offset < best->offset ||
        (c.offset == best->offset && std::pair(c.master, c.slave) < std::pair(best->master, best->slave)))
      best = c;
  }
  return best;
}

bool boxes_overlap(const Aabb& a, const Aabb& b) {
  return !glm::any(glm::lessThan(a.max, b.min)) && !glm::any(glm::lessThan(b.max, a.min));
}

// The bounds of the walk in contact_pair: the slave's region tree seen in the
// master's frame and units (x the master's scale, R its rotation's inverse),
// and what may be in contact there. The 1e-9s are rounding room.
class ContactBounds {
 public:
  ContactBounds(const Transform& master_transform, const SnapComponent& slave, const Transform& slave_transform)
      : slave_tree_(slave.region_tree), seen_(slave.region_tree.nodes.size()) {
    const Vec3& ms = master_transform.scale;
    const Vec3& ss = slave_transform.scale;
    kappa_ = largest(ms) / smallest(ms);
    spread_ = kappa_ * kappa_ * (1.0 + 1e-9);
    share_ = 1.5 * (1.0 + 1e-9) * largest(ss) / smallest(ms);
    slave_units_ = (1.0 + 1e-9) * largest(ss) / smallest(ms);
    // Slave frame to master frame: x -> a x + b.
    const glm::dmat3 to_master_rotation = glm::mat3_cast(glm::conjugate(master_transform.rotation));
    a_ = to_master_rotation * glm::mat3_cast(slave_transform.rotation);
    for (int col = 0; col < 3; ++col) a_[col] *= ss[col];  // scale first, then rotate
    for (int col = 0; col < 3; ++col)
      for (int row = 0; row < 3; ++row) a_[col][row] /= ms[row];
    b_ = (to_master_rotation * (slave_transform.translation - master_transform.translation)) / ms;
    for (int col = 0; col < 3; ++col) abs_a_[col] = glm::abs(a_[col]);
    rounding_ = 1e-9 * (glm::length(b_) + 1.0);
    // Normals turn with the rotations alone only where both scales are even;
    // otherwise the normals do not prune (every pair of nodes may face).
    even_scales_ = kappa_ == 1.0 && largest(ss) == smallest(ss);
    turn_ = to_master_rotation * glm::mat3_cast(slave_transform.rotation);
    for (int col = 0; col < 3; ++col) abs_turn_[col] = glm::abs(turn_[col]);
  }

  // Each slave node in the master's frame, worked out when the walk first
  // reaches it (parts far apart stop at the roots): where its centroids lie
  // with their share, and the box of its normals.
  struct SlaveNodeSeen {
    Aabb box, normals;
  };
  const SlaveNodeSeen& slave_node(std::uint32_t k) {
    if (seen_[k]) return *seen_[k];
    const RegionTree::Node& n = slave_tree_.nodes[k];
    SlaveNodeSeen v;
    const Vec3 centre = a_ * n.centroids.center() + b_;
    const Vec3 half = abs_a_ * (0.5 * n.centroids.size()) + Vec3(share_ * n.largest_radius + rounding_);
    v.box = {centre - half, centre + half};
    const Vec3 normal_centre = turn_ * n.normals.center(), normal_half = abs_turn_ * (0.5 * n.normals.size());
    v.normals = {normal_centre - normal_half, normal_centre + normal_half};
    if (even_scales_) {  // the box of its reaches turned, and what is left of the share
      const Vec3 most_normal = glm::min(Vec3(1.0), glm::max(glm::abs(v.normals.min), glm::abs(v.normals.max)));
      const Vec3 reach_centre = a_ * n.reach.center() + b_;
      const Vec3 reach_half = abs_a_ * (0.5 * n.reach.size()) + across(most_normal, n.largest_radius) + Vec3(rounding_);
      v.box.min = glm::max(v.box.min, reach_centre - reach_half);
      v.box.max = glm::min(v.box.max, reach_centre + reach_half);
    }
    return *(seen_[k] = v);
  }

  // Where a master node's centroids may meet a slave's: its reach, times kappa^2.
  [[nodiscard]] Aabb master_box(const RegionTree::Node& n) const {
    if (kappa_ == 1.0) return n.reach;
    const Vec3 more = (spread_ - 1.0) * n.largest_reach;
    return Aabb{n.reach.min - more, n.reach.max + more};
  }

  // Whether some normal of the master node faces some of the slave node
  // within the contact angle: the most that -(m . s) can be over the two
  // boxes, axis by axis.
  [[nodiscard]] bool could_face(const Aabb& m, const Aabb& s) const {
    if (!even_scales_) return true;
    double most = 0.0;
    for (int k = 0; k < 3; ++k)
      most += std::max({-m.min[k] * s.min[k], -m.min[k] * s.max[k], -m.max[k] * s.min[k], -m.max[k] * s.max[k]});
    return most >= min_cos_;
  }

  // A slave region in the master's frame: its centroid, and how far from it
  // (per axis) a master region's reach may end for the two to touch.
  struct SlaveRegionSeen {
    Vec3 at, share;
  };
  [[nodiscard]] SlaveRegionSeen slave_region(const RegionTree::Entry& se) const {
    SlaveRegionSeen v{a_ * se.centroid + b_, Vec3(share_ * se.radius + rounding_)};
    if (even_scales_)
      v.share = glm::min(v.share, abs_a_ * se.reach + across(glm::abs(turn_ * se.normal), se.radius) + Vec3(rounding_));
    return v;
  }
  // Whether the master region `me` may touch that slave region.
  [[nodiscard]] bool may_touch(const RegionTree::Entry& me, const SlaveRegionSeen& s) const {
    return !glm::any(glm::greaterThan(glm::abs(s.at - me.centroid), spread_ * me.reach + s.share));
  }

  static double largest(const Vec3& v) { return std::max({v.x, v.y, v.z}); }

 private:
  static double smallest(const Vec3& v) { return std::min({v.x, v.y, v.z}); }

  // With even scales the slave region's share can be told apart too: its own
  // reach turned into the master's frame, for the part along the plane, and
  // half its radius across the plane, along its own normal; each of them
  // plus what the 5 degrees its normal may differ from the master's add
  // (0.0873 of the radius, the angle in radians).
  [[nodiscard]] Vec3 across(const Vec3& most_normal, double radius) const {
    constexpr double kTilt = 0.0873;
    return slave_units_ * radius * (Vec3(kTilt) + 0.5 * (most_normal + Vec3(kTilt)));
  }

  const RegionTree& slave_tree_;
  double kappa_ = 1.0, spread_ = 1.0, share_ = 0.0, slave_units_ = 0.0, rounding_ = 0.0;
  const double min_cos_ = std::cos(kContactMaxAngleRadians) - 1e-9;
  glm::dmat3 a_{1.0}, abs_a_{1.0}, turn_{1.0}, abs_turn_{1.0};
  Vec3 b_{0.0};
  bool even_scales_ = false;
  std::vector<std::optional<SlaveNodeSeen>> seen_;  // by slave node
};

// Regions placed in the world (their outlines measured there) once, when first met.
class PlacedRegions {
 public:
  PlacedRegions(const SnapComponent& self, const Transform& t) : self_(self), t_(t), slot_(self.regions.size(), kUnplaced) {}
  const PlacedRegion& operator()(PolygonMesh::Index r) {
    if (slot_[r] == kUnplaced) {
      slot_[r] = static_cast<std::uint32_t>(placed_.size());
      placed_.push_back(place_region(self_, t_, r));
    }
    return placed_[slot_[r]];
  }

 private:
  static constexpr std::uint32_t kUnplaced = ~std::uint32_t(0);
  const SnapComponent& self_;
  const Transform& t_;
  std::vector<std::uint32_t> slot_;
  std::vector<PlacedRegion> placed_;
};

// The pair of faces the slave is held against, if any (see the header).
//
// Both components' region trees are walked together in the master's frame,
// keeping the pairs of nodes whose regions could touch. In that frame (x the
// master's scale, R its rotation's inverse) a slave centroid in contact lies
// within, along each axis, the master region's reach (times kappa^2, kappa =
// largest / smallest master scale: 1 for an even scale) plus 1.5 times the
// slave region's radius in the world over the smallest master scale (half
// the radius across the plane and all of it along, at most). Only pairs of
// regions within that are measured.
std::optional<std::pair<PolygonMesh::Index, PolygonMesh::Index>> contact_pair(const SnapComponent& master,
                                                                             const Transform& master_transform,
                                                                             const SnapComponent& slave,
                                                                             const Transform& slave_transform) {
  const RegionTree& mt = master.region_tree;
  const RegionTree& st = slave.region_tree;
  if (mt.nodes.empty() || st.nodes.empty()) return std::nullopt;
  ContactBounds bounds(master_transform, slave, slave_transform);
  PlacedRegions placed_master(master, master_transform), placed_slave(slave, slave_transform);
  std::vector<ContactCandidate> found;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> stack{{0u, 0u}};
  while (!stack.empty()) {
    const auto [mi, si] = stack.back();
    stack.pop_back();
    const RegionTree::Node& m = mt.nodes[mi];
    const RegionTree::Node& s = st.nodes[si];
    const ContactBounds::SlaveNodeSeen& sn = bounds.slave_node(si);
    if (!boxes_overlap(bounds.master_box(m), sn.box) || !bounds.could_face(m.normals, sn.normals)) continue;
    // Into the larger of the two first.
    const bool m_leaf = m.first_child == 0, s_leaf = s.first_child == 0;
    if (!m_leaf && (s_leaf || ContactBounds::largest(m.reach.size()) >= ContactBounds::largest(sn.box.size()))) {
      stack.push_back({m.first_child, si});
      stack.push_back({m.first_child + 1, si});
      continue;
    }
    if (!s_leaf) {
      stack.push_back({mi, s.first_child});
      stack.push_back({mi, s.first_child + 1});
      continue;
    }
    for (std::uint32_t j = s.begin; j < s.end; ++j) {
      const RegionTree::Entry& se = st.entries[j];
      const ContactBounds::SlaveRegionSeen seen = bounds.slave_region(se);
      for (std::uint32_t i = m.begin; i < m.end; ++i) {
        const RegionTree::Entry& me = mt.entries[i];
        if (!bounds.may_touch(me, seen)) continue;
        const PlacedRegion& pm = placed_master(me.region);
        const PlacedRegion& ps = placed_slave(se.region);
        if (const auto c = contact_between(master, master_transform, pm, slave, slave_transform, ps)) found.push_back(*c);
      }
    }
  }
  const auto best = best_contact(found);
  if (!best) return std::nullopt;
  return std::pair{best->master, best->slave};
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
  c.region_tree = build_region_tree(c);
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
