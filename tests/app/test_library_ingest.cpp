#include <gtest/gtest.h>

#include <map>

#include <glm/geometric.hpp>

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

TEST(LibraryIngest, AModelInCentimetresIsKeptInMetresAndCutWhereItsOwnCoordinatesSaid) {
  // The clock tower drawn in centimetres, its cuts given in centimetres too.
  const auto* tower = content::find_builtin_building("clock-tower");
  const tools::PolygonMesh metres = tower->generate();
  IngestInput in_cm{"Clock tower", "test", "test", metres, builtin_cut_planes("clock-tower")};
  for (tools::Vec3& p : in_cm.mesh.positions()) p *= 100.0;
  for (tools::CutPlane& c : in_cm.cuts) c.point *= 100.0;
  in_cm.units = {0.01, tools::UnitBasis::from_size};
  const NewSourceModel scaled = ingest(in_cm, {});
  const NewSourceModel plain = ingest({"Clock tower", "test", "test", metres, builtin_cut_planes("clock-tower")}, {});
  ASSERT_EQ(scaled.components.size(), plain.components.size());
  const double diag = metres.bounding_box().diagonal();
  EXPECT_NEAR(glm::length(scaled.mesh.bounding_box().max - metres.bounding_box().max), 0.0, 1e-12 * diag);
  for (std::size_t i = 0; i < plain.components.size(); ++i) {
    const NewComponent& a = scaled.components[i];
    const NewComponent& b = plain.components[i];
    EXPECT_EQ(a.label, b.label);
    EXPECT_EQ(a.mesh.face_count(), b.mesh.face_count());
    EXPECT_NEAR(tools::mesh_volume(a.mesh), tools::mesh_volume(b.mesh), 1e-9 * tools::mesh_volume(b.mesh));
    EXPECT_NEAR(glm::length(a.mesh.bounding_box().min - b.mesh.bounding_box().min), 0.0, 1e-12 * diag);
    EXPECT_EQ(a.metadata["regions"].size(), b.metadata["regions"].size());
    // The stored cuts and the unit: in metres, and how the unit was decided.
    ASSERT_EQ(a.placement["cuts"].size(), b.placement["cuts"].size());
    for (std::size_t k = 0; k < b.placement["cuts"].size(); ++k)
      for (int axis = 0; axis < 3; ++axis)
        EXPECT_NEAR(a.placement["cuts"][k]["point"][axis].get<double>(),
                    b.placement["cuts"][k]["point"][axis].get<double>(), 1e-12 * diag);
    EXPECT_DOUBLE_EQ(a.placement["units"]["metres_per_unit"].get<double>(), 0.01);
    EXPECT_EQ(a.placement["units"]["basis"], "size");
    EXPECT_EQ(b.placement["units"]["basis"], "given");
  }
  in_cm.units.metres_per_unit = 0.0;
  EXPECT_THROW((void)ingest(in_cm, {}), std::invalid_argument);
  // Scaled to nothing (every coordinate underflows): no piece has area, and
  // that is an error rather than a model without components.
  in_cm.units.metres_per_unit = 1e-320;
  EXPECT_THROW((void)ingest(in_cm, {}), std::runtime_error);
}

TEST(LibraryIngest, APreviewWithoutMetadataHasThePiecesAndLabelsOnly) {
  const auto* tower = content::find_builtin_building("clock-tower");
  IngestInput input{"Clock tower", "test", "test", tower->generate(), builtin_cut_planes("clock-tower")};
  const NewSourceModel full = ingest(input, {});
  input.with_metadata = false;
  const NewSourceModel preview = ingest(input, {});
  ASSERT_EQ(preview.components.size(), full.components.size());
  for (std::size_t i = 0; i < full.components.size(); ++i) {
    EXPECT_EQ(preview.components[i].label, full.components[i].label);
    EXPECT_EQ(preview.components[i].mesh.face_count(), full.components[i].mesh.face_count());
    EXPECT_FALSE(full.components[i].metadata.empty());
    EXPECT_TRUE(preview.components[i].metadata.is_null() || preview.components[i].metadata.empty());
  }
}
