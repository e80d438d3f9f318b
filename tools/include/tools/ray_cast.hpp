// Ray casting against the faces of a polygon mesh through a bounding volume
// hierarchy (BVH) over faces.
//
// Built once per component (binned surface-area heuristic, O(n log n)); a
// query visits O(log n) nodes for a typical ray. Faces stay polygons: a hit
// is tested against the fan of triangles from the face's first vertex, each
// counted with the sign of its orientation relative to the face normal, so
// that the count is the winding number and non-convex faces (whose fans
// overlap outside the polygon) are hit only where the polygon is.
//
// The ray is p(t) = origin + t * direction; direction need not be unit
// length, and t is measured in units of it. That lets a caller cast a world
// ray in a component's local frame (transforming origin and direction, not
// normalising) and compare the t of hits across components directly.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "tools/polygon_mesh.hpp"

namespace tools {

struct RayHit {
  PolygonMesh::Index face = 0;
  double t = 0.0;   ///< ray parameter of the hit
  Vec3 point{0.0};  ///< origin + t * direction
  /// True when the ray meets the face from its front (against its normal).
  bool front = true;
};

struct RayCastOptions {
  double t_min = 0.0;
  double t_max = std::numeric_limits<double>::infinity();
  /// Hit faces seen from behind as well as from the front. The snapping code
  /// needs both: the centroid line leaves a component through faces it sees
  /// from behind.
  bool both_sided = true;
};

/// BVH over the faces of one mesh. It keeps a pointer to the mesh: the mesh
/// must outlive it and must not change geometry (rebuild after edits).
class FaceBvh {
 public:
  using Index = PolygonMesh::Index;

  FaceBvh() = default;
  /// \throw std::invalid_argument when a vertex coordinate is NaN, infinite or
  ///        beyond +-1e30 (the message names the vertex). An empty mesh gives an empty BVH.
  explicit FaceBvh(const PolygonMesh& mesh);

  /// Nearest hit with t in [t_min, t_max], if any.
  [[nodiscard]] std::optional<RayHit> cast(const Vec3& origin, const Vec3& direction,
                                           const RayCastOptions& options = {}) const;
  /// Every face hit with t in [t_min, t_max], one hit per face, sorted by t.
  [[nodiscard]] std::vector<RayHit> cast_all(const Vec3& origin, const Vec3& direction,
                                             const RayCastOptions& options = {}) const;
  /// Every face crossing the segment [a, b], sorted from a to b (t in [0, 1]).
  [[nodiscard]] std::vector<RayHit> segment_hits(const Vec3& a, const Vec3& b, bool both_sided = true) const;

  [[nodiscard]] const PolygonMesh* mesh() const { return mesh_; }
  [[nodiscard]] bool empty() const { return nodes_.empty(); }
  [[nodiscard]] std::size_t node_count() const { return nodes_.size(); }
  [[nodiscard]] int depth() const { return depth_; }
  [[nodiscard]] Aabb bounds() const { return nodes_.empty() ? Aabb{} : nodes_[0].box; }

  /// Deepest tree a build produces: past kMaxSahDepth levels nodes are split
  /// at the median, which halves them, so depth <= kMaxSahDepth + 32.
  static constexpr int kMaxSahDepth = 48;
  static constexpr int kMaxDepth = kMaxSahDepth + 34;

 private:
  struct Node {
    Aabb box;
    // Inner node: children at `first` and `first + 1`, count == 0.
    // Leaf: faces face_order_[first .. first + count).
    std::uint32_t first = 0;
    std::uint32_t count = 0;
  };

  template <class OnHit>
  void traverse(const Vec3& origin, const Vec3& direction, double t_min, double& t_max, bool both_sided,
                OnHit&& on_hit) const;
  [[nodiscard]] bool intersect_face(Index f, const Vec3& origin, const Vec3& direction, double t_min, double t_max,
                                    bool both_sided, RayHit& hit) const;

  const PolygonMesh* mesh_ = nullptr;
  std::vector<Node> nodes_;
  std::vector<Index> face_order_;
  int depth_ = 0;
};

}  // namespace tools
