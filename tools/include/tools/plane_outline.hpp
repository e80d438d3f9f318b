// The outline of a cutting plane, for drawing it over a model (the Segment
// window's preview): the rectangle it cuts in, and that rectangle as thin
// bars a renderer can show as a mesh.
#pragma once

#include <array>

#include "tools/cut_plane.hpp"
#include "tools/polygon_mesh.hpp"

namespace tools {

/// The four corners of the rectangle `plane` cuts in, counter-clockwise seen
/// from the front (against the normal): from (-right, -up) to (+right, -up),
/// (+right, +up) and (-right, +up), on the plane's axes (plane_axes). A
/// bounded plane's rectangle is its own; an infinite plane's is centred on
/// the projection of `box`'s centre into the plane and reaches as far along
/// each axis as `box` does, times `margin` (so a plane through a model is
/// drawn a little larger than the model).
/// \pre the plane meets plane_axes' preconditions; `box` not empty; margin > 0.
/// \throw std::invalid_argument on a bad plane (plane_axes) or an empty box.
[[nodiscard]] std::array<Vec3, 4> plane_outline(const CutPlane& plane, const Aabb& box, double margin = 1.1);

/// plane_outline's rectangle as four bars: closed boxes of square section
/// 2 * thickness by 2 * thickness, one along each side, each reaching
/// `thickness` past its corners (so the corners are filled), faces
/// outward-oriented, all of the mesh's one material `material`.
/// \pre as plane_outline; thickness > 0 and finite.
/// \throw std::invalid_argument as plane_outline, or on a bad thickness.
[[nodiscard]] PolygonMesh plane_outline_mesh(const CutPlane& plane, const Aabb& box, double thickness,
                                             const Material& material = {}, double margin = 1.1);

}  // namespace tools
