// Normal metadata of a component (section 3.2.2 of Yang & Tsai, Figure 5):
// the distinct face normals under an angular tolerance, and for each the faces
// that carry it and their vertex indices.
//
// IMPLEMENTED BY: tools/src/normal_table.cpp (contract fixed here so that
// snapping, deformation and the app can code against it in parallel).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "tools/polygon_mesh.hpp"

namespace tools {

/// Default angular tolerance for "the same normal": 0.5 degrees.
inline constexpr double kDefaultNormalToleranceRadians = 0.5 * 3.14159265358979323846 / 180.0;

class NormalTable {
 public:
  using Index = PolygonMesh::Index;
  static constexpr Index kNone = ~Index(0);

  /// One distinct normal: its representative direction (unit) and its faces.
  struct Entry {
    Vec3 normal;
    std::vector<Index> faces;
  };

  /// \pre tolerance_radians in (0, pi/4]. Degenerate faces (zero normal) go in no entry.
  /// Groups faces greedily: a face joins the first entry whose normal is within
  /// the tolerance of its own, else starts a new one.
  explicit NormalTable(const PolygonMesh& mesh, double tolerance_radians = kDefaultNormalToleranceRadians);

  [[nodiscard]] std::size_t distinct_count() const { return entries_.size(); }
  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }
  /// Entry index of face f, or kNone for a degenerate face.
  [[nodiscard]] Index entry_of_face(Index f) const { return entry_of_face_[f]; }
  /// Entry whose normal is within the tolerance of n, or kNone. O(1) expected.
  [[nodiscard]] Index find(const Vec3& n) const;
  /// Vertex indices of every face with entry e, face by face (the paper's reference table).
  [[nodiscard]] std::vector<std::vector<Index>> vertex_indices(Index e) const;
  [[nodiscard]] double tolerance() const { return tolerance_; }

 private:
  const PolygonMesh* mesh_;
  double tolerance_;
  std::vector<Entry> entries_;
  std::vector<Index> entry_of_face_;
  // Spatial hash over the unit sphere for O(1) lookup; see normal_table.cpp.
  std::vector<std::pair<std::uint64_t, Index>> buckets_;
};

}  // namespace tools
