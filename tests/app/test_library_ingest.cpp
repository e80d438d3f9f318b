#include <gtest/gtest.h>

#include <map>

#include "content/builtin_buildings.hpp"
#include "library_ingest.hpp"
#include "test_support.hpp"
#include "tools/edge_topology.hpp"
#include "tools/mesh_measures.hpp"

using namespace app;

TEST(LibraryIngest, ClockTowerSegmentsIntoLabelledClosedPieces) {
  const auto* tower = content::find_builtin_building("clock-tower");
  IngestInput input{"Clock tower", "builtin:clock-tower", "test", tower->generate(), builtin_cut_planes("clock-tower")};
  IngestReport report;
  int thumbnails = 0;
  const NewSourceModel model = ingest(input, [&](const tools::PolygonMesh&) {
    ++thumbnails;
    return std::vector<std::uint8_t>{1};
  }, &report);
  // Three horizontal cuts through a stack of closed shells: four pieces.
  ASSERT_EQ(model.components.size(), 4u);
  EXPECT_EQ(thumbnails, 4);
  EXPECT_EQ(model.components.front().label, "bottom");
  EXPECT_EQ(model.components[1].label, "central");
  EXPECT_EQ(model.components[2].label, "central");
  EXPECT_EQ(model.components.back().label, "top");
  double volume = 0.0;
  for (const NewComponent& c : model.components) {
    EXPECT_EQ(tools::build_edge_topology(c.mesh).boundary_edge_count(), 0u) << c.name;
    volume += tools::mesh_volume(c.mesh);
    EXPECT_GT(c.metadata["normals"].size(), 4u);
    EXPECT_GT(c.metadata["regions"].size(), 4u);
    EXPECT_FALSE(c.placement["cap_faces"].empty()) << c.name << " has no cap to attach by";
  }
  EXPECT_NEAR(volume, tools::mesh_volume(input.mesh), 1e-9 * volume);
  EXPECT_EQ(report.open_chains, 0u);
}

TEST(LibraryIngest, BuiltinLibraryHasFullPalettes) {
  const auto dir = testsupport::scratch_dir("builtin_library");
  const auto path = dir / "builtin.sqlite";
  const std::size_t n = build_builtin_library(path, {});
  ComponentLibrary lib(path);
  EXPECT_EQ(lib.list().size(), n);
  EXPECT_EQ(lib.models().size(), content::builtin_buildings().size());
  std::map<std::string, int> per_label;
  for (const auto& c : lib.list()) ++per_label[c.label];
  for (const char* label : {"top", "central", "bottom", "side"}) EXPECT_GE(per_label[label], 3) << label;
}
