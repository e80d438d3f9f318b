#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "mesh_corpus.hpp"
#include "test_support.hpp"
#include "tools/mesh_io.hpp"
#include "tools/model_units.hpp"

namespace {

namespace fs = std::filesystem;
using tools::Aabb;
using tools::UnitBasis;
using tools::Vec3;

Aabb box_of(double width, double height) {
  Aabb b;
  b.extend(Vec3(0.0));
  b.extend(Vec3(width, height, width / 2));
  return b;
}

TEST(ModelUnits, AStatedUnitGivingABuildingsSizeIsKept) {
  // 1500 cm across: 15 m.
  const auto u = tools::choose_model_units(box_of(1500, 900), 0.01);
  EXPECT_DOUBLE_EQ(u.metres_per_unit, 0.01);
  EXPECT_EQ(u.basis, UnitBasis::file);
  // No unit stated, 40 units across: taken as metres.
  const auto m = tools::choose_model_units(box_of(40, 12), std::nullopt);
  EXPECT_DOUBLE_EQ(m.metres_per_unit, 1.0);
  EXPECT_EQ(m.basis, UnitBasis::assumed);
}

TEST(ModelUnits, ASizeNoBuildingHasTakesThePowerOfTenNearestATypicalOne) {
  // A town hall 4016 "metres" tall (a glTF written in centimetres): 40 m.
  const auto hall = tools::choose_model_units(box_of(3688, 4016), 1.0);
  EXPECT_EQ(hall.basis, UnitBasis::from_size);
  EXPECT_NEAR(hall.metres_per_unit, 0.01, 1e-15);
  // A garage one unit wide, stated as metres: 10 m.
  const auto garage = tools::choose_model_units(box_of(1.0, 0.55), 1.0);
  EXPECT_NEAR(garage.metres_per_unit, 10.0, 1e-12);
  // Millimetres with no unit stated: 30 000 units across becomes 30 m.
  const auto mm = tools::choose_model_units(box_of(30000, 8000), std::nullopt);
  EXPECT_NEAR(mm.metres_per_unit, 0.001, 1e-18);
  // The power of ten multiplies the stated unit: 60 000 inches (1.5 km).
  const auto inches = tools::choose_model_units(box_of(60000, 100), 0.0254);
  EXPECT_NEAR(inches.metres_per_unit, 0.0254 / 100, 1e-15);
  // Every choice lands within the range of building sizes.
  for (double extent : {1e-6, 0.01, 1.9, 501.0, 1e5, 1e9}) {
    const auto u = tools::choose_model_units(box_of(extent, extent / 3), std::nullopt);
    const double metres = extent * u.metres_per_unit;
    EXPECT_GE(metres, tools::kMinBuildingMetres) << extent;
    EXPECT_LE(metres, tools::kMaxBuildingMetres) << extent;
  }
}

TEST(ModelUnits, ANonsenseStatedUnitCountsAsNoneAndAnEmptyBoxIsAnError) {
  EXPECT_EQ(tools::choose_model_units(box_of(20, 5), 0.0).basis, UnitBasis::assumed);
  EXPECT_EQ(tools::choose_model_units(box_of(20, 5), -1.0).basis, UnitBasis::assumed);
  EXPECT_EQ(tools::choose_model_units(box_of(20, 5), std::nan("")).basis, UnitBasis::assumed);
  EXPECT_THROW((void)tools::choose_model_units(Aabb{}, 1.0), std::invalid_argument);
  Aabb point;
  point.extend(Vec3(1, 2, 3));
  EXPECT_THROW((void)tools::choose_model_units(point, 1.0), std::invalid_argument);
}

TEST(ModelUnits, UnitsByNameOrNumber) {
  EXPECT_DOUBLE_EQ(tools::parse_metres_per_unit("cm"), 0.01);
  EXPECT_DOUBLE_EQ(tools::parse_metres_per_unit("Millimetres"), 0.001);
  EXPECT_DOUBLE_EQ(tools::parse_metres_per_unit("meter"), 1.0);
  EXPECT_DOUBLE_EQ(tools::parse_metres_per_unit("feet"), 0.3048);
  EXPECT_DOUBLE_EQ(tools::parse_metres_per_unit("in"), 0.0254);
  EXPECT_DOUBLE_EQ(tools::parse_metres_per_unit("0.5"), 0.5);
  for (const char* bad : {"", "cubits", "0", "-1", "1e999", "nan", "2m", " cm"}) {
    try {
      (void)tools::parse_metres_per_unit(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(tools::describe_unit(0.01), "centimetre");
  EXPECT_EQ(tools::describe_unit(0.3048), "foot");
  EXPECT_EQ(tools::describe_unit(0.5), "1 unit = 0.5 m");
  EXPECT_EQ(tools::describe_unit(10.0), "1 unit = 10 m");  // read as "dam", said plainly
  EXPECT_DOUBLE_EQ(tools::parse_metres_per_unit("dam"), 10.0);
}

TEST(ModelUnits, GltfStatesMetresAndObjStatesNothing) {
  const fs::path dir = testsupport::scratch_dir("ModelUnits_Gltf");
  const tools::PolygonMesh cube = testcorpus::box(Vec3(0), Vec3(3));
  tools::export_mesh(cube, dir / "cube.glb");
  tools::export_mesh(cube, dir / "cube.obj");
  const auto glb = tools::import_mesh(dir / "cube.glb");
  ASSERT_TRUE(glb.report.stated_metres_per_unit.has_value());
  EXPECT_DOUBLE_EQ(*glb.report.stated_metres_per_unit, 1.0);
  EXPECT_FALSE(tools::import_mesh(dir / "cube.obj").report.stated_metres_per_unit.has_value());
}

}  // namespace
