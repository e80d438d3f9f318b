#include <gtest/gtest.h>

#include "tools/edge_topology.hpp"
#include "tools/mesh_measures.hpp"
#include "tools/segment_by_planes.hpp"

using tools::CutPlane;
using tools::PolygonMesh;
using tools::Vec3;

namespace {

PolygonMesh box(Vec3 lo, Vec3 hi) {
  PolygonMesh m;
  for (int i = 0; i < 8; ++i)
    m.add_vertex({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  m.add_face({0, 2, 3, 1});
  m.add_face({4, 5, 7, 6});
  m.add_face({0, 1, 5, 4});
  m.add_face({2, 6, 7, 3});
  m.add_face({0, 4, 6, 2});
  m.add_face({1, 3, 7, 5});
  return m;
}

CutPlane horizontal(double y) { return {{0, y, 0}, {0, 1, 0}, std::nullopt}; }

}  // namespace

TEST(SegmentByPlanes, TwoHorizontalCutsGiveThreeClosedPieces) {
  const PolygonMesh tower = box({-1, 0, -1}, {1, 9, 1});
  const std::vector<CutPlane> planes = {horizontal(3), horizontal(6)};
  const auto result = tools::segment_by_planes(tower, planes);
  ASSERT_EQ(result.pieces.size(), 3u);
  double volume = 0.0;
  for (const auto& p : result.pieces) {
    EXPECT_EQ(tools::build_edge_topology(p.mesh).boundary_edge_count(), 0u);
    volume += tools::mesh_volume(p.mesh);
  }
  EXPECT_NEAR(volume, tools::mesh_volume(tower), 1e-9 * tools::mesh_volume(tower));
  // Bottom, middle, top in that order, with the sides each took.
  EXPECT_NEAR(result.pieces[0].mesh.bounding_box().max.y, 3.0, 1e-12);
  EXPECT_NEAR(result.pieces[2].mesh.bounding_box().min.y, 6.0, 1e-12);
  using S = tools::CutSide;
  EXPECT_EQ(result.pieces[0].sides, (std::vector<std::pair<std::size_t, S>>{{0, S::back}}));
  EXPECT_EQ(result.pieces[1].sides, (std::vector<std::pair<std::size_t, S>>{{0, S::front}, {1, S::back}}));
  EXPECT_EQ(result.pieces[2].sides, (std::vector<std::pair<std::size_t, S>>{{0, S::front}, {1, S::front}}));
  // The middle piece has two caps, made by two different cuts, and keeps both flags.
  std::size_t caps = 0;
  for (bool c : result.pieces[1].is_cap) caps += c;
  EXPECT_EQ(caps, 2u);
  ASSERT_EQ(result.report.cuts.size(), 2u);
  EXPECT_EQ(result.report.cuts[1].loops_cut, 1u) << "the second plane only meets the upper piece";
}

TEST(SegmentByPlanes, PlaneMissingTheModelKeepsItWhole) {
  const PolygonMesh b = box({0, 0, 0}, {1, 1, 1});
  const std::vector<CutPlane> planes = {horizontal(5)};
  const auto result = tools::segment_by_planes(b, planes);
  ASSERT_EQ(result.pieces.size(), 1u);
  EXPECT_TRUE(result.pieces[0].sides.empty());
  EXPECT_EQ(result.pieces[0].mesh.face_count(), 6u);
}
