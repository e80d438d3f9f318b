// The point of a triangle (or segment) nearest to a given point, and the face
// of a mesh nearest to a point: how commands name a face by a position on it
// (face indices change with every edit, positions do not).
#pragma once

#include "tools/polygon_mesh.hpp"

namespace tools {

/// The point of segment ab nearest to p (a when a == b). \pre finite coordinates.
[[nodiscard]] Vec3 closest_point_on_segment(const Vec3& p, const Vec3& a, const Vec3& b);

/// The point of triangle abc (its interior and edges) nearest to p, by the
/// triangle's Voronoi regions (Ericson, Real-Time Collision Detection,
/// 5.1.5): exact but for rounding, no iteration. A degenerate triangle (zero
/// area: repeated or collinear corners) is the union of its edges, and the
/// nearest point of those is returned.
/// \pre finite coordinates.
[[nodiscard]] Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

struct FaceAtPoint {
  PolygonMesh::Index face = 0;
  double distance = 0.0;  ///< from the point to the face
};

/// The face of `mesh` nearest to `point`: the exact point-to-triangle
/// distance over the faces' triangulation (triangulate), so a non-convex
/// face is measured by its own area, not its hull. On a tie the lower face
/// index wins. O(corners).
/// \throw std::invalid_argument for a mesh without faces.
[[nodiscard]] FaceAtPoint face_at_point(const PolygonMesh& mesh, const Vec3& point);

}  // namespace tools
