#include "tools/ray_cast.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

namespace tools {

namespace {

constexpr int kBins = 16;
constexpr std::uint32_t kMaxLeafFaces = 8;
// Cost of visiting a node relative to intersecting one face, for the SAH.
constexpr double kTraversalCost = 1.0;

// Aabb::extend lives in another translation unit; the build's inner loops
// need it inlined.
inline void grow(Aabb& b, const Vec3& p) {
  b.min = glm::min(b.min, p);
  b.max = glm::max(b.max, p);
}

constexpr double kMiss = std::numeric_limits<double>::infinity();

// Entry parameter of the ray into the box within [t0, t1], or kMiss. IEEE
// infinities from a zero direction component make the slab test work without
// branches; a NaN (0 * inf: origin on the slab with a zero direction) must not cull.
double box_entry(const Aabb& b, const Vec3& origin, const Vec3& inv_dir, double t0, double t1) {
  for (int a = 0; a < 3; ++a) {
    double near = (b.min[a] - origin[a]) * inv_dir[a];
    double far = (b.max[a] - origin[a]) * inv_dir[a];
    if (near > far) std::swap(near, far);
    if (near > t0) t0 = near;
    if (far < t1) t1 = far;
    if (t0 > t1) return kMiss;
  }
  return t0;
}

// --- building the tree ---------------------------------------------------------

// A face as the build sees it: its box, single precision, rounded outwards
// (so still conservative), to halve the memory the build streams through:
// it is bandwidth-bound. Partitioned in place, so the passes read in order.
struct Prim {
  glm::vec3 lo, hi;
  PolygonMesh::Index face;
  [[nodiscard]] float center(int axis) const { return 0.5f * (lo[axis] + hi[axis]); }
};

struct Box {  // single-precision Aabb for the build
  glm::vec3 lo{std::numeric_limits<float>::infinity()}, hi{-std::numeric_limits<float>::infinity()};
  void grow(const Box& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
  void grow(const Prim& p) {
    lo = glm::min(lo, p.lo);
    hi = glm::max(hi, p.hi);
  }
  void grow_center(const Prim& p) {
    const glm::vec3 c = 0.5f * (p.lo + p.hi);
    lo = glm::min(lo, c);
    hi = glm::max(hi, c);
  }
  [[nodiscard]] bool empty() const { return lo.x > hi.x; }
  [[nodiscard]] double half_area() const {
    if (empty()) return 0.0;
    const glm::dvec3 e = glm::dvec3(hi) - glm::dvec3(lo);
    return e.x * e.y + e.y * e.z + e.z * e.x;
  }
  [[nodiscard]] Aabb to_aabb() const { return empty() ? Aabb{} : Aabb{glm::dvec3(lo), glm::dvec3(hi)}; }
};

float round_down(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}
float round_up(double x) {
  const float f = static_cast<float>(x);
  return static_cast<double>(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

void check_buildable(const PolygonMesh& mesh) {
  for (PolygonMesh::Index v = 0; v < mesh.vertex_count(); ++v) {
    const Vec3& p = mesh.position(v);
    // The bound keeps the single-precision build boxes finite.
    constexpr double kLimit = 1e30;
    if (!(std::abs(p.x) < kLimit && std::abs(p.y) < kLimit && std::abs(p.z) < kLimit))
      throw std::invalid_argument("cannot build a ray-cast BVH: vertex " + std::to_string(v) +
                                  " has a NaN, infinite or huge (beyond 1e30) coordinate");
  }
  const std::size_t n = mesh.face_count();
  if (n >= std::numeric_limits<std::uint32_t>::max() / 2)
    throw std::invalid_argument("cannot build a ray-cast BVH over " + std::to_string(n) + " faces (too many)");
}

// Every face's box, with the box of them all and of their centres.
struct FaceBoxes {
  std::vector<Prim> prims;
  Box box, centers;
};

FaceBoxes face_boxes(const PolygonMesh& mesh) {
  FaceBoxes out;
  out.prims.resize(mesh.face_count());
  for (PolygonMesh::Index f = 0; f < mesh.face_count(); ++f) {
    Aabb b;
    for (PolygonMesh::Index v : mesh.face(f)) grow(b, mesh.position(v));
    Prim& p = out.prims[f];
    p.lo = glm::vec3(round_down(b.min.x), round_down(b.min.y), round_down(b.min.z));
    p.hi = glm::vec3(round_up(b.max.x), round_up(b.max.y), round_up(b.max.z));
    p.face = f;
    out.box.grow(p);
    out.centers.grow_center(p);
  }
  return out;
}

// A node still to be built. It knows its box and the bounds of its face
// centres (from the parent's bins), so a split costs one binning and one
// partition pass.
struct BuildTask {
  std::uint32_t node, begin, end;
  int depth;
  Box box, centers;
  [[nodiscard]] std::uint32_t count() const { return end - begin; }
};

// Faces [begin, mid) go left, [mid, end) right, with the boxes of each side.
struct Split {
  std::uint32_t mid = 0;
  Box left_box, left_centers, right_box, right_centers;
};

// What the surface-area heuristic says of a node: split it (where), keep it
// a leaf (cheaper than any split), or no answer (every face in one bin).
struct SahVerdict {
  enum class Kind { split, leaf, none } kind = Kind::none;
  Split split;
};

// Binned SAH along `axis`, the widest of the face centres' (extent along it > 0).
SahVerdict sah_split(std::vector<Prim>& prims, const BuildTask& task, int axis, float extent) {
  std::array<Box, kBins> bin_box, bin_centers;
  std::array<std::uint32_t, kBins> bin_count{};
  const float lo = task.centers.lo[axis];
  const float scale = static_cast<float>(kBins / static_cast<double>(extent) * (1.0 - 1e-6));
  auto bin_of = [&](const Prim& p) { return std::clamp(static_cast<int>((p.center(axis) - lo) * scale), 0, kBins - 1); };
  for (std::uint32_t i = task.begin; i < task.end; ++i) {
    const int b = bin_of(prims[i]);
    ++bin_count[b];
    bin_box[b].grow(prims[i]);
    bin_centers[b].grow_center(prims[i]);
  }
  // Cost of every split between bins: right sides swept from the top, left from the bottom.
  std::array<double, kBins> right_cost{};
  Box acc;
  std::uint32_t acc_count = 0;
  for (int b = kBins - 1; b > 0; --b) {
    acc.grow(bin_box[b]);
    acc_count += bin_count[b];
    right_cost[b] = acc.half_area() * acc_count;
  }
  acc = Box{};
  acc_count = 0;
  double best = std::numeric_limits<double>::infinity();
  int best_bin = -1;
  for (int b = 1; b < kBins; ++b) {
    acc.grow(bin_box[b - 1]);
    acc_count += bin_count[b - 1];
    if (acc_count == 0 || acc_count == task.count()) continue;
    const double cost = acc.half_area() * acc_count + right_cost[b];
    if (cost < best) {
      best = cost;
      best_bin = b;
    }
  }
  SahVerdict verdict;
  if (best_bin <= 0) return verdict;
  const double node_area = task.box.half_area();
  if (task.count() <= kMaxLeafFaces && node_area * task.count() <= kTraversalCost * node_area + best) {
    verdict.kind = SahVerdict::Kind::leaf;
    return verdict;
  }
  Split& s = verdict.split;
  s.mid = static_cast<std::uint32_t>(std::partition(prims.begin() + task.begin, prims.begin() + task.end,
                                                    [&](const Prim& p) { return bin_of(p) < best_bin; }) -
                                     prims.begin());
  if (s.mid == task.begin || s.mid == task.end) return verdict;
  for (int b = 0; b < kBins; ++b) {
    (b < best_bin ? s.left_box : s.right_box).grow(bin_box[b]);
    (b < best_bin ? s.left_centers : s.right_centers).grow(bin_centers[b]);
  }
  verdict.kind = SahVerdict::Kind::split;
  return verdict;
}

// Median split along `axis`: always halves, which bounds the depth.
Split median_split(std::vector<Prim>& prims, const BuildTask& task, int axis) {
  Split s;
  s.mid = task.begin + task.count() / 2;
  std::nth_element(prims.begin() + task.begin, prims.begin() + s.mid, prims.begin() + task.end,
                   [&](const Prim& a, const Prim& b) { return a.center(axis) < b.center(axis); });
  for (std::uint32_t i = task.begin; i < task.end; ++i) {
    (i < s.mid ? s.left_box : s.right_box).grow(prims[i]);
    (i < s.mid ? s.left_centers : s.right_centers).grow_center(prims[i]);
  }
  return s;
}

}  // namespace

FaceBvh::FaceBvh(const PolygonMesh& mesh) : mesh_(&mesh) {
  check_buildable(mesh);
  const std::size_t n = mesh.face_count();
  if (n == 0) return;
  // Fill the normal cache now, so that later const queries only read it.
  (void)mesh.face_normals();
  FaceBoxes faces = face_boxes(mesh);
  std::vector<Prim>& prims = faces.prims;
  // A binary tree with at least one face per leaf has at most 2n - 1 nodes;
  // reserving that only claims address space.
  nodes_.reserve(2 * n);
  nodes_.push_back({});
  std::vector<BuildTask> stack{{0, 0, static_cast<std::uint32_t>(n), 1, faces.box, faces.centers}};
  while (!stack.empty()) {
    const BuildTask task = stack.back();
    stack.pop_back();
    depth_ = std::max(depth_, task.depth);
    Node& node = nodes_[task.node];
    node.box = task.box.to_aabb();
    const glm::vec3 extent = task.centers.hi - task.centers.lo;
    const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
    SahVerdict verdict;
    if (task.count() > 2 && extent[axis] > 0.0f && task.depth < kMaxSahDepth)
      verdict = sah_split(prims, task, axis, extent[axis]);
    if (task.count() <= 2 || !(extent[axis] > 0.0f) || verdict.kind == SahVerdict::Kind::leaf) {
      node.first = task.begin;
      node.count = task.count();
      continue;
    }
    const Split split = verdict.kind == SahVerdict::Kind::split ? verdict.split : median_split(prims, task, axis);
    const auto left = static_cast<std::uint32_t>(nodes_.size());
    node.first = left;
    node.count = 0;
    nodes_.push_back({});  // (invalidates `node`)
    nodes_.push_back({});
    stack.push_back({left + 1, split.mid, task.end, task.depth + 1, split.right_box, split.right_centers});
    stack.push_back({left, task.begin, split.mid, task.depth + 1, split.left_box, split.left_centers});
  }
  face_order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) face_order_[i] = prims[i].face;
}

bool FaceBvh::intersect_face(Index f, const Vec3& origin, const Vec3& direction, double t_min, double t_max,
                             bool both_sided, RayHit& hit) const {
  const Vec3& normal = mesh_->face_normal(f);
  const double facing = glm::dot(direction, normal);
  if (normal == Vec3(0.0) || facing == 0.0) return false;
  if (!both_sided && facing > 0.0) return false;
  const auto verts = mesh_->face(f);
  const Vec3& p0 = mesh_->position(verts[0]);
  const Vec3 to_origin = origin - p0;
  int winding = 0;
  double t_hit = 0.0;
  for (std::size_t i = 1; i + 1 < verts.size(); ++i) {
    // Moller-Trumbore, accepting either orientation; edges are inclusive so
    // that a ray through a shared edge or fan diagonal is not lost.
    const Vec3 e1 = mesh_->position(verts[i]) - p0;
    const Vec3 e2 = mesh_->position(verts[i + 1]) - p0;
    const Vec3 pvec = glm::cross(direction, e2);
    const double det = glm::dot(e1, pvec);
    if (det == 0.0) continue;
    const double inv_det = 1.0 / det;
    const double u = glm::dot(to_origin, pvec) * inv_det;
    if (u < 0.0 || u > 1.0) continue;
    const Vec3 qvec = glm::cross(to_origin, e1);
    const double v = glm::dot(direction, qvec) * inv_det;
    if (v < 0.0 || u + v > 1.0) continue;
    const double t = glm::dot(e2, qvec) * inv_det;
    if (!(t >= t_min && t <= t_max)) continue;
    if (verts.size() == 3) {
      winding = 1;
    } else {
      winding += glm::dot(glm::cross(e1, e2), normal) >= 0.0 ? 1 : -1;
    }
    t_hit = t;
  }
  if (winding == 0) return false;
  hit.face = f;
  hit.t = t_hit;
  hit.point = origin + t_hit * direction;
  hit.front = facing < 0.0;
  return true;
}

template <class OnHit>
void FaceBvh::traverse(const Vec3& origin, const Vec3& direction, double t_min, double& t_max, bool both_sided,
                       OnHit&& on_hit) const {
  if (nodes_.empty() || !(t_min <= t_max)) return;
  const Vec3 inv_dir = 1.0 / direction;
  std::array<std::uint32_t, kMaxDepth + 2> stack;
  std::size_t top = 0;
  if (box_entry(nodes_[0].box, origin, inv_dir, t_min, t_max) == kMiss) return;
  stack[top++] = 0;
  RayHit hit;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (node.count > 0) {
      for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
        if (intersect_face(face_order_[i], origin, direction, t_min, t_max, both_sided, hit)) on_hit(hit);
      continue;
    }
    // Visit the nearer child first so that nearest-hit queries shrink t_max early.
    const double t_left = box_entry(nodes_[node.first].box, origin, inv_dir, t_min, t_max);
    const double t_right = box_entry(nodes_[node.first + 1].box, origin, inv_dir, t_min, t_max);
    const bool left_first = t_left <= t_right;
    const double t_near = left_first ? t_left : t_right, t_far = left_first ? t_right : t_left;
    const std::uint32_t near_child = left_first ? node.first : node.first + 1;
    // A missed box reports +inf, which must not pass for "within t_max = inf".
    if (t_far <= t_max && t_far != kMiss) stack[top++] = near_child == node.first ? node.first + 1 : node.first;
    if (t_near <= t_max && t_near != kMiss) stack[top++] = near_child;
  }
}

std::optional<RayHit> FaceBvh::cast(const Vec3& origin, const Vec3& direction, const RayCastOptions& options) const {
  std::optional<RayHit> best;
  double t_max = options.t_max;
  traverse(origin, direction, options.t_min, t_max, options.both_sided, [&](const RayHit& hit) {
    if (!best || hit.t < best->t) {
      best = hit;
      t_max = hit.t;
    }
  });
  return best;
}

std::vector<RayHit> FaceBvh::cast_all(const Vec3& origin, const Vec3& direction, const RayCastOptions& options) const {
  std::vector<RayHit> hits;
  double t_max = options.t_max;
  traverse(origin, direction, options.t_min, t_max, options.both_sided,
           [&](const RayHit& hit) { hits.push_back(hit); });
  std::sort(hits.begin(), hits.end(), [](const RayHit& a, const RayHit& b) { return a.t < b.t || (a.t == b.t && a.face < b.face); });
  return hits;
}

std::vector<RayHit> FaceBvh::segment_hits(const Vec3& a, const Vec3& b, bool both_sided) const {
  RayCastOptions options;
  options.t_min = 0.0;
  options.t_max = 1.0;
  options.both_sided = both_sided;
  return cast_all(a, b - a, options);
}

}  // namespace tools
