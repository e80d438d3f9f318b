#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "commands.hpp"
#include "test_support.hpp"

using clitest::quote;
using clitest::run;

namespace {

// dir/cube.obj: a cube of six quads, `size` a side.
std::filesystem::path write_cube_obj(const std::filesystem::path& dir, double size = 1.0) {
  return clitest::write_box_obj(dir / "cube.obj", size, size, size);
}

}  // namespace

TEST(Cli, HelpListsEveryCommandAndEachExplainsItself) {
  const auto dir = testsupport::scratch_dir("cli_help");
  const auto top = run("--help", dir);
  EXPECT_EQ(top.exit_code, 0);
  for (const auto& c : app::subcommands()) {
    EXPECT_NE(top.out.find(c.spec().name), std::string::npos) << c.spec().name;
    const auto r = run(c.spec().name + " --help", dir);
    EXPECT_EQ(r.exit_code, 0) << c.spec().name;
    EXPECT_NE(r.out.find("usage: archcollage " + c.spec().name), std::string::npos) << r.out;
  }
}

TEST(Cli, MistakesExitNonZeroWithAMessage) {
  const auto dir = testsupport::scratch_dir("cli_mistakes");
  auto r = run("frobnicate", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown command"), std::string::npos);
  r = run("info", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("needs MODEL"), std::string::npos) << r.err;
  r = run("render x.obj --out y.png --size 12by7", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--size: expected WxH"), std::string::npos) << r.err;
  // A number inside an action is named by the action, not as an option.
  r = run("compose add lib:1 move 1 a,b,c --out " + quote(dir / "x.archcollage"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("action 'move 1 a,b,c': 'a' is not a finite number"), std::string::npos) << r.err;
  // A composition where a model file is wanted: how to make one.
  ASSERT_EQ(run("compose add lib:1 --out " + quote(dir / "one.archcollage"), dir).exit_code, 0);
  r = run("cut " + quote(dir / "one.archcollage") + " --plane 0,1,0,0,1,0 --out-front " + quote(dir / "a.obj"), dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is a composition, and this takes a model file; write one with: archcollage compose --from"),
            std::string::npos)
      << r.err;
  r = run("library show abc", dir);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("component ID: 'abc' is not a whole number"), std::string::npos) << r.err;
  r = run("info " + quote(dir / "no-such-model.obj"), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no-such-model.obj"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(Cli, InfoJsonDescribesACube) {
  const auto dir = testsupport::scratch_dir("cli_info");
  const auto r = run("info --json " + quote(write_cube_obj(dir, 2.0)), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["vertices"], 8);
  EXPECT_EQ(j["faces"], 6);
  EXPECT_EQ(j["triangles"], 12);
  EXPECT_EQ(j["normals"], 6);
  EXPECT_EQ(j["planar_regions"], 6);
  EXPECT_EQ(j["boundary_edges"], 0);
  EXPECT_EQ(j["bbox"]["min"], nlohmann::json::array({0.0, 0.0, 0.0}));
  EXPECT_EQ(j["bbox"]["max"], nlohmann::json::array({2.0, 2.0, 2.0}));
}

TEST(Cli, CutWritesTwoClosedParts) {
  const auto dir = testsupport::scratch_dir("cli_cut");
  const auto cube = write_cube_obj(dir);
  const auto r = run("cut " + quote(cube) + " --plane 0,0.25,0,0,1,0 --out-front " + quote(dir / "top.obj") +
                         " --out-back " + quote(dir / "bottom.ply") + " --json",
                     dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["loops_cut"], 1);
  EXPECT_EQ(j["caps_made"], 2);
  EXPECT_TRUE(j["open_chains"].empty());
  EXPECT_EQ(j["boundary_edges"]["front_after"], 0);
  // 12 triangles: too few for stage clocks, so only the total is reported.
  EXPECT_TRUE(j["time_ms"].contains("total"));
  EXPECT_GE(j["time_ms"]["total"].get<double>(), 0.0);
  EXPECT_FALSE(j["time_ms"].contains("classify"));
  for (const char* part : {"top.obj", "bottom.ply"}) {
    const auto info = run("info --json " + quote(dir / part), dir);
    ASSERT_EQ(info.exit_code, 0) << info.err;
    const auto ij = nlohmann::json::parse(info.out);
    EXPECT_EQ(ij["boundary_edges"], 0) << part;
    EXPECT_EQ(ij["faces"], 6) << part << ": four split walls, the untouched end and the cap";
  }
  const auto top = nlohmann::json::parse(run("info --json " + quote(dir / "top.obj"), dir).out);
  EXPECT_NEAR(top["bbox"]["min"][1].get<double>(), 0.25, 1e-6);

  const auto bad = run("cut " + quote(cube) + " --plane 0,0,0,0,0,0 --out-front " + quote(dir / "x.obj"), dir);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("normal is zero"), std::string::npos) << bad.err;
}

TEST(Cli, LibraryAddListShowRelabelExportRemove) {
  const auto dir = testsupport::scratch_dir("cli_library");
  const auto cube = write_cube_obj(dir, 3.0);
  auto r = run("library add " + quote(cube) + " --cut 0,1,0,0,1,0 --cut 0,2,0,0,1,0 --name tower --no-thumbnails --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto added = nlohmann::json::parse(r.out);
  ASSERT_EQ(added["components"].size(), 3u);
  EXPECT_EQ(added["components"][0]["label"], "bottom");
  EXPECT_EQ(added["components"][1]["label"], "central");
  EXPECT_EQ(added["components"][2]["label"], "top");
  const int top_id = added["components"][2]["id"];

  // A new per-user library starts as a copy of the built-in one, so first
  // launch has full palettes; the added model comes on top.
  r = run("library list --label top --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int tower_tops = 0, builtin_tops = 0;
  for (const auto& c : nlohmann::json::parse(r.out)) {
    EXPECT_EQ(c["label"], "top");
    (c["model"] == "tower" ? tower_tops : builtin_tops)++;
  }
  EXPECT_EQ(tower_tops, 1);
  EXPECT_GE(builtin_tops, 10);

  r = run("library relabel " + std::to_string(top_id) + " side", dir);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("is now labelled side"), std::string::npos) << r.out;
  r = run("library show " + std::to_string(top_id) + " --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["label"], "side");
  EXPECT_EQ(nlohmann::json::parse(r.out)["suggested_label"], "top");

  r = run("library export " + std::to_string(top_id) + " --out " + quote(dir / "top.glb"), dir);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("exported component " + std::to_string(top_id)), std::string::npos) << r.out;
  const auto info = nlohmann::json::parse(run("info --json " + quote(dir / "top.glb"), dir).out);
  EXPECT_NEAR(info["bbox"]["min"][1].get<double>(), 2.0, 1e-6);

  EXPECT_EQ(run("library remove " + std::to_string(top_id), dir).exit_code, 0);
  r = run("library show " + std::to_string(top_id), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no component with id"), std::string::npos) << r.err;
  EXPECT_EQ(run("library relabel 1 roof", dir).exit_code, 1);
}

// A model of faces without area cannot become components; a piece of no area
// is left out with a note.
TEST(Cli, LibraryAddRefusesWhatHasNoArea) {
  const auto dir = testsupport::scratch_dir("cli_library_no_area");
  const auto flat = dir / "collinear.obj";
  {
    std::ofstream f(flat);
    f << "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n";
  }
  auto r = run("library add " + quote(flat) + " --no-thumbnails", dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("collinear.obj: no face has any area"), std::string::npos) << r.err;

  // A box from y = 1 to 2, and below the cut a triangle on one line.
  const auto box_and_sliver = dir / "box_and_sliver.obj";
  {
    std::ofstream f(box_and_sliver);
    for (int i = 0; i < 8; ++i) f << "v " << (i & 1) << " " << 1 + ((i >> 1) & 1) << " " << ((i >> 2) & 1) << "\n";
    f << "v 0 0 0\nv 1 0 0\nv 2 0 0\n";
    f << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\nf 9 10 11\n";
  }
  r = run("library add " + quote(box_and_sliver) + " --cut 0,0.5,0,0,1,0 --no-thumbnails --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto components = nlohmann::json::parse(r.out)["components"];
  ASSERT_EQ(components.size(), 1u) << r.out;
  EXPECT_EQ(components[0]["faces"], 6);
  r = run("library add " + quote(box_and_sliver) + " --cut 0,0.5,0,0,1,0 --no-thumbnails", dir);
  EXPECT_NE(r.out.find("note: 1 piece has no area"), std::string::npos) << r.out;
}

// What a cut could not do is said in words that tell what it means, and
// only what happened.
TEST(Cli, LibraryAddSaysWhatTheCutsCouldNotDo) {
  const auto dir = testsupport::scratch_dir("cli_library_notes");
  // The cube without its x = 3 wall: a horizontal cut line runs across the
  // other three walls and does not close.
  const auto open_box = dir / "open_box.obj";
  {
    std::ofstream f(open_box);
    for (int i = 0; i < 8; ++i) f << "v " << 3 * (i & 1) << " " << 3 * ((i >> 1) & 1) << " " << 3 * ((i >> 2) & 1) << "\n";
    f << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\n";
  }
  auto r = run("library add " + quote(open_box) + " --cut 0,1,0,0,1,0 --no-thumbnails", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("note: 1 cut line does not close"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("rectangle"), std::string::npos) << r.out;

  // A small rectangle over the x = 0 wall: the loop crosses its border.
  r = run("library add " + quote(write_cube_obj(dir, 3.0)) + " --cut 0,1,1.5,0,1,0,0.5,0.5,0,0,1 --no-thumbnails", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("note: 1 cut loop crosses the border"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("does not close"), std::string::npos) << r.out;

  // A clean cut of a model in a unit it was given: nothing to note.
  r = run("library add " + quote(write_cube_obj(dir, 3.0)) + " --cut 0,1,0,0,1,0 --units m --no-thumbnails", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("note:"), std::string::npos) << r.out;
}
