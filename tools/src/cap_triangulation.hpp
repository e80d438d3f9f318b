// Private to tools: the exact 2D triangulation behind cut caps. Kept apart so
// CGAL is compiled in this one translation unit only.
#pragma once

#include <array>
#include <cstdint>
#include <memory_resource>
#include <vector>

#include <span>

#include "tools/polygon_mesh.hpp"

namespace tools::detail {

using Index = PolygonMesh::Index;

/// One closed loop of mesh vertex ids and their coordinates in the plane.
/// (pmr vectors: the cut builds its loops in its arena.)
struct CapLoop {
  std::pmr::vector<Index> vertices;
  std::pmr::vector<Vec2> points;  ///< same length as vertices
  /// Set by a caller that knows no vertex comes twice (a loop walked until
  /// its first repeat); otherwise the caps check.
  bool distinct_vertices = false;
};

/// Cap polygons for a set of loops lying in one plane.
struct CapFaces {
  /// Arrays from `memory` (the cut's arena).
  explicit CapFaces(std::pmr::memory_resource* memory = std::pmr::get_default_resource())
      : corners(memory), face_start(1, 0, memory), face_loop(memory), new_points(memory) {}

  std::pmr::vector<Index> corners;  ///< vertex ids, faces back to back
  std::pmr::vector<std::uint32_t> face_start;
  std::pmr::vector<std::uint32_t> face_loop;  ///< per face: a loop bounding its region (for the material)
  /// Points where loops crossed and the triangulation had to add a vertex;
  /// their ids are first_new_id, first_new_id + 1, ...
  std::pmr::vector<Vec2> new_points;
  std::size_t regions = 0;
  /// Points merged with another loop's point, or splitting another loop's edge.
  std::size_t touching_points = 0;
};

/// Fills the area the oriented loops wind around (nonzero winding number:
/// for consistently oriented loops, the even/odd nesting by containment).
/// Faces run the way the loops around them do. A region bounded by one simple
/// loop becomes that loop as one polygon, other regions triangles.
/// Scratch arrays come from `scratch` (the cut's arena).
CapFaces triangulate_caps(std::span<const CapLoop> loops, Index first_new_id,
                          std::pmr::memory_resource* scratch = std::pmr::get_default_resource());

/// Triangulates one simple polygon (e.g. a non-convex face the plane crosses
/// several times), as index triples into `points`. Empty if it is not simple.
std::vector<std::array<std::uint32_t, 3>> triangulate_polygon(const std::vector<Vec2>& points);

}  // namespace tools::detail
