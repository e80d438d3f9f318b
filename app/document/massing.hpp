// A massing as an architect sketches one: boxes with typed sizes in metres
// ("a 30 x 12 m block, 18 m high, with a 6 m tower at one end"), as one mesh
// for the automatic collage's target. Overlapping boxes are kept as they
// are (the collage's inside test is a vote of rays, which overlaps do not
// confuse), so no boolean union is needed.
#pragma once

#include <string>
#include <vector>

#include "tools/polygon_mesh.hpp"

namespace app {

struct MassingBox {
  double width = 10.0, depth = 10.0, height = 10.0;  ///< along x, z and y, metres
  double x = 0.0, z = 0.0;                           ///< the box's corner of least x and z, on the ground
  double base = 0.0;                                  ///< height of its bottom above the ground
};

/// The boxes as closed quad meshes, faces outward, in one mesh.
/// \throw std::invalid_argument for no boxes or a size that is not positive and finite.
[[nodiscard]] tools::PolygonMesh massing_mesh(const std::vector<MassingBox>& boxes);

/// Parses "W x D x H [at X,Z[,BASE]]; ..." (metres), e.g. "30x12x18; 6x6x30 at 24,6".
/// \throw std::invalid_argument naming the box that does not read.
[[nodiscard]] std::vector<MassingBox> parse_massing(const std::string& text);

}  // namespace app
