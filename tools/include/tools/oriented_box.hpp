// Oriented bounding box of a point set, and R(S), its diagonal: the size the
// 3D Collage patches are measured against (Gal et al., section 5: "R(S) is
// the diagonal length of the oriented bounding box of S").
//
// CGAL's optimal_bounding_box (Chang, Gorissen and Melchior's optimisation
// over rotations, started from the convex hull's extreme points) finds a box
// of near-minimal volume. Its optimiser is random: a fixed seed is passed, so
// the box is the same on every run. It stays in the .cpp (with Eigen), so
// nothing that includes this header pays CGAL's compile time.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "tools/polygon_mesh.hpp"

namespace tools {

struct OrientedBox {
  Vec3 center{0.0};
  /// Unit axes, a right-handed orthonormal frame.
  std::array<Vec3, 3> axes{Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  Vec3 half_extents{0.0};  ///< along each axis

  [[nodiscard]] double diagonal() const;
  /// The eight corners (axis signs counted in binary: bit i set = + along axes[i]).
  [[nodiscard]] std::array<Vec3, 8> corners() const;
};

/// Near-minimal-volume box around the points. Fewer than 4 points, or points
/// that are all on one plane, get the axis-aligned box (CGAL's optimiser needs a volume).
/// \throw std::invalid_argument on an empty set or a non-finite coordinate.
[[nodiscard]] OrientedBox oriented_bounding_box(std::span<const Vec3> points, std::uint32_t seed = 1);

/// Same, for the mesh's vertices.
[[nodiscard]] OrientedBox oriented_bounding_box(const PolygonMesh& mesh, std::uint32_t seed = 1);

}  // namespace tools
