// The library keeps models in metres (tools/model_units.hpp): a model's unit
// is what the user names, else what its file states, else the metre, unless
// that gives no building's size.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "test_support.hpp"
#include "tools/mesh_io.hpp"

using clitest::quote;
using clitest::run;

namespace {

namespace fs = std::filesystem;

// A box `width` x `height` x `width` of six quads as OBJ (a format without units).
fs::path write_box_obj(const fs::path& dir, const std::string& name, double width, double height) {
  return clitest::write_box_obj(dir / (name + ".obj"), width, height, width);
}

nlohmann::json add_json(const std::string& args, const fs::path& dir) {
  const auto r = run("library add " + args + " --no-thumbnails --json", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json{};
}

// The bounding box of a component, as the library exports it.
tools::Aabb component_box(std::int64_t id, const fs::path& dir) {
  const fs::path out = dir / ("component" + std::to_string(id) + ".obj");
  const auto r = run("library export " + std::to_string(id) + " --out " + quote(out), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return tools::import_mesh(out).mesh.bounding_box();
}

}  // namespace

TEST(CliUnits, AModelNoBuildingsSizeInMetresIsScaledAndCutWhereTheUserSaid) {
  const auto dir = testsupport::scratch_dir("cli_units_size");
  // 4000 units tall, no unit stated: centimetres (40 m), cut at 1000 file units.
  const fs::path tower = write_box_obj(dir, "tower", 1000, 4000);
  const auto j = add_json(quote(tower) + " --cut 0,1000,0,0,1,0", dir);
  ASSERT_TRUE(j.contains("units"));
  EXPECT_NEAR(j["units"]["metres_per_unit"].get<double>(), 0.01, 1e-15);
  EXPECT_EQ(j["units"]["basis"], "size");
  EXPECT_EQ(j["units"]["unit"], "centimetre");
  EXPECT_NEAR(j["units"]["metres_across"].get<double>(), 40.0, 1e-9);
  ASSERT_EQ(j["components"].size(), 2u);
  for (const auto& c : j["components"]) {
    const tools::Aabb box = component_box(c["id"].get<std::int64_t>(), dir);
    if (c["label"] == "bottom") {
      EXPECT_NEAR(box.min.y, 0.0, 1e-9);
      EXPECT_NEAR(box.max.y, 10.0, 1e-9);  // the cut at 1000 cm
    } else {
      EXPECT_EQ(c["label"], "top");
      EXPECT_NEAR(box.min.y, 10.0, 1e-9);
      EXPECT_NEAR(box.max.y, 40.0, 1e-9);
    }
    EXPECT_NEAR(box.max.x, 10.0, 1e-9);
  }
  // Said in words, with how to name another unit.
  const auto r = run("library add " + quote(tower) + " --cut 0,1000,0,0,1,0 --no-thumbnails", dir);
  EXPECT_NE(r.out.find("note: in metres the model is 4000 m across, no building's size; taken as the centimetre, "
                       "it is 40.0 m across; --units"),
            std::string::npos)
      << r.out;
  // `info` says it before anything is added.
  const auto info = run("info " + quote(tower), dir);
  EXPECT_NE(info.out.find("unit                the file states none; as no building is 4000 m across, library add "
                          "takes it as the centimetre"),
            std::string::npos)
      << info.out;
  const auto info_json = nlohmann::json::parse(run("info --json " + quote(tower), dir).out);
  EXPECT_TRUE(info_json["units"]["stated_metres_per_unit"].is_null());
  EXPECT_NEAR(info_json["units"]["library_metres_per_unit"].get<double>(), 0.01, 1e-15);
  // And `library show` keeps it.
  const auto show = run("library show " + std::to_string(j["components"][0]["id"].get<std::int64_t>()), dir);
  EXPECT_NE(show.out.find("its model's unit was the centimetre (taken from the model's size)"), std::string::npos)
      << show.out;
  // The palettes' listing gives each part's size in metres: the bottom is the
  // tower's lowest 10 m, the top the 30 m above.
  const auto list = run("library list", dir);
  EXPECT_NE(list.out.find("tower bottom  (6 faces, 10.0 x 10.0 x 10.0 m, from tower)"), std::string::npos) << list.out;
  EXPECT_NE(list.out.find("tower top  (6 faces, 10.0 x 30.0 x 10.0 m, from tower)"), std::string::npos) << list.out;
  const auto list_json = nlohmann::json::parse(run("library list --json", dir).out);
  int towers = 0;
  for (const auto& c : list_json) {
    if (c["model"] != "tower") continue;
    ++towers;
    EXPECT_TRUE(c["size_in_metres"].get<bool>());
    EXPECT_NEAR(c["size"][1].get<double>(), c["label"] == "bottom" ? 10.0 : 30.0, 1e-9);
  }
  EXPECT_EQ(towers, 4);  // added twice above, two parts each
}

TEST(CliUnits, AUnitTheUserNamesWins) {
  const auto dir = testsupport::scratch_dir("cli_units_given");
  const fs::path tower = write_box_obj(dir, "tower", 1000, 4000);
  auto j = add_json(quote(tower) + " --cut 0,1000,0,0,1,0 --units m", dir);
  EXPECT_DOUBLE_EQ(j["units"]["metres_per_unit"].get<double>(), 1.0);
  EXPECT_EQ(j["units"]["basis"], "given");
  EXPECT_NEAR(component_box(j["components"][0]["id"].get<std::int64_t>(), dir).max.x, 1000.0, 1e-9);

  // Feet: a 100 ft shed is 30.48 m, said so.
  const fs::path shed = write_box_obj(dir, "shed", 100, 30);
  const auto r = run("library add " + quote(shed) + " --cut 0,10,0,0,1,0 --units ft --no-thumbnails", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("note: scaled from the foot to metres (30.5 m across)"), std::string::npos) << r.out;

  const auto bad = run("library add " + quote(shed) + " --cut 0,10,0,0,1,0 --units cubit --no-thumbnails", dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--units: 'cubit' is not a unit"), std::string::npos) << bad.err;
  // A unit that would underflow or overflow the coordinates: refused, nothing added.
  for (const char* absurd : {"1e-300", "1e300"}) {
    const auto r2 = run("library add " + quote(shed) + " --cut 0,10,0,0,1,0 --units " + absurd + " --no-thumbnails", dir);
    EXPECT_EQ(r2.exit_code, 2) << absurd;
    EXPECT_NE(r2.err.find(std::string("--units ") + absurd + ": the model would be"), std::string::npos) << r2.err;
  }
  int sheds = 0;
  for (const auto& c : nlohmann::json::parse(run("library list --json", dir).out)) sheds += c["model"] == "shed";
  EXPECT_EQ(sheds, 2) << "only the shed added in feet: a bottom and a top";
}

TEST(CliUnits, AModelOfABuildingsSizeIsTakenAsMetresAndSaidSo) {
  const auto dir = testsupport::scratch_dir("cli_units_assumed");
  const fs::path hall = write_box_obj(dir, "hall", 24, 9);
  // `info` says beforehand what library add will take.
  const auto info = run("info " + quote(hall), dir);
  EXPECT_NE(info.out.find("unit                the file states none; library add takes it as the metre (24.0 m across"),
            std::string::npos)
      << info.out;
  const auto r = run("library add " + quote(hall) + " --cut 0,3,0,0,1,0 --no-thumbnails", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("note: the file states no unit; taken as metres (24.0 m across); --units"), std::string::npos)
      << r.out;
}

TEST(CliUnits, SharedModelsComeInMetres) {
  REQUIRE_MODELS();
  const auto dir = testsupport::scratch_dir("cli_units_models");
  // A glTF (metres by definition) 4017 m across: written in centimetres.
  auto j = add_json(quote(testsupport::model_path("rauma-town-hall/rauma_town_hall.glb")) + " --cut 0,1500,0,0,1,0", dir);
  EXPECT_EQ(j["units"]["basis"], "size");
  EXPECT_NEAR(j["units"]["metres_per_unit"].get<double>(), 0.01, 1e-15);
  tools::Aabb hall;
  for (const auto& c : j["components"]) hall.extend(component_box(c["id"].get<std::int64_t>(), dir));
  EXPECT_NEAR(hall.max.y, 40.166, 0.01);
  EXPECT_NEAR(hall.max.y - hall.min.y, 40.166, 0.01);
  // Kenney's castle kit states a unit of 100 cm: a 10 m tower stays as it is.
  j = add_json(quote(testsupport::model_path("kenney-castle-kit/towerSquareBase.fbx")) + " --cut 0,5,0,0,1,0", dir);
  EXPECT_EQ(j["units"]["basis"], "file");
  EXPECT_DOUBLE_EQ(j["units"]["metres_per_unit"].get<double>(), 1.0);
  const auto r = run("library add " + quote(testsupport::model_path("kenney-castle-kit/towerSquareBase.fbx")) +
                         " --cut 0,5,0,0,1,0 --no-thumbnails",
                     dir);
  EXPECT_EQ(r.out.find("note:"), std::string::npos) << r.out;
}

TEST(CliUnits, AModelFileAddedToACompositionComesInMetresBesideLibraryParts) {
  const auto dir = testsupport::scratch_dir("cli_units_compose");
  const fs::path tower = write_box_obj(dir, "tower", 1000, 4000);  // centimetres, by its size
  const fs::path hall = write_box_obj(dir, "hall", 24, 9);         // metres
  const fs::path out = dir / "both.archcollage";
  const auto r = run("compose add " + quote(hall) + " add " + quote(tower) + " --out " + quote(out), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("added instance 2 (tower), its unit taken as the centimetre (40.0 m across)"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("added instance 1 (hall)\n"), std::string::npos) << r.out;
  // The tower stands on the hall: 9 m, then 40 m.
  const auto info = nlohmann::json::parse(run("info --json " + quote(out), dir).out);
  EXPECT_NEAR(info["bbox"]["max"][1].get<double>(), 49.0, 1e-9);
  EXPECT_NEAR(info["bbox"]["max"][0].get<double>() - info["bbox"]["min"][0].get<double>(), 24.0, 1e-9);
}
