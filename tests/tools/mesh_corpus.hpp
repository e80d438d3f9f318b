// Generated test meshes with known geometry and topology, for any test or
// benchmark: closed solids (boxes, voxel buildings, towers with holes, tori,
// spheres, nested shells), open shells and non-manifold ones, plus checks of
// closure, manifoldness and orientation.
#pragma once

#include <cstdint>
#include <vector>

#include "tools/polygon_mesh.hpp"

namespace testcorpus {

using tools::PolygonMesh;
using tools::Vec3;

/// Axis-aligned box, 8 vertices and 6 outward quads.
PolygonMesh box(const Vec3& min, const Vec3& max);

/// Occupancy grid of unit cells, x fastest: cell (i, j, k) at index i + nx * (j + ny * k).
struct VoxelGrid {
  int nx = 0, ny = 0, nz = 0;
  std::vector<std::uint8_t> filled;
  VoxelGrid(int x, int y, int z) : nx(x), ny(y), nz(z), filled(std::size_t(x) * y * z, 0) {}
  void set(int i, int j, int k, bool on = true) { filled[i + std::size_t(nx) * (j + std::size_t(ny) * k)] = on; }
  [[nodiscard]] bool at(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && filled[i + std::size_t(nx) * (j + std::size_t(ny) * k)];
  }
  void fill(int i0, int j0, int k0, int i1, int j1, int k1);  ///< cells [i0, i1) x [j0, j1) x [k0, k1)
  [[nodiscard]] std::size_t count() const;
};

/// Boundary of the filled cells: one outward quad per exposed cell side,
/// welded at grid points; cell (i, j, k) spans origin + cell * [i, i+1] x ...
/// Closed and consistently oriented; manifold as long as no two cells touch
/// only along an edge or at a corner. Volume = count() * cell^3.
PolygonMesh voxel_mesh(const VoxelGrid& grid, double cell = 1.0, const Vec3& origin = Vec3(0.0));

/// A hollow square tower with a floor: outer n x n cells, walls one cell
/// thick, `height` cells tall, the bottom layer solid. y is up.
VoxelGrid tower_with_hole(int n, int height);

/// Two towers (w x w cells, heights h1 and h2) on a shared slab one cell
/// high, `gap` cells apart along x. Tower A starts at cell x = 0.
VoxelGrid two_towers(int w, int h1, int h2, int gap);

/// Polygonal torus around the y axis: `major` segments around, `minor`
/// around the tube, quads. Closed, manifold, outward.
PolygonMesh torus(double major_radius, double minor_radius, int major, int minor, const Vec3& centre = Vec3(0.0));

/// Latitude-longitude sphere: triangles at the poles, quads elsewhere.
PolygonMesh uv_sphere(double radius, int rings, int segments, const Vec3& centre = Vec3(0.0));

/// An outer box with a box-shaped cavity (inner shell facing inwards).
/// Volume = outer - inner.
PolygonMesh nested_shells(const Vec3& outer_min, const Vec3& outer_max, const Vec3& inner_min, const Vec3& inner_max);

/// A box without its top (+y) face: open, 4 boundary edges.
PolygonMesh open_box(const Vec3& min, const Vec3& max);

/// A box with a thin fin: one extra quad hinged on the box's vertical edge at
/// (max.x, max.z), sticking out along +x by `length`. That edge then has three
/// faces (non-manifold); the fin's outer edges are boundary.
PolygonMesh box_with_fin(const Vec3& min, const Vec3& max, double length);

/// A prism over `outline` (points (x, z)), extruded along y from 0 to
/// height, the outline itself being its bottom and top faces. Closed and
/// outward-facing for an outline running counter-clockwise in (x, z), as
/// comb_prism's does. The outline may be non-convex or cross itself (then
/// the solid intersects itself).
PolygonMesh prism(const std::vector<tools::Vec2>& outline, double height);

/// A prism over a comb-shaped polygon (`teeth` teeth along x, pointing +z),
/// extruded along y from 0 to height: its two big n-gon faces are non-convex
/// and a plane z = const through the teeth crosses each of them many times.
PolygonMesh comb_prism(int teeth, double height);

/// Every face split into a triangle fan (for convex faces).
PolygonMesh triangulated(const PolygonMesh& mesh);

/// Edge statistics over undirected edges.
struct EdgeCheck {
  std::size_t edges = 0;
  std::size_t boundary = 0;           ///< used by one face
  std::size_t non_manifold = 0;       ///< used by more than two faces
  std::size_t misoriented = 0;        ///< two faces using it in the same direction
  std::size_t degenerate_faces = 0;   ///< a face repeating a vertex
  [[nodiscard]] bool closed_manifold_oriented() const {
    return boundary == 0 && non_manifold == 0 && misoriented == 0 && degenerate_faces == 0;
  }
};
EdgeCheck check_edges(const PolygonMesh& mesh);

}  // namespace testcorpus
