// The composer window (archcollage gui), driven by --script under Xvfb: the
// script actions go through the same code as the mouse and the panels, and
// the tests check what the GUI saved and what the window showed.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <csignal>
#include <cstdlib>
#include <chrono>
#include <fstream>
#include <iostream>
#include <iterator>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <thread>
#include <algorithm>
#include <array>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "component_library.hpp"
#include "composition.hpp"
#include "composition_geometry.hpp"
#include "engine/png.hpp"
#include "paints.hpp"
#include "tools/atomic_file.hpp"
#include "tools/mesh_io.hpp"
#include "tools/mesh_measures.hpp"
#include "tools/transform.hpp"
#include "test_support.hpp"

using clitest::quote;
using clitest::run;

namespace {


// A bottom and a central component, from the test's private copy of the
// built-in library: of one building when `same_building` (Add then puts the
// central back where it sat on the bottom), else of two.
struct Parts {
  std::int64_t bottom = 0, central = 0;
  tools::PolygonMesh bottom_mesh, central_mesh;
};

Parts stacking_parts(const std::filesystem::path& dir, bool same_building = false) {
  // Any command creates the private library as a copy of the built-in one.
  const auto r = run("library list", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  app::ComponentLibrary library(dir / "library.sqlite");
  const auto bottoms = library.list("bottom");
  const auto centrals = library.list("central");
  Parts p;
  for (const auto& b : bottoms)
    for (const auto& c : centrals)
      if (!p.bottom && (b.model_id == c.model_id) == same_building) p.bottom = b.id, p.central = c.id;
  if (p.bottom) p.bottom_mesh = library.mesh(p.bottom), p.central_mesh = library.mesh(p.central);
  return p;
}

// The highest face looking straight up, if there is one.
std::optional<tools::PolygonMesh::Index> highest_upward_face(const tools::PolygonMesh& mesh) {
  std::optional<tools::PolygonMesh::Index> top;
  for (tools::PolygonMesh::Index f = 0; f < mesh.face_count(); ++f)
    if (mesh.face_normal(f).y > 0.999 && (!top || mesh.face_centroid(f).y > mesh.face_centroid(*top).y)) top = f;
  return top;
}

// A central part to deform: its highest upward face and a bulge height of a
// fifth of its size. (Fails the test, through ASSERT_NO_FATAL_FAILURE, when
// the built-in library has no such part.)
struct FaceToDeform {
  Parts parts;
  tools::PolygonMesh::Index face = 0;
  double height = 0.0;
};
void face_to_deform(const std::filesystem::path& dir, FaceToDeform& out) {
  out.parts = stacking_parts(dir);
  ASSERT_NE(out.parts.bottom, 0);
  const auto top = highest_upward_face(out.parts.central_mesh);
  ASSERT_TRUE(top) << "central part has no horizontal top face";
  out.face = *top;
  out.height = 0.2 * out.parts.central_mesh.bounding_box().diagonal();
}

void write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
}

std::string gui(const std::filesystem::path& script, const std::filesystem::path& png) {
  return "gui --size 900x600 --script " + quote(script) + " --screenshot " + quote(png);
}

// Writes `script` to dir/NAME.txt and runs it in the composer (a screenshot
// to dir/NAME.png at the end); fails the test on a non-zero exit or any
// validation message. Call through ASSERT_NO_FATAL_FAILURE.
void run_gui_script(const std::filesystem::path& dir, const std::string& name, const std::string& script) {
  write(dir / (name + ".txt"), script);
  const auto r = run(gui(dir / (name + ".txt"), dir / (name + ".png")), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
}

// Pixels whose colour is clearly the paint's hue (the shading scales all channels alike).
std::size_t pixels_like(const engine::RgbaImage& image, double r, double g, double b) {
  std::size_t n = 0;
  for (std::uint32_t y = 0; y < image.height; ++y)
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const auto p = image.at(x, y);
      const double sum = double(p[0]) + p[1] + p[2];
      if (sum < 60) continue;
      const double want = r + g + b;
      const double err = std::abs(p[0] / sum - r / want) + std::abs(p[1] / sum - g / want) +
                         std::abs(p[2] / sum - b / want);
      if (err < 0.03) ++n;
    }
  return n;
}

}  // namespace

// The paper's loop: load a base, load the next part (it lands next to the
// master and becomes its slave), drag it close and let go: it snaps, in one
// undoable step. Snapping the saved result again must change nothing.
TEST(GuiComposer, DraggedPartSnapsOntoItsMaster) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_snap");
  const Parts parts = stacking_parts(dir);
  ASSERT_NE(parts.bottom, 0) << "the built-in library has no bottom and central part of one building";

  const auto saved = dir / "snapped.archcollage", unsnapped = dir / "placed.archcollage";
  write(dir / "snap.txt", "add " + std::to_string(parts.bottom) + "\nadd " + std::to_string(parts.central) +
                              "\nsave " + unsnapped.string() + "\ndrag 0.01 0 0.01\nrelease\nsave " +
                              saved.string() + "\n");
  const auto png = dir / "snap.png";
  const auto r = run(gui(dir / "snap.txt", png), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;

  // Before the drag the part sat next to its master with a gap: not snapped.
  const app::Composition before = app::load_composition(unsnapped);
  ASSERT_EQ(before.instances().size(), 2u);
  const app::InstanceId base = before.instances()[0].id, part = before.instances()[1].id;
  EXPECT_EQ(before.instance(part).master, base);
  const double size = parts.bottom_mesh.bounding_box().diagonal();
  EXPECT_GT(glm::length(app::snap_instances(before, base, part).translation), 1e-3 * size);

  const app::Composition after = app::load_composition(saved);
  ASSERT_EQ(after.instances().size(), 2u);
  EXPECT_NE(after.instance(part).transform, before.instance(part).transform);
  const tools::SnapResult again = app::snap_instances(after, base, part);
  EXPECT_LT(glm::length(again.translation), 1e-6 * size) << "the part was left where it was dragged, not snapped";
  EXPECT_NEAR(again.scale, 1.0, 1e-9);
  EXPECT_NEAR(glm::dot(again.master_face.normal, again.slave_face.normal), -1.0, 1e-9) << "faces not opposed";
  EXPECT_LT(glm::length(again.master_face.centroid - again.slave_face.centroid), 1e-6 * size);
  // The two faces lie in one plane.
  for (const auto& loop : again.slave_face.boundary)
    for (const auto& p : loop)
      EXPECT_NEAR(glm::dot(p - again.master_face.centroid, again.master_face.normal), 0.0, 1e-6 * size);

  const auto image = engine::read_image(png);
  EXPECT_EQ(image.width, 900u);
  EXPECT_EQ(image.height, 600u);
}

