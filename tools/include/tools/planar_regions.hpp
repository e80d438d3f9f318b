// Planar regions: maximal edge-connected sets of faces that share one normal
// (and one plane). They are what attachable faces are grown from (snapping,
// section 3.3.2 of the paper) and what a deformable face is (Bezier
// deformation, section 3.3.3).
#pragma once

#include <vector>

#include "tools/edge_topology.hpp"
#include "tools/normal_table.hpp"
#include "tools/polygon_mesh.hpp"

namespace tools {

struct PlanarRegion {
  using Index = PolygonMesh::Index;
  std::vector<Index> faces;  ///< sorted ascending
  Vec3 normal{0.0};          ///< unit, area-weighted mean of the faces' normals
  Vec3 centroid{0.0};        ///< area-weighted centroid of the region (lies in its plane)
  double area = 0.0;
  /// Boundary of the region as closed vertex loops (each vertex once per
  /// visit, no repeated first vertex), traced along the region-boundary edges
  /// in the faces' own direction, so the region is always on the left seen
  /// from the normal: the first loop is the outer one and runs
  /// counter-clockwise; the others are holes and run clockwise. Holes follow
  /// in decreasing area. Collinear vertices are kept.
  /// Where the region touches itself at a vertex (two of its faces meet only
  /// there, across a gap), the loop passes through that vertex twice, keeping
  /// the region's corners there apart: loops may touch but never cross.
  std::vector<std::vector<Index>> boundary_loops;
  /// Chains of boundary edges that could not be closed into a loop of at least
  /// three vertices (e.g. a dangling edge of a non-manifold configuration).
  /// They are left out of boundary_loops; 0 for any region of a manifold mesh.
  std::size_t dropped_boundary_chains = 0;
};

struct PlanarRegionOptions {
  /// A face joins when its normal is within this angle of the seed face's
  /// normal (compared with the seed, not the neighbour, so a gently curved
  /// surface does not creep into one region).
  double normal_tolerance_radians = kDefaultNormalToleranceRadians;
  /// Every vertex of a joining face must lie within this distance of the seed
  /// face's plane, as a fraction of the mesh bounding-box diagonal. The
  /// default passes the rounding of float source files (about 1e-7 of the
  /// coordinates) but stops faces that are merely near-parallel: a crease of
  /// 0.2 degrees across a face of a tenth of the model's size exceeds it.
  double plane_offset_tolerance = 1e-5;
};

/// Grows the planar region containing face `seed` across edges (manifold or
/// not) to neighbours with the same normal and plane. Degenerate faces (zero
/// area, see metadata_face_normal) never join. O(size of the region and its
/// neighbourhood) plus O(faces) for scratch marks.
/// \pre topo == build_edge_topology(mesh)
/// \throw std::out_of_range when seed >= mesh.face_count()
/// \throw std::invalid_argument when the seed face is degenerate, or the options are out of range
///        (normal tolerance outside (0, pi/4], negative plane offset tolerance)
[[nodiscard]] PlanarRegion grow_planar_region(const PolygonMesh& mesh, const EdgeTopology& topo, PlanarRegion::Index seed,
                                              const PlanarRegionOptions& options = {});

/// Every planar region of the mesh; each non-degenerate face is in exactly one,
/// degenerate faces in none. Regions are seeded in face order. O(faces + corners).
/// \pre topo == build_edge_topology(mesh)
/// \throw std::invalid_argument when the options are out of range
[[nodiscard]] std::vector<PlanarRegion> find_planar_regions(const PolygonMesh& mesh, const EdgeTopology& topo,
                                                           const PlanarRegionOptions& options = {});

/// Region index of every face (NormalTable::kNone for faces in no region).
[[nodiscard]] std::vector<PlanarRegion::Index> region_of_faces(const std::vector<PlanarRegion>& regions,
                                                               std::size_t face_count);

}  // namespace tools
