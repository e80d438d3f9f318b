// Attachable faces of a master-slave pair (section 3.3.2 of Yang & Tsai).
//
// The centroid line joins the two components' vertex centroids (the average
// of their vertices, in world space). Where it leaves the master towards the
// slave, it crosses one of the master's polygons; where it leaves the slave
// towards the master, one of the slave's. Each such polygon is grown across
// edge-adjacent polygons with the same normal and plane into a planar region:
// the attachable face, which may be non-convex and may have holes.
//
// "Leaves towards the other" decides between the several crossings a line
// makes with a non-convex component: of the crossings whose face normal
// points along the line towards the other component (exits), the one nearest
// the other component's centroid wins. When the slave's centroid lies inside
// the master (the exit is past it) the first exit beyond it is taken.
//
// When the line leaves through no face (a U-shaped component whose centroid
// lies in the gap, or a line through a hole), two fallbacks follow in turn:
//  1. the first face the line hits front-on coming from the other centroid
//     and continuing past this component's centroid (the bottom of the U's
//     notch: where a block slid along the line would land);
//  2. the planar region whose centroid is nearest the centroid line among
//     those whose normal is within 60 degrees of the line's direction towards
//     the other component (any facing it, if none is), ties to the one nearer
//     the other centroid. That costs one pass over the regions; the other
//     cases cost a ray cast.
//
// Before all that, faces the slave is held against win (beyond the paper:
// its centroid line picks wrong faces for components of several pieces, such
// as a central section cut through a building and its tower, whose centroid
// lies between them). A master and a slave region are in contact when their
// normals are opposed within kContactMaxAngleRadians, the slave face's
// centroid lies within kContactMaxGap of the smaller face's diameter of the
// master face's plane (either side), and their outlines' bounding rectangles
// in that plane overlap by at least kContactMinOverlap of the smaller
// rectangle (a thin cap held against a wall counts). Of such pairs the one
// with the smallest gap wins (the face it is held against, not one behind
// it), then the one overlapping most by intersection over union (faces of
// about one size in about one place), then the one whose centroids are
// nearer along the plane, then the lowest region numbers. The pairs are
// found by walking both components' region trees (RegionTree, built once)
// together, so only regions near each other and facing each other are
// measured (docs/performance.md has what that costs). So a
// part put back where it was cut from snaps onto the cap it was cut from
// and stays put, and a part held just over a face snaps onto that face.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "tools/edge_topology.hpp"
#include "tools/planar_regions.hpp"
#include "tools/polygon_mesh.hpp"
#include "tools/ray_cast.hpp"
#include "tools/transform.hpp"

namespace tools {

/// Contact (see the header comment): normals opposed within 5 degrees ...
inline constexpr double kContactMaxAngleRadians = 5.0 * 3.14159265358979323846 / 180.0;
/// ... and the slave face within a quarter of the smaller face's diameter of the master face's plane.
inline constexpr double kContactMaxGap = 0.25;
/// ... and their outlines' bounding rectangles in the plane overlapping by this much of the smaller one.
inline constexpr double kContactMinOverlap = 0.25;

/// A component's planar regions arranged for the search for faces held
/// against another component's: a binary tree of boxes in the component's
/// own frame, built once, that splits regions by the direction they face
/// first (faces in contact face each other) and by where they are below that.
/// A region's reach is where the centroid of another component's region
/// could lie and touch it, but for that region's own share: its centroid
/// plus, along each axis, its radius times the sine of the axis's angle to
/// its normal (a floor reaches out sideways, not up).
struct RegionTree {
  struct Node {
    Aabb normals;              ///< of its regions' unit normals
    Aabb centroids;            ///< of its regions' centroids
    Aabb reach;                ///< the union of its regions' reaches
    Vec3 largest_reach{0.0};   ///< per axis, the largest reach of one of its regions about its centroid
    double largest_radius = 0.0;
    std::uint32_t begin = 0, end = 0;  ///< its regions: entries[begin, end)
    std::uint32_t first_child = 0;     ///< the two children are first_child and first_child + 1; 0 for a leaf
  };
  /// A region with an outline, as the search reads it.
  struct Entry {
    Vec3 centroid, normal;
    Vec3 reach;     ///< per axis, about the centroid
    double radius;  ///< of its outer outline about its centroid
    PolygonMesh::Index region;
  };
  std::vector<Node> nodes;      ///< the root first; none when no region has an outline
  std::vector<Entry> entries;   ///< leaf by leaf: node n holds entries[n.begin, n.end)
};

/// What snapping needs of a component, built once (O(n log n)) and reused for
/// every snap and every mouse move: the BVH, the edge adjacency, the planar
/// regions with their outlines, and the vertex centroid. It keeps a pointer
/// to the mesh, which must outlive it and keep its geometry (rebuild after edits).
struct SnapComponent {
  using Index = PolygonMesh::Index;
  static constexpr Index kNoRegion = ~Index(0);