// Parts of one building go back together: a central part added onto the
// bottom it was cut from sits where it sat on it (snapping it changes
// nothing); a top added onto that bottom, which it never touched, is placed
// above it the usual way, with a gap.
TEST(GuiComposer, APartAddedOntoItsOwnBuildingsNeighbourGoesBackInPlace) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_same_building");
  const Parts parts = stacking_parts(dir, true);
  ASSERT_NE(parts.bottom, 0) << "the built-in library has no bottom and central part of one building";
  app::ComponentLibrary library(dir / "library.sqlite");
  std::int64_t top = 0;
  for (const auto& t : library.list("top"))
    if (t.model_id == library.summary(parts.bottom).model_id) top = t.id;
  ASSERT_NE(top, 0);
  const auto both = dir / "both.archcollage", apart = dir / "apart.archcollage";
  write(dir / "add.txt", "add " + std::to_string(parts.bottom) + "\nadd " + std::to_string(parts.central) +
                             "\nsave " + both.string() + "\nnew\nadd " + std::to_string(parts.bottom) +
                             "\nadd " + std::to_string(top) + "\nsave " + apart.string() + "\n");
  const auto r = run(gui(dir / "add.txt", dir / "add.png"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const app::Composition together = app::load_composition(both);
  ASSERT_EQ(together.instances().size(), 2u);
  const app::InstanceId base = together.instances()[0].id, part = together.instances()[1].id;
  const double size = parts.bottom_mesh.bounding_box().diagonal();
  EXPECT_EQ(together.instance(part).transform, together.instance(base).transform) << "as in the building";
  const tools::SnapResult again = app::snap_instances(together, base, part);
  EXPECT_LT(glm::length(again.translation), 1e-9 * size);
  EXPECT_NEAR(again.scale, 1.0, 1e-9);

  const app::Composition separate = app::load_composition(apart);
  ASSERT_EQ(separate.instances().size(), 2u);
  const auto bottom_box = app::instance_world_mesh(separate, separate.instances()[0].id).bounding_box();
  const auto top_box = app::instance_world_mesh(separate, separate.instances()[1].id).bounding_box();
  EXPECT_GT(top_box.min.y, bottom_box.max.y) << "above, with a gap";
}

// A central part of two pieces (a building's block and its tower, cut
// through both) and the tower's top: dragged to just over the tower, the top
// snaps onto the tower, where the centroid line of the two parts (it runs
// from between the pieces) would have turned it onto another face.
TEST(GuiComposer, APartDraggedOverOnePieceOfItsMasterSnapsThere) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_two_pieces");
  {
    // y up: a 10 x 2 x 10 block and a 2 x 8 x 2 tower beside it.
    std::ofstream f(dir / "block_and_tower.obj");
    for (auto [x0, y0, z0, x1, y1, z1] : {std::array{0, 0, 0, 10, 2, 10}, std::array{12, 0, 4, 14, 8, 6}})
      for (int i = 0; i < 8; ++i)
        f << "v " << (i & 1 ? x1 : x0) << " " << (i & 2 ? y1 : y0) << " " << (i & 4 ? z1 : z0) << "\n";
    for (int b : {0, 8})
      for (const char* quad : {"1 3 4 2", "5 6 8 7", "1 2 6 5", "3 7 8 4", "1 5 7 3", "2 4 8 6"}) {
        f << "f";
        std::istringstream in(quad);
        for (int v; in >> v;) f << " " << v + b;
        f << "\n";
      }
  }
  const auto added = run("library add " + quote(dir / "block_and_tower.obj") +
                             " --cut 0,1,0,0,1,0 --cut 0,5,0,0,1,0 --no-thumbnails --json",
                         dir);
  ASSERT_EQ(added.exit_code, 0) << added.err;
  std::int64_t central = 0, top = 0;
  const auto components = nlohmann::json::parse(added.out)["components"];
  for (const auto& c : components) {
    if (c["label"] == "central") central = c["id"].get<std::int64_t>();
    if (c["label"] == "top") top = c["id"].get<std::int64_t>();
  }
  ASSERT_TRUE(central && top) << added.out;

  // First the parts as Add places them: the top above the middle of the central part.
  const auto placed = dir / "placed.archcollage", snapped = dir / "snapped.archcollage";
  write(dir / "place.txt", "add " + std::to_string(central) + "\nadd " + std::to_string(top) + "\nsave " +
                               placed.string() + "\n");
  auto r = run(gui(dir / "place.txt", dir / "place.png"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const app::Composition before = app::load_composition(placed);
  ASSERT_EQ(before.instances().size(), 2u);
  const app::InstanceId base = before.instances()[0].id, part = before.instances()[1].id;
  const tools::Aabb tower = app::instance_world_mesh(before, base).bounding_box();  // the tower is its right end
  const tools::Aabb held = app::instance_world_mesh(before, part).bounding_box();
  // Over the tower's top (x 12..14 of the block's 0..14), 0.3 above it.
  const tools::Vec3 over_tower(tower.max.x - 1.0, tower.max.y + 0.3, tower.center().z);
  const tools::Vec3 delta = over_tower - tools::Vec3(held.center().x, held.min.y, held.center().z);
  write(dir / "drag.txt", "open " + placed.string() + "\nselect " + std::to_string(part) + "\ndrag " +
                              std::to_string(delta.x) + " " + std::to_string(delta.y) + " " + std::to_string(delta.z) +
                              "\nrelease\nsave " + snapped.string() + "\n");
  r = run(gui(dir / "drag.txt", dir / "drag.png"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;

  const app::Composition after = app::load_composition(snapped);
  const tools::Aabb landed = app::instance_world_mesh(after, part).bounding_box();
  EXPECT_NEAR(landed.min.y, tower.max.y, 1e-9 * tower.diagonal()) << "stands on the tower";
  EXPECT_NEAR(landed.center().x, tower.max.x - 1.0, 1e-9 * tower.diagonal()) << "over the tower";
  EXPECT_NEAR(landed.size().y, held.size().y, 1e-9 * tower.diagonal()) << "upright, not turned or scaled";
}

// Dragging a master carries the part snapped onto it: the stack moves as one,
// in one undoable step, and the part stays snapped.
TEST(GuiComposer, DraggingAMasterCarriesItsSlave) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_carry");
  const Parts parts = stacking_parts(dir);
  ASSERT_NE(parts.bottom, 0);
  const auto snapped = dir / "snapped.archcollage", moved = dir / "moved.archcollage",
             undone = dir / "undone.archcollage";
  // Instance 1 is the bottom part, 2 the central part (its slave).
  ASSERT_NO_FATAL_FAILURE(run_gui_script(dir, "carry",
                                         "add " + std::to_string(parts.bottom) + "\nadd " + std::to_string(parts.central) +
                                             "\ndrag 0.01 0 0.01\nrelease\nsave " + snapped.string() +
                                             "\nselect 1\ndrag 3 0 -2\nrelease\nsave " + moved.string() +
                                             "\nundo\nsave " + undone.string() + "\n"));

  const app::Composition before = app::load_composition(snapped), after = app::load_composition(moved);
  const app::InstanceId base = before.instances()[0].id, part = before.instances()[1].id;
  ASSERT_EQ(before.instance(part).master, base);
  const tools::Vec3 shift = after.instance(base).transform.translation - before.instance(base).transform.translation;
  EXPECT_LT(glm::length(shift - tools::Vec3(3, 0, -2)), 1e-9);
  const tools::Vec3 carried = after.instance(part).transform.translation - before.instance(part).transform.translation;
  EXPECT_LT(glm::length(carried - shift), 1e-9) << "the slave was left behind";
  const double size = parts.bottom_mesh.bounding_box().diagonal();
  EXPECT_LT(glm::length(app::snap_instances(after, base, part).translation), 1e-6 * size) << "no longer snapped";
  EXPECT_EQ(app::load_composition(undone).state(), before.state()) << "one undo did not put the stack back";
}

// Turning and resizing (the Turn and Size buttons): about the vertical
// through the part's centroid and about its bottom centre, carrying its
// slave, one undo step each.
TEST(GuiComposer, TurningAndResizingAPartCarryItsSlaveAndUndo) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_turn_scale");
  const Parts parts = stacking_parts(dir);
  ASSERT_NE(parts.bottom, 0);
  const auto placed = dir / "placed.archcollage", turned = dir / "turned.archcollage",
             edited = dir / "edited.archcollage", undone = dir / "undone.archcollage";
  ASSERT_NO_FATAL_FAILURE(run_gui_script(dir, "turn",
                                         "add " + std::to_string(parts.bottom) + "\nadd " + std::to_string(parts.central) +
                                             "\nsave " + placed.string() + "\nturn 1 90\nsave " + turned.string() +
                                             "\nscale 1 1.5\nsave " + edited.string() + "\nundo\nundo\nsave " +
                                             undone.string() + "\n"));

  const app::Composition before = app::load_composition(placed), after = app::load_composition(edited);
  const app::InstanceId base = before.instances()[0].id, part = before.instances()[1].id;
  const double size = parts.bottom_mesh.bounding_box().diagonal();
  // The base: a quarter turn about +y and half as large again, standing where it stood.
  const tools::Transform& t = after.instance(base).transform;
  const tools::Quat quarter = glm::angleAxis(std::numbers::pi / 2, tools::Vec3(0, 1, 0));
  EXPECT_NEAR(std::abs(glm::dot(t.rotation, quarter * before.instance(base).transform.rotation)), 1.0, 1e-12);
  EXPECT_NEAR(t.scale.x, 1.5 * before.instance(base).transform.scale.x, 1e-12);
  // Turned where it stands (its centroid stays), then scaled about its bottom centre.
  const app::Composition turned_doc = app::load_composition(turned);
  EXPECT_LT(glm::length(turned_doc.world_centroid(base) - before.world_centroid(base)), 1e-9 * size);
  const tools::Aabb b0 = app::instance_world_mesh(turned_doc, base).bounding_box();
  const tools::Aabb b1 = app::instance_world_mesh(after, base).bounding_box();
  EXPECT_NEAR(b1.min.y, b0.min.y, 1e-9 * size) << "it no longer stands where it stood";
  EXPECT_NEAR(b1.size().y, 1.5 * b0.size().y, 1e-9 * size);
  EXPECT_LT(glm::length(tools::Vec2(b1.center().x - b0.center().x, b1.center().z - b0.center().z)), 1e-9 * size);
  // The slave went along: the same pose relative to its master.
  const tools::Transform rel0 = tools::compose(tools::inverse(before.instance(base).transform), before.instance(part).transform);
  const tools::Transform rel1 = tools::compose(tools::inverse(after.instance(base).transform), after.instance(part).transform);
  EXPECT_LT(glm::length(rel1.translation - rel0.translation), 1e-9 * size) << "the slave was left behind";
  EXPECT_NEAR(std::abs(glm::dot(rel1.rotation, rel0.rotation)), 1.0, 1e-12);
  EXPECT_EQ(app::load_composition(undone).state(), before.state()) << "two undos did not put it back";
}

// The selected part's buttons on keys: R turns a quarter (Shift+R back), +
// and - size by 10%, S snaps it onto its master, M makes it the master.
TEST(GuiComposer, KeysTurnSizeSnapAndMakeMasterTheSelectedPart) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_keys");
  const Parts parts = stacking_parts(dir);
  ASSERT_NE(parts.bottom, 0);
  const auto placed = dir / "placed.archcollage", turned = dir / "turned.archcollage", smaller = dir / "smaller.archcollage",
             back = dir / "back.archcollage", moved = dir / "moved.archcollage", snapped = dir / "snapped.archcollage",
             master = dir / "master.archcollage";
  ASSERT_NO_FATAL_FAILURE(run_gui_script(
      dir, "keys",
      "add " + std::to_string(parts.bottom) + "\nadd " + std::to_string(parts.central) + "\nselect 2\nsave " +
          placed.string() + "\nkey r\nsave " + turned.string() + "\nkey minus\nsave " + smaller.string() +
          "\nkey r shift\nkey plus\nsave " + back.string() + "\ndrag 30 0 30\nrelease\nsave " + moved.string() +
          "\nkey s\nsave " + snapped.string() +
          "\nselect 1\nkey m\nsave " + master.string() + "\n"));
  const app::Composition before = app::load_composition(placed);
  const app::InstanceId base = before.instances()[0].id, part = before.instances()[1].id;
  const tools::Transform& t0 = before.instance(part).transform;
  const tools::Quat quarter = glm::angleAxis(std::numbers::pi / 2, tools::Vec3(0, 1, 0));
  const tools::Transform t1 = app::load_composition(turned).instance(part).transform;
  EXPECT_NEAR(std::abs(glm::dot(t1.rotation, quarter * t0.rotation)), 1.0, 1e-12) << "R did not turn a quarter";
  EXPECT_NEAR(app::load_composition(smaller).instance(part).transform.scale.x, t0.scale.x / 1.1, 1e-12);
  const tools::Transform t3 = app::load_composition(back).instance(part).transform;
  EXPECT_NEAR(std::abs(glm::dot(t3.rotation, t0.rotation)), 1.0, 1e-12) << "Shift+R did not turn it back";
  EXPECT_NEAR(t3.scale.x, t0.scale.x, 1e-12) << "+ did not undo -";
  const app::Composition snapped_doc = app::load_composition(snapped);
  const double size = parts.bottom_mesh.bounding_box().diagonal();
  EXPECT_GT(glm::length(app::snap_instances(app::load_composition(moved), base, part).translation), 1e-3 * size)
      << "the drag away left it snapped";
  EXPECT_LT(glm::length(app::snap_instances(snapped_doc, base, part).translation), 1e-6 * size) << "S did not snap";
  EXPECT_EQ(app::load_composition(master).state().active_master, base) << "M did not make it the master";
}

// Texture mode draws every part in its paint (cement when it has none); the
// paints are stored in the instances and both parts show in the window.
TEST(GuiComposer, TextureModePaintsBothParts) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_paint");
  const Parts parts = stacking_parts(dir);
  ASSERT_NE(parts.bottom, 0);
  const auto saved = dir / "painted.archcollage";
  write(dir / "paint.txt", "add " + std::to_string(parts.bottom) + "\nadd " + std::to_string(parts.central) +
                               "\nsnap\nmode texture\npaint 1 brick\npaint 2 copper\nsave " + saved.string() +
                               "\nexport " + (dir / "painted.obj").string() + "\n");
  const auto png = dir / "paint.png";
  const auto r = run(gui(dir / "paint.txt", png), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;

  const app::Composition doc = app::load_composition(saved);
  ASSERT_EQ(doc.instances().size(), 2u);
  EXPECT_EQ(doc.instances()[0].texture, "brick");
  EXPECT_EQ(doc.instances()[1].texture, "copper");

  const auto image = engine::read_image(png);
  const glm::vec4 brick = *app::paint_colour("brick"), copper = *app::paint_colour("copper");
  EXPECT_GT(pixels_like(image, brick.r, brick.g, brick.b), 500u) << "no brick-coloured part in the window";
  EXPECT_GT(pixels_like(image, copper.r, copper.g, copper.b), 500u) << "no copper-coloured part in the window";

  // File > Export keeps the paints: their images beside the model, which refers to them.
  for (const char* paint : {"brick", "copper"})
    EXPECT_TRUE(std::filesystem::exists(dir / "painted-textures" / (std::string(paint) + ".png"))) << paint;
  const tools::PolygonMesh exported = tools::import_mesh(dir / "painted.obj").mesh;
  EXPECT_TRUE(exported.has_uvs());
}

// Deforming the top face pushes its four central control points along the
// face normal; the saved deformation reproduces the bulge: a bicubic patch
// with the central offsets h peaks at (3/4)^2 h in the middle of the face.
TEST(GuiComposer, DeformedFaceBulgesAlongItsNormal) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_deform");
  FaceToDeform target;
  ASSERT_NO_FATAL_FAILURE(face_to_deform(dir, target));
  const Parts& parts = target.parts;
  const tools::PolygonMesh& mesh = parts.central_mesh;
  const tools::PolygonMesh::Index top = target.face;
  const double top_y = mesh.face_centroid(top).y;
  const double h = target.height;

  const auto saved = dir / "deformed.archcollage";
  write(dir / "deform.txt", "add " + std::to_string(parts.central) + "\ndeform 1 " + std::to_string(top) + " " +
                                std::to_string(h) + " 10\nsave " + saved.string() + "\n");
  const auto png = dir / "deform.png";
  const auto r = run(gui(dir / "deform.txt", png), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;

  const app::Composition doc = app::load_composition(saved);
  ASSERT_EQ(doc.instances().size(), 1u);
  ASSERT_EQ(doc.instances()[0].deformations.size(), 1u);
  const tools::PolygonMesh deformed = app::instance_local_mesh(doc, doc.instances()[0].id);
  EXPECT_GT(deformed.face_count(), mesh.face_count());
  EXPECT_NEAR(deformed.bounding_box().max.y, top_y + 0.5625 * h, 1e-6 * h);
}

// Undo and redo in the script restore the document exactly as the Edit menu does.
// A model textured from an image file (as downloaded kit models are): its
// parts show the texture in the composer, not their material's plain colour.
static void expect_part_shows_texture(const std::string& test, bool embedded) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir(test);
  const auto box = embedded ? clitest::write_embedded_texture_box(dir, 40, 200, 60)
                            : clitest::write_textured_box(dir, 40, 200, 60);
  const auto added = run("library add " + quote(box) + " --cut 0,0.5,0,0,1,0 --no-thumbnails --json", dir);
  ASSERT_EQ(added.exit_code, 0) << added.err;
  const auto components = nlohmann::json::parse(added.out).at("components");
  ASSERT_EQ(components.size(), 2u);
  const std::int64_t part = components[0].at("id").get<std::int64_t>();
  write(dir / "texture.txt", "add " + std::to_string(part) + "\nframe\n");
  const auto png = dir / "texture.png";
  const auto r = run(gui(dir / "texture.txt", png), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
  EXPECT_GT(pixels_like(engine::read_image(png), 40, 200, 60), 2000u) << "the part is not drawn with its texture";
}

TEST(GuiComposer, PartsShowTheirModelsTexture) { expect_part_shows_texture("gui_source_texture", false); }

// Embedded textures come from the library, which keeps them with the model.
TEST(GuiComposer, PartsShowTheirModelsEmbeddedTexture) { expect_part_shows_texture("gui_embedded_texture", true); }

// A saved composition carries its parts' textures: reopened after the
// model's image file and the library are gone, it still shows them.
TEST(GuiComposer, AReopenedCompositionShowsItsTexturesWithoutTheLibrary) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_carried_texture");
  const auto box = clitest::write_textured_box(dir, 40, 200, 60);
  const auto added = run("library add " + quote(box) + " --cut 0,0.5,0,0,1,0 --no-thumbnails --json", dir);
  ASSERT_EQ(added.exit_code, 0) << added.err;
  const std::int64_t part = nlohmann::json::parse(added.out).at("components").at(0).at("id").get<std::int64_t>();
  const auto doc = dir / "textured.archcollage";
  write(dir / "save.txt", "add " + std::to_string(part) + "\nsave " + doc.string() + "\nquit\n");
  auto r = run("gui --size 900x600 --script " + quote(dir / "save.txt"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::filesystem::remove(dir / "box.png");
  std::filesystem::remove(dir / "library.sqlite");  // the next run starts from the built-in one

  write(dir / "open.txt", "frame\n");
  const auto png = dir / "reopened.png";
  r = run("gui " + quote(doc) + " --size 900x600 --script " + quote(dir / "open.txt") + " --screenshot " + quote(png), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("texture not shown"), std::string::npos) << r.err;
  EXPECT_GT(pixels_like(engine::read_image(png), 40, 200, 60), 2000u) << "the part is not drawn with its texture";
}

// The palette's find box narrows the pages to the components that match:
// one thumbnail for a query only one component matches, a full page without.
TEST(GuiComposer, FindingInThePaletteShowsOnlyTheMatches) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_palette_find");
  ASSERT_EQ(run("library list", dir).exit_code, 0);  // the private copy of the built-in library
  write(dir / "find.txt", "find colonnaded TOP\nwait 2\nscreenshot " + (dir / "found.png").string() +
                              "\nfind\nwait 2\nscreenshot " + (dir / "all.png").string() + "\nquit\n");
  const auto r = run("gui --size 900x700 --script " + quote(dir / "find.txt"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Rows of the palette column showing a thumbnail's light grey background.
  auto thumbnail_rows = [](const engine::RgbaImage& image) {
    std::size_t rows = 0;
    for (std::uint32_t y = 0; y < image.height; ++y) {
      const auto p = image.at(30, y);
      rows += p[0] > 140 && p[2] > 150 && std::abs(int(p[0]) - int(p[2])) < 25;
    }
    return rows;
  };
  const std::size_t found = thumbnail_rows(engine::read_image(dir / "found.png"));
  const std::size_t all = thumbnail_rows(engine::read_image(dir / "all.png"));
  EXPECT_GT(found, 30u) << "the match is not shown";
  EXPECT_LT(found, 100u) << "more than the one match is shown";
  EXPECT_GT(all, 4 * found) << "clearing the box does not bring the full page back";
}

TEST(GuiComposer, UndoAndRedoAddingAPart) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_undo");
  const Parts parts = stacking_parts(dir);
  ASSERT_NE(parts.bottom, 0);
  const auto undone = dir / "undone.archcollage", redone = dir / "redone.archcollage";
  write(dir / "undo.txt", "add " + std::to_string(parts.bottom) + "\nadd " + std::to_string(parts.central) +
                              "\nundo\nsave " + undone.string() + "\nredo\nsave " + redone.string() + "\nexport " +
                              (dir / "both.obj").string() + "\n");
  const auto r = run(gui(dir / "undo.txt", dir / "undo.png"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const app::Composition a = app::load_composition(undone);
  ASSERT_EQ(a.instances().size(), 1u);
  EXPECT_EQ(a.state().active_master, a.instances()[0].id);
  const app::Composition b = app::load_composition(redone);
  ASSERT_EQ(b.instances().size(), 2u);
  EXPECT_EQ(b.state().active_master, b.instances()[1].id);
  EXPECT_EQ(b.instances()[1].master, b.instances()[0].id);

  // File > Export writes the composition as one model.
  const auto model = tools::import_mesh(dir / "both.obj").mesh;
  EXPECT_GE(model.face_count(), parts.bottom_mesh.face_count() + parts.central_mesh.face_count());
  EXPECT_GT(model.bounding_box().size().y, parts.central_mesh.bounding_box().size().y);
}

// File > New on a modified composition asks first: "no" keeps the parts,
// "yes" empties it; once saved, New asks nothing.
TEST(GuiComposer, NewAsksBeforeDiscardingUnsavedChanges) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_discard");
  const Parts parts = stacking_parts(dir);
  ASSERT_NE(parts.bottom, 0);
  const auto kept = dir / "kept.archcollage", emptied = dir / "emptied.archcollage", saved = dir / "saved.archcollage",
             fresh = dir / "fresh.archcollage", asking = dir / "asking.png";
  write(dir / "discard.txt", "add " + std::to_string(parts.bottom) + "\nnew\nscreenshot " + asking.string() +
                                 "\ndiscard no\nsave " + kept.string() + "\nadd " + std::to_string(parts.central) +
                                 "\nnew\ndiscard yes\nsave " + emptied.string() + "\nadd " +
                                 std::to_string(parts.bottom) + "\nsave " + saved.string() + "\nnew\nsave " +
                                 fresh.string() + "\n");
  const auto r = run(gui(dir / "discard.txt", dir / "discard.png"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(app::load_composition(kept).instances().size(), 1u);
  EXPECT_EQ(app::load_composition(emptied).instances().size(), 0u);
  EXPECT_EQ(app::load_composition(saved).instances().size(), 1u);
  EXPECT_EQ(app::load_composition(fresh).instances().size(), 0u) << "New after saving should not have asked";
  EXPECT_TRUE(std::filesystem::exists(asking));
}

// A script mistake or an unreadable composition is reported (naming the file
// and line) before any window opens;
// a failing action stops the session with exit code 1.
TEST(GuiComposer, ScriptErrorsNameTheLine) {
  const auto dir = testsupport::scratch_dir("gui_script_errors");
  write(dir / "bad.txt", "# comment\n\nfly 1 2\n");
  auto r = run("gui --script " + quote(dir / "bad.txt"), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.txt:3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("fly"), std::string::npos) << r.err;
  r = run("gui --script " + quote(dir / "missing.txt"), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("missing.txt"), std::string::npos) << r.err;

  write(dir / "damaged.archcollage", "{\"format\": \"archcollage-composition\"");
  r = run("gui " + quote(dir / "damaged.archcollage"), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("damaged.archcollage"), std::string::npos) << r.err;

  REQUIRE_DISPLAY();
  write(dir / "unknown_id.txt", "select 42\n");
  r = run("gui --size 400x300 --script " + quote(dir / "unknown_id.txt"), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("line 1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("42"), std::string::npos) << r.err;

  // Numbers beyond what an action takes are errors, not wrapped integers
  // (a double past int's range is undefined behaviour to convert).
  for (const auto& [line, says] : {std::pair<std::string, std::string>{"wait 1e30", "frame count"},
                                   {"wait -3", "frame count"},
                                   {"add 1e300", "component id"},
                                   {"add 2.5", "component id"},
                                   {"select 1e30", "not an id"}}) {
    write(dir / "range.txt", line + "\nquit\n");
    r = run("gui --size 400x300 --script " + quote(dir / "range.txt"), dir);
    EXPECT_EQ(r.exit_code, 1) << line;
    EXPECT_NE(r.err.find(says), std::string::npos) << line << ": " << r.err;
  }
}

namespace {

bool wait_for(const std::filesystem::path& file, int seconds) {
  for (int i = 0; i < seconds * 10; ++i) {
    if (std::filesystem::exists(file)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

// Drives a running composer with real X input. Each event is followed by a
// wait for two frames the composer reports (ARCHCOLLAGE_FRAME_COUNTER): by
// then it has polled and handled the event, however slow the machine.
class XInput {
 public:
  XInput(std::filesystem::path counter, std::string pid) : counter_(std::move(counter)) {
    const std::string find = "xdotool search --sync --onlyvisible --pid " + pid + " | head -1";
    FILE* out = popen(find.c_str(), "r");
    char line[64] = {};
    if (out && std::fgets(line, sizeof line, out)) window_ = std::string(line, std::strcspn(line, "\n"));
    if (out) pclose(out);
  }
  [[nodiscard]] bool found() const { return !window_.empty(); }
  /// `xdotool COMMAND` (with `--window W` after mousemove), then two frames.
  void send(const std::string& command) {
    std::string full = "xdotool " + command;
    if (command.rfind("mousemove", 0) == 0) full = "xdotool mousemove --window " + window_ + command.substr(9);
    ASSERT_EQ(std::system(full.c_str()), 0) << full;
    ASSERT_TRUE(wait_frames(2)) << "the composer drew no frames after: " << full;
  }

 private:
  long long frames() const {
    std::ifstream in(counter_);
    long long n = -1;
    in >> n;
    return in ? n : -1;
  }
  bool wait_frames(long long n) const {
    const long long from = frames();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
      if (frames() >= from + n && from >= 0) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }
  std::filesystem::path counter_;
  std::string window_;
};

}  // namespace

// The real mouse path: xdotool presses on the part in the middle of the view
// and shift-drags it a few pixels towards its master; on release it snaps,
// and that is ONE undoable step (one undo puts it back where it was placed).
// Each event waits for drawn frames, never for time, and the drag is made
// once: an input lost on the way is a failure.
TEST(GuiComposer, MouseDragSnapsInOneUndoableStep) {
  REQUIRE_DISPLAY();
  if (std::system("command -v xdotool >/dev/null 2>&1") != 0) GTEST_SKIP() << "xdotool is not installed";
  const auto dir = testsupport::scratch_dir("gui_mouse");
  const Parts parts = stacking_parts(dir);
  ASSERT_NE(parts.bottom, 0);
  const auto placed = dir / "placed.archcollage", dragged = dir / "dragged.archcollage",
             undone = dir / "undone.archcollage";
  write(dir / "mouse.txt", "add " + std::to_string(parts.bottom) + "\nadd " + std::to_string(parts.central) +
                               "\nframe 2\nsave " + placed.string() + "\nwait 3\ntouch " + (dir / "ready").string() +
                               "\nawait " + (dir / "go").string() + "\nsave " + dragged.string() + "\nundo\nsave " +
                               undone.string() + "\ntouch " + (dir / "done").string() + "\n");
  const std::string launch = "ARCHCOLLAGE_VALIDATION=1 ARCHCOLLAGE_FRAME_COUNTER=" + quote(dir / "frames") +
                             " ARCHCOLLAGE_LIBRARY=" + quote(dir / "library.sqlite") + " " + quote(ARCHCOLLAGE_EXE) +
                             " gui --size 900x600 --script " + quote(dir / "mouse.txt") + " --screenshot " +
                             quote(dir / "mouse.png") + " >" + quote(dir / "out.txt") + " 2>" + quote(dir / "err.txt") +
                             " </dev/null & echo $! >" + quote(dir / "pid");
  ASSERT_EQ(std::system(launch.c_str()), 0);
  ASSERT_TRUE(wait_for(dir / "ready", 60)) << "the composer did not get ready";
  std::string pid;
  std::ifstream(dir / "pid") >> pid;
  XInput input(dir / "frames", pid);
  ASSERT_TRUE(input.found()) << "no visible composer window";
  // The viewport's middle lies between the palette (270 px) and the inspector (280 px).
  const int x = (270 + 900 - 280) / 2, y = 300;
  auto at = [](int px, int py) { return " " + std::to_string(px) + " " + std::to_string(py); };
  ASSERT_NO_FATAL_FAILURE(input.send("mousemove" + at(x, y)));
  ASSERT_NO_FATAL_FAILURE(input.send("keydown shift"));
  ASSERT_NO_FATAL_FAILURE(input.send("mousedown 1"));
  for (int step = 1; step <= 4; ++step) ASSERT_NO_FATAL_FAILURE(input.send("mousemove" + at(x, y + 2 * step)));
  ASSERT_NO_FATAL_FAILURE(input.send("mouseup 1"));
  ASSERT_NO_FATAL_FAILURE(input.send("keyup shift"));
  write(dir / "go", "go\n");
  ASSERT_TRUE(wait_for(dir / "done", 60)) << "the script did not finish";
  for (int i = 0; i < 100 && std::system(("kill -0 " + pid + " 2>/dev/null").c_str()) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::ifstream err_file(dir / "err.txt");
  const std::string err((std::istreambuf_iterator<char>(err_file)), std::istreambuf_iterator<char>());
  EXPECT_EQ(err.find("validation"), std::string::npos) << err;

  const app::Composition before = app::load_composition(placed);
  const app::Composition after = app::load_composition(dragged);
  const app::InstanceId base = before.instances()[0].id, part = before.instances()[1].id;
  ASSERT_NE(after.instance(part).transform, before.instance(part).transform) << "the mouse drag moved nothing";
  EXPECT_EQ(after.instance(base).transform, before.instance(base).transform);
  const double size = parts.bottom_mesh.bounding_box().diagonal();
  EXPECT_LT(glm::length(app::snap_instances(after, base, part).translation), 1e-6 * size) << "not snapped";
  EXPECT_EQ(app::load_composition(undone).instance(part).transform, before.instance(part).transform)
      << "one undo did not undo the whole drag";
}

// The file panel with the real mouse: a double click on a folder enters it
// and nothing more (the decoy that then lies under the pointer stays
// closed); a double click on a file opens it.
TEST(GuiComposer, FilePanelDoubleClicksEnterAFolderThenOpenAFile) {
  REQUIRE_DISPLAY();
  if (std::system("command -v xdotool >/dev/null 2>&1") != 0) GTEST_SKIP() << "xdotool is not installed";
  const auto dir = testsupport::scratch_dir("gui_file_clicks");
  const Parts parts = stacking_parts(dir);
  ASSERT_NE(parts.bottom, 0);
  std::filesystem::create_directories(dir / "models");
  const auto decoy = dir / "models" / "a_decoy.archcollage", inner = dir / "models" / "inner.archcollage";
  const std::string bottom = std::to_string(parts.bottom), central = std::to_string(parts.central);
  // inner: one part; the decoy: two; the document left open: three.
  const std::string script = "add " + bottom + "\nsave " + inner.string() + "\nadd " + central + "\nsave " +
                             decoy.string() + "\nadd " + bottom + "\nsave " + (dir / "outer.archcollage").string() +
                             "\nfile-panel open\nwait 3\ntouch " + (dir / "ready").string() + "\nawait " +
                             (dir / "go").string() + "\nsave " + (dir / "tried.archcollage").string() + "\nquit\n";
  write(dir / "clicks.txt", script);
  const std::string launch = "ARCHCOLLAGE_VALIDATION=1 ARCHCOLLAGE_FRAME_COUNTER=" + quote(dir / "frames") +
                             " ARCHCOLLAGE_LIBRARY=" + quote(dir / "library.sqlite") + " " + quote(ARCHCOLLAGE_EXE) +
                             " gui --size 1280x800 --script " + quote(dir / "clicks.txt") + " >" +
                             quote(dir / "out.txt") + " 2>" + quote(dir / "err.txt") + " </dev/null & echo $! >" +
                             quote(dir / "pid");
  ASSERT_EQ(std::system(launch.c_str()), 0);
  ASSERT_TRUE(wait_for(dir / "ready", 60)) << "the composer did not get ready";
  std::string pid;
  std::ifstream(dir / "pid") >> pid;
  XInput input(dir / "frames", pid);
  ASSERT_TRUE(input.found()) << "no visible composer window";
  // The panel sits in the middle of a 1280 x 800 window: its listing's first
  // row at y = 301 (the folder, then in it the decoy), the second at 318. A
  // double click is two clicks 80 ms apart, within ImGui's double-click time.
  ASSERT_NO_FATAL_FAILURE(input.send("mousemove 640 700"));
  ASSERT_NO_FATAL_FAILURE(input.send("mousemove 430 301"));
  ASSERT_NO_FATAL_FAILURE(input.send("click --repeat 2 --delay 80 1"));
  ASSERT_NO_FATAL_FAILURE(input.send("mousemove 430 318"));
  ASSERT_NO_FATAL_FAILURE(input.send("click --repeat 2 --delay 80 1"));
  write(dir / "go", "go\n");
  const auto tried = dir / "tried.archcollage";
  ASSERT_TRUE(wait_for(tried, 60)) << "the script did not save";
  const std::size_t opened = app::load_composition(tried).instances().size();
  for (int i = 0; i < 100 && std::system(("kill -0 " + pid + " 2>/dev/null").c_str()) == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::ifstream err_file(dir / "err.txt");
  const std::string err((std::istreambuf_iterator<char>(err_file)), std::istreambuf_iterator<char>());
  EXPECT_EQ(err.find("validation"), std::string::npos) << err;
  EXPECT_NE(opened, 2u) << "the double click on the folder also opened the decoy beneath it";
  EXPECT_EQ(opened, 1u) << "the double-clicked file was not opened";
}

namespace {

struct Highlight {
  std::size_t pixels = 0;
  double mean_y = 0.0;
};

// The preview's highlight colour (orange) in the palette panel, the left 270 pixels.
Highlight palette_highlight(const engine::RgbaImage& image) {
  Highlight h;
  for (std::uint32_t y = 0; y < image.height; ++y)
    for (std::uint32_t x = 0; x < std::min<std::uint32_t>(270, image.width); ++x) {
      const auto p = image.at(x, y);
      if (p[0] > 120 && p[0] > p[1] + 40 && p[1] > p[2] + 25) ++h.pixels, h.mean_y += y;
    }
  if (h.pixels) h.mean_y /= double(h.pixels);
  return h;
}

}  // namespace

// Paper Figure 6: the palette shows where a component sits in its source
// model, that component highlighted among the model's others: a bottom part
// lights up below where its model's central part does.
TEST(GuiComposer, PaletteShowsAComponentInItsSourceModel) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_source_preview");
  const Parts parts = stacking_parts(dir, true);  // one model, so one preview shows both
  ASSERT_NE(parts.bottom, 0);
  std::array<Highlight, 2> seen;
  for (int k = 0; k < 2; ++k) {
    const auto id = k == 0 ? parts.bottom : parts.central;
    const auto script = dir / ("preview" + std::to_string(k) + ".txt");
    write(script, "preview " + std::to_string(id) + "\nwait 2\n");
    const auto png = dir / ("preview" + std::to_string(k) + ".png");
    const auto r = run("gui --size 900x760 --script " + quote(script) + " --screenshot " + quote(png), dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
    seen[k] = palette_highlight(engine::read_image(png));
    EXPECT_GT(seen[k].pixels, 150u) << "component " << id << " is not highlighted below the palette";
  }
  EXPECT_GT(seen[0].mean_y, seen[1].mean_y + 5.0) << "the bottom part should light up lower in the model";

  // Nothing previewed, nothing highlighted.
  write(dir / "none.txt", "wait 2\n");
  const auto r = run("gui --size 900x760 --script " + quote(dir / "none.txt") + " --screenshot " + quote(dir / "none.png"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(palette_highlight(engine::read_image(dir / "none.png")).pixels, 20u);
}

// While a face of a painted part is being deformed, the part is previewed in
// its paint, not in its source colours.
TEST(GuiComposer, APaintedPartStaysPaintedWhileAFaceIsDeformed) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_deform_painted");
  FaceToDeform target;
  ASSERT_NO_FATAL_FAILURE(face_to_deform(dir, target));
  write(dir / "deform.txt", "add " + std::to_string(target.parts.central) +
                                "\nmode texture\npaint 1 copper\nmode normal\ndeform 1 " + std::to_string(target.face) +
                                " " + std::to_string(target.height) + "\nwait 2\n");
  const auto png = dir / "deform.png";
  const auto r = run(gui(dir / "deform.txt", png), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
  const glm::vec4 copper = *app::paint_colour("copper");
  EXPECT_GT(pixels_like(engine::read_image(png), copper.r, copper.g, copper.b), 500u)
      << "the part being deformed is not shown in its paint";
}

// File > Segment a model: a model file cut in the window goes into the
// library as labelled components, a bounded cut cutting only the tower its
// rectangle holds, and the window shows the pieces by label with the planes.
TEST(GuiComposer, SegmentingAModelFileAddsItsPiecesToTheLibrary) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_segment");
  // Two towers 30 m and 10 m tall, 10 m apart (an OBJ states no unit: metres).
  const auto model = dir / "towers.obj";
  {
    std::ofstream f(model);
    int base = 1;
    for (const auto& [x0, height] : {std::pair{0.0, 30.0}, std::pair{20.0, 10.0}}) {
      for (int i = 0; i < 8; ++i)
        f << "v " << x0 + 10.0 * (i & 1) << " " << height * ((i >> 1) & 1) << " " << 10.0 * ((i >> 2) & 1) << "\n";
      for (const std::array<int, 4>& q : {std::array{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2},
                                          {1, 3, 7, 5}})
        f << "f " << base + q[0] << " " << base + q[1] << " " << base + q[2] << " " << base + q[3] << "\n";
      base += 8;
    }
  }
  // Across y at a quarter of the height (7.5 m), within a rectangle round the
  // tall tower only: x from -3 to 13 m of the 30, all of z.
  const auto png = dir / "segment.png";
  write(dir / "segment.txt", "segment-open " + model.string() + "\nsegment-cut y 0.25 0.1667 0.5 0.2667 0.6\nwait 2\n" +
                                 "screenshot " + png.string() + "\nsegment-add towers\nquit\n");
  const auto r = run("gui --size 1000x800 --script " + quote(dir / "segment.txt"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;

  app::ComponentLibrary library(dir / "library.sqlite");
  std::vector<app::ComponentSummary> pieces;
  for (const auto& c : library.list())
    if (c.model_name == "towers") pieces.push_back(c);
  ASSERT_EQ(pieces.size(), 2u);
  for (const auto& c : pieces) {
    const tools::Aabb box = library.mesh(c.id).bounding_box();
    if (c.label == "top") {
      EXPECT_NEAR(box.min.y, 7.5, 1e-9);
      EXPECT_NEAR(box.max.y, 30.0, 1e-9);
      EXPECT_NEAR(box.max.x, 10.0, 1e-9) << "the short tower was cut too";
    } else {
      EXPECT_EQ(c.label, "bottom");
      EXPECT_NEAR(box.max.y, 10.0, 1e-9) << "the short tower was cut too";
      EXPECT_NEAR(box.max.x, 30.0, 1e-9);
    }
    EXPECT_TRUE(c.has_thumbnail);
  }
  // The window's preview: the top in orange, the bottom in green, the plane in yellow.
  const auto image = engine::read_image(png);
  EXPECT_GT(pixels_like(image, 0.95, 0.55, 0.15), 100u) << "no top piece in the preview";
  EXPECT_GT(pixels_like(image, 0.35, 0.70, 0.35), 100u) << "no bottom piece in the preview";
  EXPECT_GT(pixels_like(image, 1.0, 0.9, 0.1), 30u) << "no cut plane in the preview";
}

// A tilted cut (along a roof's slope, say): the plane leans about x, and
// each piece's cap faces along the leaning normal.
TEST(GuiComposer, ATiltedCutInTheSegmentWindowLeansThePlane) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_segment_tilt");
  const auto model = clitest::write_box_obj(dir / "cube.obj", 10, 10, 10);  // 10 m, an OBJ: metres
  ASSERT_NO_FATAL_FAILURE(
      run_gui_script(dir, "tilt", "segment-open " + model.string() + "\nsegment-cut y 0.5 tilt 30\nsegment-add wedge\nquit\n"));
  app::ComponentLibrary library(dir / "library.sqlite");
  const double a = 30.0 * std::numbers::pi / 180.0;
  const tools::Vec3 leaning(0.0, std::cos(a), std::sin(a));  // (0, 1, 0) turned 30 degrees about x
  int pieces = 0;
  for (const auto& c : library.list()) {
    if (c.model_name != "wedge") continue;
    ++pieces;
    const tools::PolygonMesh mesh = library.mesh(c.id);
    // The plane passes through the cube's centre: half the cube each side.
    EXPECT_NEAR(tools::mesh_volume(mesh), 500.0, 1e-6) << c.name;
    // The cap: the face along the leaning normal (the top's faces down it), 10 by 10 / cos 30.
    const tools::Vec3 cap_normal = c.label == "top" ? -leaning : leaning;
    double cap_area = 0.0;
    for (tools::PolygonMesh::Index f = 0; f < mesh.face_count(); ++f)
      if (glm::dot(mesh.face_normal(f), cap_normal) > 1.0 - 1e-9) cap_area += mesh.face_area(f);
    EXPECT_NEAR(cap_area, 100.0 / std::cos(a), 1e-6) << c.name;
  }
  EXPECT_EQ(pieces, 2);
}

// The file panels as a person uses them, clicking through folders: Save as
// into a folder, Open from it, and the Segment window's model chooser.
TEST(GuiComposer, FilePanelsSaveOpenAndChooseAModelByClickingThroughFolders) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_file_panels");
  const Parts parts = stacking_parts(dir);
  ASSERT_NE(parts.bottom, 0);
  std::filesystem::create_directories(dir / "projects");
  std::filesystem::create_directories(dir / "models" / "kit");
  clitest::write_box_obj(dir / "models" / "kit" / "block.obj", 10, 10, 10);  // a 10 m cube
  const auto reopened = dir / "reopened.archcollage";
  // The panels start where the document is (saved once into dir), then where one was last.
  ASSERT_NO_FATAL_FAILURE(run_gui_script(
      dir, "panels",
      "add " + std::to_string(parts.bottom) + "\nadd " + std::to_string(parts.central) + "\nsave " +
          (dir / "untitled.archcollage").string() +
          "\nfile-panel save\nbrowse projects\nbrowse-ok\nnew\nfile-panel open\nbrowse untitled.archcollage\nbrowse-ok\n"
          "save " + reopened.string() +
          "\nfile-panel segment\nbrowse models\nbrowse kit\nbrowse block.obj\nbrowse-ok\n"
          "segment-cut y 0.5\nsegment-add block\nquit\n"));
  ASSERT_TRUE(std::filesystem::exists(dir / "projects" / "untitled.archcollage")) << "Save as did not save into the folder";
  const app::Composition saved = app::load_composition(dir / "projects" / "untitled.archcollage");
  EXPECT_EQ(saved.instances().size(), 2u);
  EXPECT_EQ(app::load_composition(reopened).state(), saved.state()) << "Open did not open what was saved";
  app::ComponentLibrary library(dir / "library.sqlite");
  int blocks = 0;
  for (const auto& c : library.list())
    if (c.model_name == "block") {
      ++blocks;
      EXPECT_NEAR(c.size.value_or(tools::Vec3(0)).y, 5.0, 1e-9) << c.name;
    }
  EXPECT_EQ(blocks, 2) << "the chosen model was not segmented";

  // A click on what the folder does not hold fails the script, naming it.
  write(dir / "bad.txt", "file-panel open\nbrowse nothing.archcollage\nquit\n");
  const auto r = run(gui(dir / "bad.txt", dir / "bad.png"), dir);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("(browse): no 'nothing.archcollage' in /"), std::string::npos) << r.err;
}

// Work survives a crash: the composer autosaves, is killed with SIGKILL, and
// the next start recovers every edit up to the last autosave.
TEST(GuiComposer, WorkSurvivesAKillAndIsRecoveredOnTheNextStart) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_autosave_kill");
  const Parts parts = stacking_parts(dir);
  ASSERT_NE(parts.bottom, 0);
  const auto autosave_dir = dir / "autosave";
  // Three edits, saved after each (ARCHCOLLAGE_AUTOSAVE_EDITS=1); then the
  // script waits, and the test kills the composer.
  write(dir / "work.txt", "add " + std::to_string(parts.bottom) + "\nadd " + std::to_string(parts.central) +
                              "\nturn 2 90\nwait 100000\n");
  const std::string env = "ARCHCOLLAGE_VALIDATION=1 ARCHCOLLAGE_LIBRARY=" + quote(dir / "library.sqlite") +
                          " ARCHCOLLAGE_AUTOSAVE_DIR=" + quote(autosave_dir) + " ARCHCOLLAGE_AUTOSAVE_EDITS=1 ";
  const std::string start = env + quote(ARCHCOLLAGE_EXE) + " gui --size 900x600 --script " + quote(dir / "work.txt") +
                            " >" + quote(dir / "first.out") + " 2>&1 & echo $! >" + quote(dir / "pid");
  ASSERT_EQ(std::system(start.c_str()), 0);
  std::ifstream pid_file(dir / "pid");
  pid_t pid = 0;
  pid_file >> pid;
  ASSERT_GT(pid, 0);
  // Waits for the event (the third edit in the recovery file), not for time.
  const auto recovery = autosave_dir / ("session-" + std::to_string(pid) + ".archcollage");
  bool turned = false;
  for (int k = 0; k < 1200 && !turned; ++k) {
    try {
      const app::Composition saved = app::load_composition(recovery);
      turned = saved.instances().size() == 2 && saved.instances()[1].transform.rotation.y > 0.5;
    } catch (const std::exception&) {
    }
    if (!turned) std::this_thread::sleep_for(std::chrono::milliseconds(50));  // polling a file, not timing the GUI
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  ASSERT_TRUE(turned) << "no autosave with the three edits appeared; the composer said: "
                      << tools::read_file(dir / "first.out");
  ASSERT_TRUE(std::filesystem::exists(recovery)) << "the killed session's file is gone";

  // The next start offers it; recovering and saving gives every edit back.
  write(dir / "recover.txt", "recover\nsave " + (dir / "recovered.archcollage").string() + "\nquit\n");
  const auto r = run("gui --size 900x600 --script " + quote(dir / "recover.txt"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const app::Composition recovered = app::load_composition(dir / "recovered.archcollage");
  ASSERT_EQ(recovered.instances().size(), 2u);
  EXPECT_EQ(*recovered.asset(recovered.instances()[0].component).library_id, parts.bottom);
  EXPECT_EQ(*recovered.asset(recovered.instances()[1].component).library_id, parts.central);
  // Turned 90 degrees about the vertical: the quaternion (cos 45, 0, sin 45, 0).
  const tools::Quat q = recovered.instances()[1].transform.rotation;
  EXPECT_NEAR(std::abs(q.w), std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(std::abs(q.y), std::sqrt(0.5), 1e-9);
  EXPECT_FALSE(std::filesystem::exists(recovery)) << "the recovered file is still offered";
}

// The Collage window through the script: a run from a massing puts its parts
// in the document as library components in one undo step, a candidate swap
// is one more, and a cancelled run leaves the document as it was.
TEST(GuiComposer, CollageFromAMassingSwapAndCancel) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_collage");
  const auto listed = run("library list", dir);  // the private copy of the built-in library
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  app::ComponentLibrary library(dir / "library.sqlite");
  std::set<std::int64_t> centrals;
  for (const auto& c : library.list("central")) centrals.insert(c.id);
  ASSERT_FALSE(centrals.empty());
  const auto out = dir / "collage.archcollage", swapped = dir / "swapped.archcollage", undone = dir / "undone.archcollage";
  ASSERT_NO_FATAL_FAILURE(run_gui_script(dir, "collage",
                                         "collage-target massing 30x12x18; 6x6x30 at 24,6\n"
                                         "collage-elements central\n"
                                         "collage-param max-elements 6\n"
                                         "collage-run\ncollage-wait\n"
                                         "save " + out.string() + "\n"
                                         "select 1\ncollage-swap 1\n"
                                         "save " + swapped.string() + "\n"
                                         "undo\nundo\n"
                                         "save " + undone.string() + "\n"
                                         // A new target: field and matching again, seconds of work to cancel.
                                         "collage-target massing 20x20x20\n"
                                         "collage-run\ncollage-cancel\ncollage-wait\n"
                                         "save " + (dir / "cancelled.archcollage").string() + "\nquit\n"));
  const app::Composition doc = app::load_composition(out);
  ASSERT_FALSE(doc.instances().empty()) << "the collage placed nothing";
  ASSERT_LE(doc.instances().size(), 6u);
  // Every part is a library central, standing within the massing (30 x 12 m
  // block and a 6 m tower, 30 m high, at x 0..30, z 0..12), give or take a fifth.
  for (const app::Instance& i : doc.instances()) {
    const auto& asset = doc.asset(i.component);
    ASSERT_TRUE(asset.library_id.has_value());
    EXPECT_TRUE(centrals.count(*asset.library_id)) << "not one of the chosen elements: " << *asset.library_id;
    const tools::Vec3 c = app::instance_world_mesh(doc, i.id).bounding_box().center();
    EXPECT_GT(c.x, -6.0);
    EXPECT_LT(c.x, 36.0);
    EXPECT_GT(c.y, -6.0);
    EXPECT_LT(c.y, 36.0);
    EXPECT_GT(c.z, -6.0);
    EXPECT_LT(c.z, 18.0);
  }
  // The swap changed part 1 (its component or its pose), nothing else.
  const app::Composition after_swap = app::load_composition(swapped);
  ASSERT_EQ(after_swap.instances().size(), doc.instances().size());
  const app::Instance& before = doc.instances()[0];
  const app::Instance& after = after_swap.instances()[0];
  EXPECT_TRUE(before.component != after.component || !(before.transform == after.transform)) << "the swap changed nothing";
  for (std::size_t k = 1; k < doc.instances().size(); ++k)
    EXPECT_EQ(doc.instances()[k].transform, after_swap.instances()[k].transform);
  // Two undos: the swap, then the whole collage.
  EXPECT_TRUE(app::load_composition(undone).instances().empty());
  // The cancelled run added nothing.
  EXPECT_TRUE(app::load_composition(dir / "cancelled.archcollage").instances().empty());
}

// The paper's region controls: a kept part survives a region edit as it was,
// a disregarded one is gone from its spot, and the edit is one undo step.
TEST(GuiComposer, CollageKeepAndDisregardAPart) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_collage_regions");
  ASSERT_EQ(run("library list", dir).exit_code, 0);
  const auto first = dir / "first.archcollage", edited = dir / "edited.archcollage", undone = dir / "undone.archcollage";
  ASSERT_NO_FATAL_FAILURE(run_gui_script(dir, "regions",
                                         "collage-target massing 30x12x18; 6x6x30 at 24,6\n"
                                         "collage-elements central\n"
                                         "collage-param max-elements 6\n"
                                         "collage-run\ncollage-wait\n"
                                         "save " + first.string() + "\n"
                                         "collage-keep 2\ncollage-disregard 1\n"
                                         "save " + edited.string() + "\n"
                                         "undo\n"
                                         "save " + undone.string() + "\nquit\n"));
  const app::Composition before = app::load_composition(first);
  ASSERT_GE(before.instances().size(), 2u) << "too few parts to edit";
  const app::Composition after = app::load_composition(edited);
  auto has = [](const app::Composition& doc, const app::Instance& part) {
    for (const app::Instance& i : doc.instances())
      if (i.component == part.component && i.transform == part.transform) return true;
    return false;
  };
  EXPECT_TRUE(has(after, before.instances()[1])) << "the kept part moved or went";
  EXPECT_FALSE(has(after, before.instances()[0])) << "the disregarded part is still there";
  const app::Composition back = app::load_composition(undone);
  ASSERT_EQ(back.instances().size(), before.instances().size());
  for (const app::Instance& i : before.instances()) EXPECT_TRUE(has(back, i)) << "undo did not bring back " << i.name;
}

// View > the collage styles in the composer window: the same two
// intersecting parts drawn standard and with depth darkening differ, and
// darkening never brightens a pixel.
TEST(GuiComposer, CollageStylesInTheViewMenu) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_styles");
  const Parts parts = stacking_parts(dir);
  ASSERT_NE(parts.bottom, 0);
  const std::string setup = "add " + std::to_string(parts.bottom) + "\nadd " + std::to_string(parts.central) +
                            "\nselect 2\ndrag 0 -2 0\nrelease\nselect 1\nkey escape\nframe\nwait 2\n";
  ASSERT_NO_FATAL_FAILURE(run_gui_script(dir, "standard", setup + "style standard\nwait 2\n"));
  ASSERT_NO_FATAL_FAILURE(run_gui_script(dir, "darkened", setup + "style depth-darkening\nwait 2\n"));
  ASSERT_NO_FATAL_FAILURE(run_gui_script(dir, "back", setup + "style back-to-front\nwait 2\n"));
  const auto standard = engine::read_image(dir / "standard.png");
  const auto darkened = engine::read_image(dir / "darkened.png");
  ASSERT_EQ(standard.pixels.size(), darkened.pixels.size());
  std::size_t darker = 0, brighter = 0;
  for (std::size_t i = 0; i + 3 < standard.pixels.size(); i += 4) {
    const int a = standard.pixels[i] + standard.pixels[i + 1] + standard.pixels[i + 2];
    const int b = darkened.pixels[i] + darkened.pixels[i + 1] + darkened.pixels[i + 2];
    darker += b + 30 < a;
    brighter += b > a + 30;
  }
  EXPECT_GT(darker, 200u) << "depth darkening darkened nothing";
  EXPECT_LT(brighter, darker / 20 + 10) << "depth darkening brightened pixels";
}

// The collage is computed off the UI thread: while it runs the window keeps
// drawing at its usual pace. What is asserted: the run spans many frames
// (it is not computed inside one), and no frame while the worker is busy —
// the result's arrival in the document and the 8 frames after it, which
// draw the parameter navigation's views, included — takes more than 100 ms
// longer than the slowest frame of the same window, Collage window open,
// before the run (the machine's own pace, so a slow machine is accounted for).
TEST(GuiComposer, CollageRunKeepsTheWindowDrawing) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_collage_frames");
  ASSERT_EQ(run("library list", dir).exit_code, 0);
  const auto times = dir / "frames.txt";
  ::setenv("ARCHCOLLAGE_FRAME_TIMES", times.c_str(), 1);
  run_gui_script(dir, "frames",
                 "collage-target massing 24x10x16; 5x5x26 at 18,5\n"
                 "collage-elements central bottom\n"
                 "collage-param max-elements 8\n"
                 "wait 60\n"
                 "collage-run\ncollage-wait\n"
                 "wait 12\nquit\n");
  ::unsetenv("ARCHCOLLAGE_FRAME_TIMES");
  if (HasFatalFailure()) return;
  std::ifstream in(times);
  ASSERT_TRUE(in) << "no frame times written to " << times;
  std::vector<double> idle, busy;
  double ms = 0;
  int flag = 0;
  bool seen_busy = false;
  int after = 0;  // frames since the run ended: the neighbour views are drawn then
  for (int frame = 0; in >> ms >> flag; ++frame) {
    if (flag) {
      busy.push_back(ms);
      seen_busy = true;
    } else if (!seen_busy && frame >= 10) {  // the first frames build pipelines and fonts
      idle.push_back(ms);
    } else if (seen_busy && after++ < 8) {
      busy.push_back(ms);
    }
  }
  ASSERT_GE(idle.size(), 30u);
  ASSERT_GE(busy.size(), 5u) << "the run took " << busy.size() << " frames: was it computed in the UI thread?";
  const double slowest_idle = *std::max_element(idle.begin(), idle.end());
  const double slowest_busy = *std::max_element(busy.begin(), busy.end());
  std::cout << "frames before the run: " << idle.size() << ", slowest " << slowest_idle << " ms; during: " << busy.size()
            << ", slowest " << slowest_busy << " ms\n";
  EXPECT_LE(slowest_busy, slowest_idle + 100.0) << "a frame during the run took " << slowest_busy << " ms";
}

// A model file as the collage's target, chosen in the file panel as a
// person does ("Choose..." in the Collage window): a 30 m x 18 m x 12 m
// block written here, so its box is known without the importer. The parts'
// union must stand where the block is and be about its size.
TEST(GuiComposer, CollageOfAModelFileChosenInTheFilePanel) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_collage_file");
  ASSERT_EQ(run("library list", dir).exit_code, 0);
  std::filesystem::create_directories(dir / "targets");
  clitest::write_box_obj(dir / "targets" / "block.obj", 30, 18, 12);
  const auto out = dir / "collage.archcollage";
  ASSERT_NO_FATAL_FAILURE(run_gui_script(dir, "file",
                                         "collage-elements central bottom top\n"
                                         "collage-param max-elements 10\n"
                                         // Saved once, so the file panel starts in dir.
                                         "save " + (dir / "empty.archcollage").string() + "\n"
                                         "file-panel collage-target\nbrowse targets\nbrowse block.obj\nbrowse-ok\n"
                                         "collage-run\ncollage-wait\n"
                                         "save " + out.string() + "\nquit\n"));
  const app::Composition doc = app::load_composition(out);
  ASSERT_GE(doc.instances().size(), 2u) << "the collage placed too little";
  tools::Aabb all;
  for (const app::Instance& i : doc.instances()) all.extend(app::instance_world_mesh(doc, i.id).bounding_box());
  const tools::Vec3 want_min{0, 0, 0}, want_max{30, 18, 12};
  std::cout << "parts' box " << all.min.x << "," << all.min.y << "," << all.min.z << " to " << all.max.x << ","
            << all.max.y << "," << all.max.z << "\n";
  // Within a fifth of the block's largest side (6 m) at every face of the box.
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(all.min[axis], want_min[axis], 6.0) << "axis " << axis;
    EXPECT_NEAR(all.max[axis], want_max[axis], 6.0) << "axis " << axis;
  }

  // A file the importer cannot read ends the run with an error naming it, the document untouched.
  write(dir / "targets" / "broken.obj", "v 1 2\nf 1 2 3\n");
  const auto bad = dir / "bad.archcollage";
  write(dir / "broken.txt", "collage-target file " + (dir / "targets" / "broken.obj").string() +
                                "\ncollage-run\ncollage-wait\nsave " + bad.string() + "\nquit\n");
  const auto r = run(gui(dir / "broken.txt", dir / "broken.png"), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("broken.obj"), std::string::npos) << "the error does not name the file: " << r.err;
  EXPECT_TRUE(app::load_composition(bad).instances().empty());

  // A file that crashes Assimp's COLLADA reader: the worker dies, the
  // composer says so naming the file and goes on (it saves and quits).
  write(dir / "targets" / "houses.dae", testsupport::kCrashingCollada);
  const auto after_crash = dir / "after_crash.archcollage";
  write(dir / "crash.txt", "collage-target file " + (dir / "targets" / "houses.dae").string() +
                               "\ncollage-run\ncollage-wait\nsave " + after_crash.string() + "\nquit\n");
  const auto crashed = run(gui(dir / "crash.txt", dir / "crash.png"), dir);
  EXPECT_EQ(crashed.exit_code, 0) << crashed.err;
  EXPECT_NE(crashed.err.find("houses.dae"), std::string::npos) << crashed.err;
  EXPECT_TRUE(crashed.err.find("crashed") != std::string::npos || crashed.err.find("cannot be read") != std::string::npos)
      << crashed.err;
  EXPECT_TRUE(app::load_composition(after_crash).instances().empty());
}

// The parameter navigation (3D Collage, Figure 4): adopting the neighbour
// with max-elements one step up gives one part more than the run it started
// from and exactly the parts a run made directly with that value places;
// the step is one undo step back to the first run's parts.
TEST(GuiComposer, CollageNavigationAdoptsANeighboursParameters) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_collage_navigate");
  ASSERT_EQ(run("library list", dir).exit_code, 0);
  const std::string setup = "collage-target massing 30x12x18; 6x6x30 at 24,6\ncollage-elements central\n";
  const auto first = dir / "first.archcollage", stepped = dir / "stepped.archcollage", undone = dir / "undone.archcollage",
             direct = dir / "direct.archcollage";
  ASSERT_NO_FATAL_FAILURE(run_gui_script(dir, "navigate",
                                         setup + "collage-param max-elements 3\ncollage-run\ncollage-wait\nwait 3\n"
                                                 "save " + first.string() + "\n"
                                                 "collage-navigate max-elements up\nwait 3\n"
                                                 "save " + stepped.string() + "\nundo\n"
                                                 "save " + undone.string() + "\nquit\n"));
  ASSERT_NO_FATAL_FAILURE(run_gui_script(dir, "direct",
                                         setup + "collage-param max-elements 4\ncollage-run\ncollage-wait\n"
                                                 "save " + direct.string() + "\nquit\n"));
  const app::Composition a = app::load_composition(first), b = app::load_composition(stepped),
                         c = app::load_composition(direct);
  ASSERT_EQ(a.instances().size(), 3u) << "the first run did not place its 3 parts";
  EXPECT_EQ(b.instances().size(), 4u) << "the step up did not allow one part more";
  ASSERT_EQ(b.instances().size(), c.instances().size());
  for (std::size_t k = 0; k < b.instances().size(); ++k) {
    const app::Instance& x = b.instances()[k];
    const app::Instance& y = c.instances()[k];
    EXPECT_EQ(b.asset(x.component).library_id, c.asset(y.component).library_id) << "part " << k;
    const tools::Vec3 d = x.transform.translation - y.transform.translation;
    EXPECT_LT(std::sqrt(glm::dot(d, d)), 1e-6) << "part " << k << " stands elsewhere";
    EXPECT_LT(std::abs(std::abs(glm::dot(x.transform.rotation, y.transform.rotation)) - 1.0), 1e-9) << "part " << k;
    EXPECT_NEAR(x.transform.scale.x, y.transform.scale.x, 1e-9) << "part " << k;
  }
  const app::Composition back = app::load_composition(undone);
  ASSERT_EQ(back.instances().size(), a.instances().size());
  for (std::size_t k = 0; k < a.instances().size(); ++k)
    EXPECT_EQ(back.instances()[k].transform, a.instances()[k].transform);

  // Past a parameter's range the step is refused with the reason, the document unchanged.
  write(dir / "range.txt", setup + "collage-param max-elements 1\ncollage-run\ncollage-wait\n"
                                   "collage-navigate max-elements down\nquit\n");
  const auto r = run(gui(dir / "range.txt", dir / "range.png"), dir);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("max-elements cannot go down"), std::string::npos) << r.err;
}
