// Private to tools: the one place CGAL's 2D booleans are used for snapping,
// kept behind a plain interface so that only polygon_overlap.cpp pays CGAL's
// compile time.
#pragma once

#include <optional>
#include <vector>

#include "tools/polygon_mesh.hpp"

namespace tools::detail {

/// Area of the intersection of two polygons with holes, each given as loops
/// (any orientation; the loop of largest area is the outer boundary, the
/// others holes inside it), computed exactly (EPECK) and rounded once.
/// Returns nothing when a loop is not a simple polygon.
[[nodiscard]] std::optional<double> intersection_area(const std::vector<std::vector<Vec2>>& a,
                                                      const std::vector<std::vector<Vec2>>& b);

}  // namespace tools::detail
