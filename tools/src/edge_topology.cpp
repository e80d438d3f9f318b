#include "tools/edge_topology.hpp"

#include <algorithm>
#include <unordered_map>

namespace tools {

std::size_t EdgeTopology::boundary_edge_count() const {
  std::size_t n = 0;
  for (Index e = 0; e < edges.size(); ++e) n += is_boundary(e);
  return n;
}

std::size_t EdgeTopology::non_manifold_edge_count() const {
  std::size_t n = 0;
  for (Index e = 0; e < edges.size(); ++e) n += is_non_manifold(e);
  return n;
}

EdgeTopology build_edge_topology(const PolygonMesh& mesh) {
  using Index = EdgeTopology::Index;
  EdgeTopology topo;
  const std::size_t corners = mesh.corner_count();
  topo.corner_edge.resize(corners);

  std::unordered_map<std::uint64_t, Index> edge_of_key;
  edge_of_key.reserve(corners);
  std::vector<Index> face_count_of_edge;
  face_count_of_edge.reserve(corners / 2 + 1);

  for (Index f = 0; f < mesh.face_count(); ++f) {
    const auto verts = mesh.face(f);
    const std::size_t base = mesh.first_corner(f);
    for (std::size_t i = 0; i < verts.size(); ++i) {
      Index a = verts[i], b = verts[(i + 1) % verts.size()];
      if (a > b) std::swap(a, b);
      const std::uint64_t key = (std::uint64_t(a) << 32) | b;
      auto [it, inserted] = edge_of_key.try_emplace(key, static_cast<Index>(topo.edges.size()));
      if (inserted) {
        topo.edges.push_back({a, b});
        face_count_of_edge.push_back(0);
      }
      topo.corner_edge[base + i] = it->second;
      ++face_count_of_edge[it->second];
    }
  }

  // Counting sort of (edge, face) incidences into compressed rows.
  topo.edge_face_start.assign(topo.edges.size() + 1, 0);
  for (std::size_t e = 0; e < topo.edges.size(); ++e)
    topo.edge_face_start[e + 1] = topo.edge_face_start[e] + face_count_of_edge[e];
  topo.edge_faces.resize(corners);
  std::vector<Index> fill(topo.edge_face_start.begin(), topo.edge_face_start.end() - 1);
  for (Index f = 0; f < mesh.face_count(); ++f) {
    const std::size_t base = mesh.first_corner(f);
    for (std::size_t i = 0; i < mesh.valence(f); ++i) topo.edge_faces[fill[topo.corner_edge[base + i]]++] = f;
  }
  return topo;
}

std::vector<EdgeTopology::Index> face_neighbours(const PolygonMesh& mesh, const EdgeTopology& topo,
                                                 EdgeTopology::Index f) {
  std::vector<EdgeTopology::Index> out;
  const std::size_t base = mesh.first_corner(f);
  for (std::size_t i = 0; i < mesh.valence(f); ++i)
    for (EdgeTopology::Index g : topo.faces_of(topo.corner_edge[base + i]))
      if (g != f && std::find(out.begin(), out.end(), g) == out.end()) out.push_back(g);
  return out;
}

}  // namespace tools
