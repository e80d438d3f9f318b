// Edge adjacency of a polygon mesh: which faces meet at each undirected edge.
//
// Built once from the face lists in O(corners) expected time. Works on any
// input, manifold or not: an edge with one face is a boundary edge, with more
// than two a non-manifold edge.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "tools/polygon_mesh.hpp"

namespace tools {

struct EdgeTopology {
  using Index = PolygonMesh::Index;
  static constexpr Index kNone = ~Index(0);

  /// Undirected edges, each stored with v0 < v1.
  struct Edge {
    Index v0, v1;
  };
  std::vector<Edge> edges;

  /// Faces around edge e are edge_faces[edge_face_start[e] .. edge_face_start[e+1]).
  std::vector<Index> edge_face_start;
  std::vector<Index> edge_faces;

  /// For corner c (see PolygonMesh::first_corner), the edge from that corner's
  /// vertex to the next one around the face.
  std::vector<Index> corner_edge;

  [[nodiscard]] std::size_t edge_count() const { return edges.size(); }
  [[nodiscard]] std::span<const Index> faces_of(Index e) const {
    return {edge_faces.data() + edge_face_start[e], edge_face_start[e + 1] - edge_face_start[e]};
  }
  [[nodiscard]] bool is_boundary(Index e) const { return faces_of(e).size() == 1; }
  [[nodiscard]] bool is_non_manifold(Index e) const { return faces_of(e).size() > 2; }

  [[nodiscard]] std::size_t boundary_edge_count() const;
  [[nodiscard]] std::size_t non_manifold_edge_count() const;
};

/// Builds the edge adjacency. Edges of zero length (a face repeating a vertex)
/// are kept, so that corner_edge covers every corner.
[[nodiscard]] EdgeTopology build_edge_topology(const PolygonMesh& mesh);

/// Faces sharing an edge with face f, each listed once (excluding f).
[[nodiscard]] std::vector<EdgeTopology::Index> face_neighbours(const PolygonMesh& mesh, const EdgeTopology& topo,
                                                               EdgeTopology::Index f);

}  // namespace tools
