// A cutting plane placed in a model's bounding box by fractions of it: how
// the Segment window's sliders place a cut (an axis, a position along it, a
// lean, and optionally a rectangle), so that the same settings cut any model
// in the same place relative to its size.
#pragma once

#include <array>

#include "tools/cut_plane.hpp"
#include "tools/polygon_mesh.hpp"

namespace tools {

struct BoxCut {
  int axis = 1;           ///< the plane's normal before it leans: 0 x, 1 y (a level cut), 2 z
  double position = 0.5;  ///< along `axis`, 0 at the box's low side, 1 at its high side
  bool bounded = false;   ///< a rectangle rather than the whole plane
  /// The rectangle's centre and half extents, as fractions of the box's
  /// extents along the other two axes, in x, y, z order (for a level cut,
  /// x then z). Its width runs along the first, its height (up) along the second.
  std::array<double, 2> centre{0.5, 0.5};
  std::array<double, 2> half_extent{0.25, 0.25};
  /// Degrees the plane leans from square across `axis`, turned about the
  /// first of the other two axes (x for a level cut, y for upright ones);
  /// the rectangle's up leans with it.
  double tilt_degrees = 0.0;
};

/// The plane `cut` describes in `box`: through the point at `position` along
/// the axis (the box's centre along the others, or the rectangle's centre),
/// its normal the axis turned by the tilt; a bounded cut's rectangle has its
/// up along the second other axis (turned by the tilt) and its half extents
/// the fractions times the box's size along the two other axes.
/// \pre 0 <= axis <= 2; `box` not empty. Fractions outside [0, 1] place the
///      plane outside the box, which is allowed.
/// \throw std::invalid_argument for an axis outside 0..2 or an empty box.
[[nodiscard]] CutPlane box_cut_plane(const Aabb& box, const BoxCut& cut);

}  // namespace tools
