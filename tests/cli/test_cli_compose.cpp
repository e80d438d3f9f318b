#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "composition.hpp"
#include "composition_geometry.hpp"
#include "engine/png.hpp"
#include "test_support.hpp"
#include "tools/edge_topology.hpp"
#include "tools/mesh_io.hpp"

using clitest::quote;
using clitest::run;
using clitest::write_box_obj;

namespace {

tools::Vec3 vec(const nlohmann::json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

}  // namespace

TEST(CliSnap, SlaveLandsOnTheMasterFaceToFace) {
  const auto dir = testsupport::scratch_dir("cli_snap");
  const auto base = write_box_obj(dir / "base.obj", 4, 1, 4);
  const auto block = write_box_obj(dir / "block.obj", 1, 2, 1);
  // The block starts tilted, off to the side and above; snapping must stand it on the base.
  const std::string placement = R"({"translation": [3, 5, 1], "rotation": [0.9, 0.2, 0.3, 0.1]})";
  const auto out = dir / "snapped.archcollage";
  const auto r = run("snap --master " + quote(base) + " --slave " + quote(block) + " --slave-transform '" + placement +
                         "' --out " + quote(out) + " --json",
                     dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const tools::Vec3 nm = vec(j["master_face"]["normal"]), ns = vec(j["slave_face"]["normal"]);
  EXPECT_NEAR(glm::dot(nm, ns), -1.0, 1e-9) << "faces are opposed";
  EXPECT_NEAR(glm::dot(nm, tools::Vec3(0, 1, 0)), 1.0, 1e-9) << "the base's top face was chosen";
  EXPECT_LT(glm::length(vec(j["master_face"]["centroid"]) - vec(j["slave_face"]["centroid"])), 1e-9);
  // Tilted, the block leaves its centroid line through one of its faces; auto-resize
  // (fit inside) scales that face up until it just fits the 4x4 top, so it covers
  // the top along one side at least and its area grows by the scale squared.
  const double scale = j["scale"].get<double>();
  const double slave_area = j["slave_face"]["area"].get<double>(), master_area = j["master_face"]["area"].get<double>();
  EXPECT_NEAR(master_area, 16.0, 1e-9);
  EXPECT_GT(scale, 1.9);
  EXPECT_NEAR(j["fit"]["slave_covered"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(j["fit"]["master_covered"].get<double>(), slave_area / master_area, 1e-9);

  // The saved composition reopens without the source files and holds the snapped pose:
  // the block stands on the base's top (y = 1), upright faces aligned with the base's.
  std::filesystem::remove(base);
  std::filesystem::remove(block);
  const app::Composition doc = app::load_composition(out);
  ASSERT_EQ(doc.instances().size(), 2u);
  const auto world = app::instance_world_mesh(doc, doc.instances()[1].id);
  EXPECT_NEAR(world.bounding_box().min.y, 1.0, 1e-9);
  for (tools::PolygonMesh::Index f = 0; f < world.face_count(); ++f) {
    const tools::Vec3 n = world.face_normal(f);
    EXPECT_NEAR(std::max({std::abs(n.x), std::abs(n.y), std::abs(n.z)}), 1.0, 1e-9) << "edges not aligned";
  }

  const auto png = dir / "snapped.png";
  const auto rr = run("render " + quote(out) + " --out " + quote(png) + " --size 200x150", dir);
  ASSERT_EQ(rr.exit_code, 0) << rr.err;
  EXPECT_EQ(engine::read_image(png).width, 200u);
}

TEST(CliSnap, NoResizeKeepsTheSlaveSize) {
  const auto dir = testsupport::scratch_dir("cli_snap_noresize");
  const auto base = write_box_obj(dir / "base.obj", 4, 1, 4);
  const auto block = write_box_obj(dir / "block.obj", 1, 2, 1);
  const auto r = run("snap --master " + quote(base) + " --slave " + quote(block) +
                         " --slave-transform '{\"translation\": [0, 3, 0]}' --no-resize --out " + quote(dir / "o.obj") +
                         " --json",
                     dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["scale"].get<double>(), 1.0);
  EXPECT_NEAR(j["fit"]["slave_covered"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(j["fit"]["master_covered"].get<double>(), 1.0 / 16.0, 1e-9) << "a 1x1 foot on a 4x4 top";
  const auto bad = run("snap --master " + quote(base) + " --slave " + quote(block) +
                           " --slave-transform '{\"scale\": -1}' --out " + quote(dir / "o.obj"),
                       dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("positive"), std::string::npos) << bad.err;
}

// A script in the spirit of the paper's Figure 8: load, load, snap, re-assign the
// master, load another, snap; then deform and paint. Built-in components come from
// the per-user library, which starts as the built-in one.
TEST(CliCompose, BuildsSnapsDeformsAndRendersFromTheBuiltinLibrary) {
  const auto dir = testsupport::scratch_dir("cli_compose");
  const auto list = run("library list --json", dir);
  ASSERT_EQ(list.exit_code, 0) << list.err;
  int bottom = 0, central = 0, top = 0;
  for (const auto& c : nlohmann::json::parse(list.out)) {
    if (c["model"] == "Clock tower" && c["label"] == "bottom") bottom = c["id"];
    if (c["model"] == "Setback skyscraper" && c["label"] == "central" && !central) central = c["id"];
    if (c["model"] == "Pagoda" && c["label"] == "top") top = c["id"];
  }
  ASSERT_TRUE(bottom && central && top) << list.out;
  const auto out = dir / "tower.archcollage";
  {
    std::ofstream script(dir / "tower.script");
    script << "# base, shaft, roof\n"
           << "add lib:" << bottom << "\n"
           << "add lib:" << central << "\n"
           << "snap 2\n"
           << "add lib:" << top << "\n"
           << "snap 3\n"
           << "paint 1 brick\n";
  }
  auto r = run("compose --script " + quote(dir / "tower.script") + " --out " + quote(out) + " --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["instances"].size(), 3u);
  EXPECT_EQ(j["instances"][1]["master"], 1);
  EXPECT_EQ(j["instances"][2]["master"], 2);
  EXPECT_EQ(j["instances"][0]["texture"], "brick");

  // Each snapped part sits on the one below: no gap, no overlap along y.
  app::Composition doc = app::load_composition(out);
  const auto box1 = app::instance_world_mesh(doc, 1).bounding_box();
  const auto box2 = app::instance_world_mesh(doc, 2).bounding_box();
  const auto box3 = app::instance_world_mesh(doc, 3).bounding_box();
  EXPECT_NEAR(box2.min.y, box1.max.y, 1e-6 * box1.diagonal());
  EXPECT_NEAR(box3.min.y, box2.max.y, 1e-6 * box2.diagonal());

  // Deform a wall of a box instance that was scaled by 2: the lift h is in world
  // units, so the wall's centre moves out by 9/16 h whatever the instance's scale.
  const auto cube = write_box_obj(dir / "cube.obj", 2, 2, 2);
  r = run("compose --from " + quote(out) + " add " + quote(cube) + " at 30,0,0 scale 4 2 deform 4 30,2,2 1.6 undo redo --out " +
              quote(dir / "bent.archcollage"),
          dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  doc = app::load_composition(dir / "bent.archcollage");
  ASSERT_EQ(doc.instance(4).deformations.size(), 1u);
  const auto bent = app::instance_world_mesh(doc, 4);
  // The 2-unit cube stands with its bottom centre at (30,0,0), scaled 2 about that point.
  EXPECT_NEAR(bent.bounding_box().min.y, 0.0, 1e-9);
  EXPECT_NEAR(bent.bounding_box().max.z, 2.0 + 1.6 * 9.0 / 16.0, 1e-9) << "the wall's centre bulges 9/16 h";
  EXPECT_NEAR(bent.bounding_box().max.x, 32.0, 1e-9) << "the neighbouring walls stay put";
  EXPECT_EQ(tools::build_edge_topology(bent).boundary_edge_count(), 0u) << "still watertight";

  // Export the whole composition as one model.
  r = run("compose --from " + quote(dir / "bent.archcollage") + " paint 2 glass --out " + quote(dir / "tower.glb"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto exported = tools::import_mesh(dir / "tower.glb").mesh;
  EXPECT_NEAR(exported.bounding_box().max.y, box3.max.y, 1e-3);
  EXPECT_NEAR(exported.bounding_box().max.x, 32.0, 1e-3);

  r = run("compose --from " + quote(dir / "bent.archcollage") + " --out " + quote(dir / "bent.obj"), dir);
  ASSERT_EQ(r.exit_code, 0) << "--from without actions converts: " << r.err;
  std::size_t faces = 0;
  for (const app::Instance& i : doc.instances()) faces += app::instance_world_mesh(doc, i.id).face_count();
  EXPECT_EQ(tools::import_mesh(dir / "bent.obj").mesh.face_count(), faces);

  r = run("render " + quote(dir / "bent.archcollage") + " --out " + quote(dir / "bent.png") + " --size 240x320", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  r = run("compose snap 1 --out " + quote(dir / "x.archcollage"), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no instance 1"), std::string::npos) << r.err;
  r = run("compose frobnicate --out " + quote(dir / "x.archcollage"), dir);
  EXPECT_EQ(r.exit_code, 2);
}

// Parts of one building added one onto the other go back as they were in it.
TEST(CliCompose, PartsOfOneBuildingGoBackTogether) {
  const auto dir = testsupport::scratch_dir("cli_compose_same_building");
  const auto list = run("library list --json", dir);
  ASSERT_EQ(list.exit_code, 0) << list.err;
  std::map<std::string, int> clock_tower;
  const auto all = nlohmann::json::parse(list.out);
  for (const auto& c : all)
    if (c["model"] == "Clock tower" && !clock_tower.count(c["label"])) clock_tower[c["label"]] = c["id"];
  ASSERT_TRUE(clock_tower.count("bottom") && clock_tower.count("central")) << list.out;
  const auto out = dir / "tower.archcollage";
  const auto r = run("compose add lib:" + std::to_string(clock_tower["bottom"]) + " add lib:" +
                         std::to_string(clock_tower["central"]) + " --out " + quote(out),
                     dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("where it sits beside instance 1 in its model"), std::string::npos) << r.out;
  const app::Composition doc = app::load_composition(out);
  EXPECT_EQ(doc.instance(2).transform, doc.instance(1).transform);
  // In place: snapping moves nothing.
  const tools::SnapResult snap = app::snap_instances(doc, 1, 2);
  EXPECT_LT(glm::length(snap.translation), 1e-9 * app::instance_world_mesh(doc, 1).bounding_box().diagonal());

  // info describes a composition: its parts, and all of them together.
  const auto info = run("info --json " + quote(out), dir);
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  ASSERT_EQ(j["instances"].size(), 2u);
  EXPECT_EQ(j["instances"][1]["master"], 1);
  const std::size_t faces = app::instance_world_mesh(doc, 1).face_count() + app::instance_world_mesh(doc, 2).face_count();
  EXPECT_EQ(j["instances"][0]["faces"].get<std::size_t>() + j["instances"][1]["faces"].get<std::size_t>(), faces);
  EXPECT_EQ(j["faces"].get<std::size_t>(), faces);
  const auto text = run("info " + quote(out), dir);
  EXPECT_NE(text.out.find("a composition of 2 parts"), std::string::npos) << text.out;
}

TEST(CliDeform, LiftsTheCentreByNineSixteenthsAndStaysWatertight) {
  const auto dir = testsupport::scratch_dir("cli_deform");
  const auto box = write_box_obj(dir / "box.obj", 2, 2, 2);
  const auto r = run("deform " + quote(box) + " --face-at 1,2,1 --group 1,1+1,2+2,1+2,2:0,1.6,0 --resolution 12 --out " +
                         quote(dir / "bent.obj") + " --json",
                     dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["four_sided"].get<bool>());
  EXPECT_NEAR(j["control_net"][1][1][1].get<double>(), 2.0 + 1.6, 1e-12);
  const auto bent = tools::import_mesh(dir / "bent.obj").mesh;
  EXPECT_NEAR(bent.bounding_box().max.y, 2.0 + 1.6 * 9.0 / 16.0, 1e-5);
  EXPECT_EQ(tools::build_edge_topology(bent).boundary_edge_count(), 0u);
  EXPECT_EQ(bent.face_count(), 5u + 12u * 12u);

  auto bad = run("deform " + quote(box) + " --face-at 1,2,1 --move 0,0:0,1,0 --out " + quote(dir / "x.obj"), dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("boundary"), std::string::npos) << bad.err;
  bad = run("deform " + quote(box) + " --face-at 1,2,1 --move 1,1:0,1,0 --resolution 65 --out " + quote(dir / "x.obj"), dir);
  EXPECT_EQ(bad.exit_code, 2);
}

// Components cut from real downloaded models, snapped onto each other: a Mayan
// temple's base, a Kenney castle tower section, a Japanese temple's roofs.
TEST(CliCompose, RealModelComponentsStackFaceToFace) {
  REQUIRE_MODELS();
  const auto dir = testsupport::scratch_dir("cli_compose_real");
  auto add = [&](const std::string& model, const std::string& cuts) {
    const auto r = run("library add " + quote(testsupport::model_path(model)) + " " + cuts + " --json", dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out)["components"];
  };
  const auto mayan = add("quaternius-mayan-temple-ply/MayanTemple.ply", "--cut 0,600,0,0,1,0");
  const auto tower = add("kenney-castle-kit/towerSquareMidWindows.fbx", "");
  const auto pagoda = add("quaternius-japanese-temple/JapaneseTemple.fbx", "--cut 0,60,0,0,1,0");
  ASSERT_EQ(mayan.size(), 2u);
  ASSERT_EQ(pagoda.size(), 2u);
  EXPECT_EQ(mayan[0]["label"], "bottom");
  EXPECT_EQ(pagoda[1]["label"], "top");
  const auto out = dir / "real.archcollage";
  const auto r = run("compose add lib:" + std::to_string(mayan[0]["id"].get<int>()) + " add lib:" +
                         std::to_string(tower[0]["id"].get<int>()) + " snap 2 add lib:" +
                         std::to_string(pagoda[1]["id"].get<int>()) + " snap 3 --out " + quote(out) + " --json",
                     dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto snap = nlohmann::json::parse(r.out)["last_snap"];
  EXPECT_NEAR(snap["master_face"]["normal"][1].get<double>(), 1.0, 1e-9) << "the tower's top";
  EXPECT_NEAR(snap["slave_face"]["normal"][1].get<double>(), -1.0, 1e-9) << "the roofs' cap";
  EXPECT_GT(snap["fit"]["slave_covered"].get<double>(), 0.9);

  const app::Composition doc = app::load_composition(out);
  const auto b1 = app::instance_world_mesh(doc, 1).bounding_box();
  const auto b2 = app::instance_world_mesh(doc, 2).bounding_box();
  const auto b3 = app::instance_world_mesh(doc, 3).bounding_box();
  EXPECT_NEAR(b2.min.y, b1.max.y, 1e-6 * b1.diagonal()) << "the tower stands on the temple's cap";
  EXPECT_NEAR(b3.min.y, b2.max.y, 1e-6 * b2.diagonal()) << "the roofs stand on the tower";
  const auto png = dir / "real.png";
  ASSERT_EQ(run("render " + quote(out) + " --out " + quote(png) + " --size 320x240", dir).exit_code, 0);
}
