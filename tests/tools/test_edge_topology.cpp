#include <gtest/gtest.h>

#include "tools/edge_topology.hpp"

using tools::PolygonMesh;
using tools::Vec3;

namespace {

PolygonMesh cube(bool open_top) {
  PolygonMesh m;
  for (int i = 0; i < 8; ++i) m.add_vertex(Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  m.add_face({0, 2, 3, 1});
  if (!open_top) m.add_face({4, 5, 7, 6});
  m.add_face({0, 1, 5, 4});
  m.add_face({2, 6, 7, 3});
  m.add_face({0, 4, 6, 2});
  m.add_face({1, 3, 7, 5});
  return m;
}

}  // namespace

TEST(EdgeTopology, ClosedCubeHasTwelveInteriorEdges) {
  const PolygonMesh m = cube(false);
  const auto topo = tools::build_edge_topology(m);
  EXPECT_EQ(topo.edge_count(), 12u);
  EXPECT_EQ(topo.boundary_edge_count(), 0u);
  EXPECT_EQ(topo.non_manifold_edge_count(), 0u);
  for (tools::EdgeTopology::Index e = 0; e < topo.edge_count(); ++e) EXPECT_EQ(topo.faces_of(e).size(), 2u);
  EXPECT_EQ(tools::face_neighbours(m, topo, 0).size(), 4u);
}

TEST(EdgeTopology, OpenBoxHasFourBoundaryEdges) {
  const auto topo = tools::build_edge_topology(cube(true));
  EXPECT_EQ(topo.edge_count(), 12u);
  EXPECT_EQ(topo.boundary_edge_count(), 4u);
}

TEST(EdgeTopology, FinOnAnEdgeIsNonManifold) {
  PolygonMesh m;
  for (Vec3 p : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1)}) m.add_vertex(p);
  m.add_face({0, 1, 2});
  m.add_face({1, 0, 3});
  m.add_face({0, 1, 4});
  const auto topo = tools::build_edge_topology(m);
  EXPECT_EQ(topo.non_manifold_edge_count(), 1u);
  EXPECT_EQ(topo.boundary_edge_count(), 6u);
  const auto e = topo.corner_edge[m.first_corner(0)];
  EXPECT_EQ(topo.faces_of(e).size(), 3u);
}
