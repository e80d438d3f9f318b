// Planar regions: maximal edge-connected sets of faces that share one normal
// (and one plane). They are what attachable faces are grown from (snapping,
// section 3.3.2 of the paper) and what a deformable face is (Bezier
// deformation, section 3.3.3).
#pragma once

#include <cstddef>
#include <span>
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
  double area = 0.0;  ///< sum of the faces' areas
  /// Boundary of the region as closed vertex loops (each vertex once per
  /// visit, no repeated first vertex), traced along the region-boundary edges
  /// in the faces' own direction, so the region is always on the left seen
  /// from the normal: the first loop is the outer one and runs
  /// counter-clockwise; the others are holes and run clockwise. Holes follow
  /// in decreasing area. Collinear vertices are kept.
  /// Where the region touches itself at a vertex (two of its faces meet only
  /// there, across a gap), the loop passes through that vertex twice, keeping
  /// the region's corners there apart: loops may touch but never cross.
  /// Faces stacked over the same vertices (coincident copies) each count:
  /// in the area, and with one loop per copy of their outline (k copies of a
  /// lone quad give k loops of its four corners, all counter-clockwise).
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

/// Every planar region of a mesh, stored flat: one array of faces and one of
/// loop vertices for all regions, however many there are (curved models have
/// one region per face, tens of thousands of them). regions[r] gives a view
/// with the members of PlanarRegion (faces and loops as spans into the set);
/// region(r) gives an owning copy. Views stay valid while the set lives.
class PlanarRegionSet {
 public:
  using Index = PolygonMesh::Index;

  /// Iterates a sequence that is indexed by position: yields seq[0], seq[1], ...
  template <class Seq, class Value>
  class IndexIterator {
   public:
    using value_type = Value;
    using difference_type = std::ptrdiff_t;
    IndexIterator() = default;
    IndexIterator(const Seq* seq, std::size_t i) : seq_(seq), i_(i) {}
    Value operator*() const { return (*seq_)[i_]; }
    IndexIterator& operator++() { ++i_; return *this; }
    IndexIterator operator++(int) { IndexIterator old = *this; ++i_; return old; }
    bool operator==(const IndexIterator& o) const { return i_ == o.i_; }
   private:
    const Seq* seq_ = nullptr;
    std::size_t i_ = 0;
  };

  /// The boundary loops of one region: loop i is a span of vertex indices.
  class Loops {
   public:
    using iterator = IndexIterator<Loops, std::span<const Index>>;
    Loops() = default;
    Loops(const Index* starts, const Index* vertices, std::size_t count)
        : starts_(starts), vertices_(vertices), count_(count) {}
    [[nodiscard]] std::size_t size() const { return count_; }
    [[nodiscard]] bool empty() const { return count_ == 0; }
    /// \pre i < size()
    [[nodiscard]] std::span<const Index> operator[](std::size_t i) const {
      return {vertices_ + starts_[i], starts_[i + 1] - starts_[i]};
    }
    [[nodiscard]] iterator begin() const { return {this, 0}; }
    [[nodiscard]] iterator end() const { return {this, count_}; }

   private:
    const Index* starts_ = nullptr;  // count_ + 1 offsets into vertices_
    const Index* vertices_ = nullptr;
    std::size_t count_ = 0;
  };

  /// One region of the set; members as in PlanarRegion.
  struct View {
    std::span<const Index> faces;
    Vec3 normal;
    Vec3 centroid;
    double area;
    Loops boundary_loops;
    std::size_t dropped_boundary_chains;
  };

  using iterator = IndexIterator<PlanarRegionSet, View>;

  [[nodiscard]] std::size_t size() const { return summaries_.size(); }
  [[nodiscard]] bool empty() const { return summaries_.empty(); }
  /// \pre r < size()
  [[nodiscard]] View operator[](std::size_t r) const;
  [[nodiscard]] iterator begin() const { return {this, 0}; }
  [[nodiscard]] iterator end() const { return {this, size()}; }
  /// Owning copy of region r. \pre r < size()
  [[nodiscard]] PlanarRegion region(std::size_t r) const;
  /// Region of face f, NormalTable::kNone for a degenerate face. \pre f < face count of the mesh
  [[nodiscard]] Index region_of_face(Index f) const { return region_of_face_[f]; }
  /// Region of every face (NormalTable::kNone for faces in no region).
  [[nodiscard]] const std::vector<Index>& region_of_faces() const { return region_of_face_; }

 private:
  friend class PlanarRegionSetBuilder;
  struct Summary {
    Vec3 normal{0.0};
    Vec3 centroid{0.0};
    double area = 0.0;
    std::size_t dropped_boundary_chains = 0;
  };
  std::vector<Summary> summaries_;
  std::vector<Index> face_start_{0};  // faces of region r: faces_[face_start_[r], face_start_[r+1])
  std::vector<Index> faces_;
  std::vector<Index> first_loop_{0};   // loops of region r: [first_loop_[r], first_loop_[r+1])
  std::vector<Index> loop_start_{0};   // vertices of loop l: loop_vertices_[loop_start_[l], loop_start_[l+1])
  std::vector<Index> loop_vertices_;
  std::vector<Index> region_of_face_;
};

/// Every planar region of the mesh; each non-degenerate face is in exactly one,
/// degenerate faces in none. Regions are seeded in face order. O(faces + corners)
/// while few regions meet at any one edge (coincident copies of a face, however
/// many, make one region).
/// \pre topo == build_edge_topology(mesh)
/// \throw std::invalid_argument when the options are out of range
[[nodiscard]] PlanarRegionSet find_planar_regions(const PolygonMesh& mesh, const EdgeTopology& topo,
                                                  const PlanarRegionOptions& options = {});

}  // namespace tools
