// Voxel grids for the 3D Collage score (Gal et al., section 3): which voxels
// a surface crosses, which are inside it, and the exact Euclidean distance
// from every voxel to the nearest surface voxel.
//
// Inside/outside is decided by a six-ray vote, chosen for real targets that
// are rarely closed (buildings without floors, open roofs, unwelded walls):
// from each voxel centre a ray runs to infinity along +X, -X, +Y, -Y, +Z and
// -Z; along each, the signed sum of surface crossings (+1 where the ray meets
// a face from its back, -1 from its front) is that ray's winding number, and
// a ray votes "inside" when it is not zero. The voxel is inside when at least
// four of the six vote so. For a closed, consistently oriented mesh every
// ray gives the exact winding number, so the vote is exact (self-crossing
// closed meshes included); a mesh with a hole loses the votes of the rays
// that leave through the hole, so a floorless building is still solid (five
// votes), while a point above an open roof is not. Not zero rather than
// positive, so that a mesh wound inside out is solid too. The crossings are
// rasterised once per axis along grid columns, so the cost is linear in
// voxels plus triangle-column overlaps, where a generalised winding number
// would cost voxels x triangles. Column centres are offset by a fixed
// irrational fraction of a cell so that a ray through a mesh edge or vertex
// (axis-aligned boxes on grid-aligned coordinates) is not counted twice.
//
// Distances: the Felzenszwalb-Huttenlocher lower-envelope transform, exact
// squared Euclidean distance in O(voxels), one axis at a time.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "tools/polygon_mesh.hpp"

namespace tools {

struct VoxelGrid {
  Vec3 origin{0.0};      ///< corner of voxel (0, 0, 0)
  double cell = 1.0;     ///< edge length of a voxel, > 0
  glm::ivec3 dims{0};    ///< voxels per axis

  [[nodiscard]] std::size_t count() const { return std::size_t(dims.x) * std::size_t(dims.y) * std::size_t(dims.z); }
  [[nodiscard]] std::size_t index(int i, int j, int k) const {
    return (std::size_t(k) * std::size_t(dims.y) + std::size_t(j)) * std::size_t(dims.x) + std::size_t(i);
  }
  [[nodiscard]] Vec3 centre(int i, int j, int k) const { return origin + (Vec3(i, j, k) + 0.5) * cell; }
  /// The voxel holding p, clamped into the grid; `outside` gets the distance from p to the grid's box (0 inside it).
  [[nodiscard]] glm::ivec3 locate(const Vec3& p, double* outside = nullptr) const;

  /// The grid around `box` grown by `margin` on every side, with `resolution` voxels along its longest side.
  /// \pre box not empty, resolution >= 2, margin >= 0.
  static VoxelGrid around(const Aabb& box, int resolution, double margin);
};

/// Voxels holding any of the points (1), others 0.
[[nodiscard]] std::vector<std::uint8_t> mark_points(const VoxelGrid& grid, const std::vector<Vec3>& points);

/// The six-ray vote (see the header comment) for every voxel centre: 1 inside, 0 outside.
[[nodiscard]] std::vector<std::uint8_t> inside_voxels(const PolygonMesh& mesh, const VoxelGrid& grid);

/// Squared distance, in voxels, from each voxel centre to the nearest marked
/// voxel centre (exact); +infinity everywhere when none is marked.
[[nodiscard]] std::vector<float> squared_distance_transform(const std::vector<std::uint8_t>& marked, const glm::ivec3& dims);

}  // namespace tools
