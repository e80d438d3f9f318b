// Normal metadata of a component (section 3.2.2 of Yang & Tsai, Figure 5):
// the distinct face normals under an angular tolerance, and for each the faces
// that carry it and their vertex indices (the "reference table").
//
// The table is a value: it copies the face lists it describes, so it stays
// valid when the mesh it was built from is moved or destroyed (it can be
// stored next to a component in the database). It describes the mesh as it was
// at construction; rebuild it after editing the mesh.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "tools/polygon_mesh.hpp"

namespace tools {

/// Default angular tolerance for "the same normal": 0.5 degrees.
inline constexpr double kDefaultNormalToleranceRadians = 0.5 * 3.14159265358979323846 / 180.0;

/// Face normal used by the metadata: the mesh's stored normal when it is a
/// finite unit vector, otherwise Newell's normal ("computed where missing").
/// (0,0,0) for a degenerate face (zero area, or non-finite coordinates).
[[nodiscard]] Vec3 metadata_face_normal(const PolygonMesh& mesh, PolygonMesh::Index face);

/// Whether n is a finite unit vector (to 1e-6 in squared length): a stored
/// normal that metadata_face_normal takes as it is.
[[nodiscard]] bool is_unit_normal(const Vec3& n);

class NormalTable {
 public:
  using Index = PolygonMesh::Index;
  static constexpr Index kNone = ~Index(0);

  /// Groups faces greedily in face order: a face joins the lowest-numbered
  /// entry whose representative normal is within the tolerance of its own,
  /// else starts a new entry with its normal as representative. Representatives
  /// never drift, so every face of an entry is within the tolerance of it
  /// (two faces of one entry are at most twice the tolerance apart).
  /// Degenerate faces (see metadata_face_normal) go in no entry.
  /// Runs in O(faces + corners) expected time.
  /// \pre tolerance_radians in (0, pi/4].
  /// \throw std::invalid_argument when the tolerance is outside that range or not finite.
  explicit NormalTable(const PolygonMesh& mesh, double tolerance_radians = kDefaultNormalToleranceRadians);

  /// The paper's "total number of normals in a component".
  [[nodiscard]] std::size_t distinct_count() const { return entry_normal_.size(); }
  /// Representative direction of entry e (unit): the normal of its first face. \pre e < distinct_count()
  [[nodiscard]] const Vec3& normal(Index e) const { return entry_normal_[e]; }
  /// Faces with entry e, ascending. \pre e < distinct_count()
  [[nodiscard]] std::span<const Index> faces(Index e) const {
    return {entry_faces_.data() + entry_face_start_[e], entry_face_start_[e + 1] - entry_face_start_[e]};
  }
  [[nodiscard]] std::size_t face_count() const { return entry_of_face_.size(); }
  /// Number of faces left out as degenerate.
  [[nodiscard]] std::size_t degenerate_face_count() const { return degenerate_faces_; }
  /// Entry index of face f, or kNone for a degenerate face. \pre f < face_count()
  [[nodiscard]] Index entry_of_face(Index f) const { return entry_of_face_[f]; }
  /// Unit normal of face f as the table saw it ((0,0,0) when degenerate). \pre f < face_count()
  [[nodiscard]] const Vec3& face_normal(Index f) const { return face_normal_[f]; }
  /// Entry whose representative is within the tolerance of direction n (any
  /// length), the lowest-numbered one when several are; kNone when none is or
  /// n is zero or not finite. O(1) expected: a hash grid over the unit sphere.
  [[nodiscard]] Index find(const Vec3& n) const;
  /// One distinct normal with its faces, as a value.
  struct Entry {
    Vec3 normal;
    std::vector<Index> faces;
  };
  /// Every entry with copies of its faces (built on each call; in loops over
  /// a large table prefer normal(e) and faces(e), which copy nothing).
  [[nodiscard]] std::vector<Entry> entries() const;
  /// Vertex indices of face f as they were at construction. \pre f < face_count()
  [[nodiscard]] std::span<const Index> face_vertices(Index f) const {
    return {face_vertices_.data() + face_start_[f], face_start_[f + 1] - face_start_[f]};
  }
  /// Vertex indices of every face with entry e, face by face in the order of
  /// faces(e) (the paper's reference table row). \pre e < distinct_count()
  [[nodiscard]] std::vector<std::vector<Index>> vertex_indices(Index e) const;
  /// Distinct vertices of the faces with entry e, ascending. \pre e < distinct_count()
  [[nodiscard]] std::vector<Index> distinct_vertices(Index e) const;
  [[nodiscard]] double tolerance() const { return tolerance_; }

 private:
  // The grid: cubic cells over the unit sphere's bounding box, each listing
  // every entry whose tolerance ball reaches into it, so that a query reads
  // a single cell. Cells are stored in bricks of 4x4x4 found by a hash on the
  // brick: normals of neighbouring faces mostly share a brick and its cache
  // lines, and the last brick used is remembered while building.
  struct BrickSlot {
    std::uint32_t key;
    Index brick;
  };
  struct GridNode {
    Index entry;
    Index next;  // next node of the same cell (entries descending)
  };
  struct CellRef {
    std::uint32_t brick_key;
    std::uint32_t cell;  // within the brick, 0..63
  };
  [[nodiscard]] CellRef cell_of(double x, double y, double z) const;
  [[nodiscard]] Index find_brick(std::uint32_t key) const;
  Index find_or_add_brick(std::uint32_t key);
  [[nodiscard]] Index lowest_match(Index first_node, const Vec3& n) const;
  [[nodiscard]] Index find_unit(const Vec3& n) const;
  void insert_into_grid(Index entry);

  double tolerance_;
  double cos_tolerance_;
  double cell_size_;
  double inverse_cell_size_;
  double chord_;  // distance between unit vectors the tolerance apart (with slack)
  std::vector<Index> entry_face_start_{0};  // faces of entry e: entry_faces_[start[e], start[e+1])
  std::vector<Index> entry_faces_;
  std::vector<Index> entry_of_face_;
  std::vector<Vec3> face_normal_;
  std::size_t degenerate_faces_ = 0;
  std::vector<Index> face_start_;
  std::vector<Index> face_vertices_;
  std::vector<BrickSlot> brick_slots_;  // open addressing, power-of-two size, load at most 1/2
  std::vector<Index> cell_first_node_;  // 64 cells per brick
  std::vector<GridNode> grid_nodes_;
  std::uint32_t last_brick_key_ = ~std::uint32_t(0);  // while building
  Index last_brick_ = kNone;
  std::vector<Vec3> entry_normal_;  // representatives
};

}  // namespace tools
