// Small facts about 2D polygons (closed loops of points), shared by the cut
// caps, snapping and the built-in buildings.
#pragma once

#include <span>

#include "tools/polygon_mesh.hpp"

namespace tools {

/// Shoelace area of the closed loop: positive when counter-clockwise.
[[nodiscard]] inline double signed_area(std::span<const Vec2> loop) {
  double a = 0.0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2& p = loop[i];
    const Vec2& q = loop[(i + 1) % loop.size()];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

}  // namespace tools
