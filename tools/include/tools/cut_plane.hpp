// The plane a model is cut with (an infinite plane, or a rectangle of it),
// and the axes it is seen in.
//
// One rule gives a plane its "up" when none is stated, everywhere a plane
// needs axes: the cut's caps (their texture coordinates), a cut file's
// bounded plane without an "up", and the outline the Segment window draws.
// Up is world up (+y) seen in the plane, except on a plane within about 26
// degrees of level (|n.y| > 0.9 for the unit normal n), where +y is nearly
// the normal itself: there it is world -z. So right = up x n is +x both on
// an upright plane facing +z and on a level one facing +y, the way a front
// and a top view show a building.
#pragma once

#include <optional>

#include <glm/geometric.hpp>

#include "tools/polygon_mesh.hpp"

namespace tools {

/// A bounded cutting plane: a rectangle centred on CutPlane::point.
/// Its axes are `up` projected into the plane (height direction) and
/// right = normalize(cross(up, normal)) (width direction).
struct CutRectangle {
  Vec3 up{0.0, 1.0, 0.0};
  double half_width = 1.0;   ///< along right
  double half_height = 1.0;  ///< along up
};

/// The cutting plane. The front side is the half-space the normal points into.
struct CutPlane {
  Vec3 point{0.0};
  Vec3 normal{0.0, 1.0, 0.0};
  /// Empty: the plane is infinite and cuts everything it meets.
  std::optional<CutRectangle> rectangle;
};

/// The up direction of a plane with normal `normal` when none is stated (the
/// rule at the top of this file): +y, or -z where |n.y| > 0.9 for the unit
/// normal n. Not yet projected into the plane; never within 25 degrees of
/// the normal, so projecting it is well conditioned.
/// \pre `normal` non-zero and finite (its length does not matter).
[[nodiscard]] inline Vec3 default_plane_up(const Vec3& normal) {
  const double y = normal.y / glm::length(normal);
  return y > 0.9 || y < -0.9 ? Vec3(0.0, 0.0, -1.0) : Vec3(0.0, 1.0, 0.0);
}

/// A plane's orthonormal axes: `normal` its unit normal, `up` the
/// rectangle's up (or default_plane_up) projected into the plane, and
/// right = up x normal, so (right, up, normal) is right-handed and
/// counter-clockwise in (right, up) coordinates means a normal along +normal.
struct PlaneAxes {
  Vec3 origin{0.0};  ///< the plane's point
  Vec3 normal{0.0, 1.0, 0.0};
  Vec3 right{1.0, 0.0, 0.0};
  Vec3 up{0.0, 0.0, -1.0};
  /// Coordinates of p's projection along (right, up), from the origin.
  [[nodiscard]] Vec2 to_2d(const Vec3& p) const {
    const Vec3 d = p - origin;
    return {glm::dot(d, right), glm::dot(d, up)};
  }
  /// The point of the plane with coordinates q.
  [[nodiscard]] Vec3 to_3d(const Vec2& q) const { return origin + q.x * right + q.y * up; }
};

/// The axes of `plane` (see PlaneAxes).
/// \pre plane.point finite; plane.normal non-zero and finite; a rectangle
///      has positive finite half extents and an up direction whose part
///      across the normal is more than 1e-9 of its length.
/// \throw std::invalid_argument naming the broken precondition.
[[nodiscard]] PlaneAxes plane_axes(const CutPlane& plane);

}  // namespace tools