  const PolygonMesh* mesh = nullptr;
  Transform transform;                 ///< current placement in the world; set freely
  FaceBvh bvh;
  EdgeTopology topology;
  Vec3 local_centroid{0.0};            ///< vertex average, local frame
  PlanarRegionSet regions;            ///< local frame
  std::vector<Index> region_of_face;   ///< kNoRegion for degenerate faces
  /// Per region, its boundary loops as positions with collinear vertices
  /// removed (outer first, counter-clockwise seen from the normal; holes clockwise).
  std::vector<std::vector<std::vector<Vec3>>> region_outlines;
  RegionTree region_tree;
};

/// \throw std::invalid_argument when the mesh has no faces, has a non-finite
///        coordinate, or the region options are out of range.
[[nodiscard]] SnapComponent make_snap_component(const PolygonMesh& mesh, const Transform& transform = {},
                                                const PlanarRegionOptions& regions = {});

/// One side's attachable face, in world space except `region`.
struct AttachableFace {
  /// Index into the component's `regions` (faces and vertex loops, local frame).
  PolygonMesh::Index region = 0;
  Vec3 normal{0.0};             ///< unit, pointing out of the component
  Vec3 centroid{0.0};           ///< area-weighted
  double area = 0.0;
  /// Boundary loops (outer first, counter-clockwise seen from `normal`, then
  /// holes, clockwise) with collinear vertices removed.
  std::vector<std::vector<Vec3>> boundary;
  double diameter = 0.0;        ///< bounding-box diagonal of the boundary
  PolygonMesh::Index seed_face = 0;
  Vec3 hit_point{0.0};          ///< where the centroid line crosses the seed face (the face centroid for nearest_facing and contact)
  /// How the seed face was found; see the header comment.
  enum class Source { exit_hit, entry_hit, nearest_facing, contact } source = Source::exit_hit;
};

struct AttachableFaces {
  AttachableFace master, slave;
  Vec3 master_centroid{0.0}, slave_centroid{0.0};  ///< the centroid line's ends, world
};

/// Finds both attachable faces with the components placed at the given transforms.
/// \throw std::invalid_argument when a transform has NaN or infinite values, a
///        scale that is not positive or a non-unit quaternion; and, when no
///        faces are in contact, when the two centroids coincide (no line) or
///        a component has no face facing the other (e.g. an open surface facing away).
[[nodiscard]] AttachableFaces find_attachable_faces(const SnapComponent& master, const Transform& master_transform,
                                                    const SnapComponent& slave, const Transform& slave_transform);

/// Same, at the components' own transforms.
[[nodiscard]] inline AttachableFaces find_attachable_faces(const SnapComponent& master, const SnapComponent& slave) {
  return find_attachable_faces(master, master.transform, slave, slave.transform);
}

/// The attachable face of `self` towards a point `toward` (world), with `self`
/// placed at `placement`. Building block of find_attachable_faces.
/// \throw std::invalid_argument as find_attachable_faces.
[[nodiscard]] AttachableFace find_attachable_face(const SnapComponent& self, const Transform& placement,
                                                  const Vec3& toward);

}  // namespace tools
