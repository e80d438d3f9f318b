#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "content/builtin_buildings.hpp"
#include "tools/edge_topology.hpp"
#include "tools/mesh_measures.hpp"


TEST(BuiltinBuildings, AtLeastTenDistinctBuildings) {
  const auto& all = content::builtin_buildings();
  EXPECT_GE(all.size(), 10u);
  std::set<std::string> names;
  for (const auto& b : all) {
    EXPECT_TRUE(names.insert(b.name).second) << b.name;
    EXPECT_FALSE(b.cuts.empty()) << b.name << " has no segmentation";
    EXPECT_NE(content::find_builtin_building(b.name), nullptr);
  }
  EXPECT_EQ(content::find_builtin_building("no-such-building"), nullptr);
}

// Every shell is closed and consistently oriented: each directed edge appears
// exactly once and its reverse exactly once. That is what makes the cut caps
// of the segmentation close.
TEST(BuiltinBuildings, ShellsAreClosedManifoldAndOutward) {
  for (const auto& b : content::builtin_buildings()) {
    SCOPED_TRACE(b.name);
    const tools::PolygonMesh m = b.generate();
    ASSERT_GT(m.face_count(), 10u);
    const auto topo = tools::build_edge_topology(m);
    EXPECT_EQ(topo.boundary_edge_count(), 0u);
    EXPECT_EQ(topo.non_manifold_edge_count(), 0u);
    std::set<std::pair<unsigned, unsigned>> directed;
    for (tools::PolygonMesh::Index f = 0; f < m.face_count(); ++f) {
      const auto vs = m.face(f);
      for (std::size_t i = 0; i < vs.size(); ++i)
        EXPECT_TRUE(directed.insert({vs[i], vs[(i + 1) % vs.size()]}).second) << "face " << f;
      EXPECT_GT(m.face_area(f), 1e-6) << "face " << f;
    }
    EXPECT_GT(tools::mesh_volume(m), 0.0) << "normals point inward";
    const auto box = m.bounding_box();
    EXPECT_NEAR(box.min.y, 0.0, 1e-12) << "buildings stand on the ground";
  }
}

TEST(BuiltinBuildings, KeepsFlatSidesAsPolygons) {
  // A gabled house's walls are single quads, not triangle pairs.
  const tools::PolygonMesh m = content::find_builtin_building("gabled-house")->generate();
  std::size_t quads = 0;
  for (tools::PolygonMesh::Index f = 0; f < m.face_count(); ++f) quads += m.valence(f) == 4;
  EXPECT_GE(quads, 20u);
}
