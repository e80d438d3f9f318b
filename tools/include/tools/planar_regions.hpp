// Planar regions: maximal edge-connected sets of faces that share one normal
// (and one plane). They are what attachable faces are grown from (snapping)
// and what a deformable face is (Bezier deformation).
//
// IMPLEMENTED BY: tools/src/planar_regions.cpp (contract fixed here).
#pragma once

#include <vector>

#include "tools/edge_topology.hpp"
#include "tools/normal_table.hpp"
#include "tools/polygon_mesh.hpp"

namespace tools {

struct PlanarRegion {
  using Index = PolygonMesh::Index;
  std::vector<Index> faces;  ///< sorted ascending
  Vec3 normal;               ///< unit, area-weighted mean of the faces' normals
  Vec3 centroid;             ///< area-weighted centroid of the region
  double area = 0.0;
  /// Boundary of the region as closed vertex loops, oriented counter-clockwise
  /// seen from the normal; the first is the outer loop, the rest holes.
  std::vector<std::vector<Index>> boundary_loops;
};

struct PlanarRegionOptions {
  double normal_tolerance_radians = kDefaultNormalToleranceRadians;
  /// Neighbouring faces must also lie in the same plane: offset along the
  /// normal at most this fraction of the mesh bounding-box diagonal.
  double plane_offset_tolerance = 1e-6;
};

/// Grows the planar region containing face `seed` across edges to neighbours
/// with the same normal and plane. \pre seed < mesh.face_count()
[[nodiscard]] PlanarRegion grow_planar_region(const PolygonMesh& mesh, const EdgeTopology& topo, PlanarRegion::Index seed,
                                              const PlanarRegionOptions& options = {});

/// Every planar region of the mesh; each non-degenerate face is in exactly one.
[[nodiscard]] std::vector<PlanarRegion> find_planar_regions(const PolygonMesh& mesh, const EdgeTopology& topo,
                                                           const PlanarRegionOptions& options = {});

}  // namespace tools
