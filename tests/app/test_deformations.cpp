// An instance's deformations are typed in the document: parsed and checked
// once on load, written back in the same form on save.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>

#include "composition.hpp"
#include "composition_geometry.hpp"
#include "content/builtin_buildings.hpp"
#include "test_support.hpp"
#include "tools/atomic_file.hpp"
#include "undo_stack.hpp"

using namespace app;

namespace {

// A composition with one gabled house, its file written by the composer.
struct OneHouse {
  Composition doc;
  std::unique_ptr<UndoStack> undo;
  OneHouse() {
    undo = std::make_unique<UndoStack>(doc);
    ComponentAsset a;
    a.name = "house";
    a.label = "central";
    a.mesh = std::make_shared<const tools::PolygonMesh>(content::find_builtin_building("gabled-house")->generate());
    const std::string hash = doc.add_asset(std::move(a));
    undo->apply(add_instance(hash, "house", {}));
  }
};

// The highest face looking straight up.
tools::PolygonMesh::Index top_face(const tools::PolygonMesh& mesh) {
  std::optional<tools::PolygonMesh::Index> top;
  for (tools::PolygonMesh::Index f = 0; f < mesh.face_count(); ++f)
    if (mesh.face_normal(f).y > 0.999 && (!top || mesh.face_centroid(f).y > mesh.face_centroid(*top).y)) top = f;
  EXPECT_TRUE(top);
  return top.value_or(0);
}

// A deformation as files written before the list was typed hold it (what
// deformation_to_json wrote then, spelled out here by hand).
nlohmann::json old_style_deformation() {
  nlohmann::json offsets = nlohmann::json::array();
  for (int k = 0; k < 16; ++k) offsets.push_back(k == 5 ? nlohmann::json{0.0, 2.5, -0.125} : nlohmann::json{0.0, 0.0, 0.0});
  return {{"type", "bezier"},   {"seed_face", 4},   {"region_faces", {4}},
          {"corners", {0, 1, 2, 3}}, {"offsets", offsets}, {"resolution", {10, 12}}};
}

std::filesystem::path write_with_deformation(const std::filesystem::path& dir, const nlohmann::json& deformation) {
  OneHouse h;
  nlohmann::json j = composition_to_json(h.doc);
  j["instances"][0]["deformations"] = nlohmann::json::array({deformation});
  const auto path = dir / "house.archcollage";
  tools::write_file_atomically(path, j.dump(1) + "\n");
  return path;
}

}  // namespace

TEST(Deformations, CopiesShareAVersionAndEveryNewListHasItsOwn) {
  const Deformations none;
  EXPECT_EQ(none.version(), 0u);
  const Deformations one({tools::BezierDeformation{.seed_face = 3}});
  const Deformations copy = one;
  EXPECT_EQ(copy.version(), one.version());
  EXPECT_NE(one.version(), 0u);
  const Deformations changed = one.with(0, tools::BezierDeformation{.seed_face = 4});
  EXPECT_NE(changed.version(), one.version());
  EXPECT_EQ(changed[0].seed_face, 4u);
  EXPECT_EQ(one[0].seed_face, 3u) << "a list is never changed in place";
  const Deformations appended = one.with(1, tools::BezierDeformation{.seed_face = 5});
  ASSERT_EQ(appended.size(), 2u);
  EXPECT_EQ(appended[1].seed_face, 5u);
  // Equality is by the fields, not the version: a list made again equals it.
  EXPECT_EQ(Deformations({tools::BezierDeformation{.seed_face = 3}}), one);
  EXPECT_FALSE(changed == one);
}

TEST(Deformations, ADeformationSurvivesSaveAndLoadFieldByField) {
  const auto dir = testsupport::scratch_dir("deformations_round_trip");
  OneHouse h;
  const tools::PolygonMesh& mesh = h.doc.mesh_of(1);
  tools::BezierDeformation d = tools::make_bezier_deformation(mesh, top_face(mesh), 7, 5);
  d.offsets[1][1] = {0.25, 1.5, -0.75};
  d.offsets[2][2] = {0.0, 1.0 / 3.0, 0.0};  // not short in decimal: must come back to the last bit
  h.undo->apply(set_deformations(1, Deformations({d})));
  save_composition(h.doc, dir / "a.archcollage");
  const Composition back = load_composition(dir / "a.archcollage");
  ASSERT_EQ(back.instance(1).deformations.size(), 1u);
  const tools::BezierDeformation& e = back.instance(1).deformations[0];
  EXPECT_EQ(e.seed_face, d.seed_face);
  EXPECT_EQ(e.region_faces, d.region_faces);
  EXPECT_EQ(e.corners, d.corners);
  EXPECT_EQ(e.offsets, d.offsets);
  EXPECT_EQ(e.resolution_u, 7);
  EXPECT_EQ(e.resolution_v, 5);
  // The loaded document deforms the house as the saved one did, and saves the same bytes.
  const tools::PolygonMesh before = instance_local_mesh(h.doc, 1), after = instance_local_mesh(back, 1);
  ASSERT_EQ(after.vertex_count(), before.vertex_count());
  EXPECT_GT(after.vertex_count(), mesh.vertex_count()) << "the face was not deformed";
  for (tools::PolygonMesh::Index v = 0; v < before.vertex_count(); ++v) EXPECT_EQ(after.position(v), before.position(v));
  save_composition(back, dir / "b.archcollage");
  EXPECT_EQ(tools::read_file(dir / "b.archcollage"), tools::read_file(dir / "a.archcollage"));
}

TEST(Deformations, AFileFromBeforeTheTypedListLoadsAndSavesBackByteForByte) {
  const auto dir = testsupport::scratch_dir("deformations_old_file");
  const auto path = write_with_deformation(dir, old_style_deformation());
  const Composition doc = load_composition(path);
  ASSERT_EQ(doc.instance(1).deformations.size(), 1u);
  const tools::BezierDeformation& d = doc.instance(1).deformations[0];
  EXPECT_EQ(d.seed_face, 4u);
  EXPECT_EQ(d.region_faces, std::vector<tools::PolygonMesh::Index>{4});
  EXPECT_EQ(d.corners, (std::array<tools::PolygonMesh::Index, 4>{0, 1, 2, 3}));
  EXPECT_EQ(d.offsets[1][1], tools::Vec3(0.0, 2.5, -0.125));
  EXPECT_EQ(d.offsets[0][0], tools::Vec3(0.0));
  EXPECT_EQ(d.resolution_u, 10);
  EXPECT_EQ(d.resolution_v, 12);
  save_composition(doc, dir / "again.archcollage");
  EXPECT_EQ(tools::read_file(dir / "again.archcollage"), tools::read_file(path));
}

TEST(Deformations, MalformedFieldsAreRefusedOnLoadNamingTheInstanceAndTheField) {
  const auto dir = testsupport::scratch_dir("deformations_malformed");
  struct Case {
    const char* field;
    std::function<void(nlohmann::json&)> damage;
  };
  const std::vector<Case> cases = {
      {"type", [](nlohmann::json& d) { d["type"] = "spline"; }},
      {"type", [](nlohmann::json& d) { d.erase("type"); }},
      {"seed_face", [](nlohmann::json& d) { d["seed_face"] = -1; }},
      {"seed_face", [](nlohmann::json& d) { d["seed_face"] = 2.5; }},
      {"seed_face", [](nlohmann::json& d) { d["seed_face"] = "4"; }},
      {"region_faces", [](nlohmann::json& d) { d["region_faces"] = 4; }},
      {"corners", [](nlohmann::json& d) { d["corners"] = {0, 1, 2}; }},
      {"corners", [](nlohmann::json& d) { d["corners"][3] = -2; }},
      {"offsets", [](nlohmann::json& d) { d["offsets"].erase(0); }},
      {"offsets", [](nlohmann::json& d) { d["offsets"][7] = {0.0, "up", 0.0}; }},
      {"offsets", [](nlohmann::json& d) { d["offsets"][7] = {0.0, 1.0}; }},
      {"offsets", [](nlohmann::json& d) { d.erase("offsets"); }},
      {"resolution", [](nlohmann::json& d) { d["resolution"] = {0, 10}; }},
      {"resolution", [](nlohmann::json& d) { d["resolution"] = {10, 100000}; }},
      {"resolution", [](nlohmann::json& d) { d["resolution"] = 10; }},
  };
  for (const Case& c : cases) {
    nlohmann::json d = old_style_deformation();
    c.damage(d);
    const auto path = write_with_deformation(dir, d);
    try {
      (void)load_composition(path);
      ADD_FAILURE() << "loaded a deformation with " << d.dump();
    } catch (const CompositionError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("house.archcollage"), std::string::npos) << message;
      EXPECT_NE(message.find("instance 1: deformation 1"), std::string::npos) << message;
      EXPECT_NE(message.find(std::string("\"") + c.field + "\""), std::string::npos) << message;
    }
  }
  // Not an object at all, and a list that is not a list.
  for (const nlohmann::json& bad : {nlohmann::json(7), nlohmann::json("bezier")}) {
    try {
      (void)load_composition(write_with_deformation(dir, bad));
      ADD_FAILURE() << "loaded " << bad.dump();
    } catch (const CompositionError& e) {
      EXPECT_NE(std::string(e.what()).find("instance 1: deformation 1: is not an object"), std::string::npos) << e.what();
    }
  }
  OneHouse h;
  nlohmann::json j = composition_to_json(h.doc);
  j["instances"][0]["deformations"] = {{"type", "bezier"}};
  tools::write_file_atomically(dir / "object.archcollage", j.dump(1));
  try {
    (void)load_composition(dir / "object.archcollage");
    ADD_FAILURE() << "loaded deformations that are not a list";
  } catch (const CompositionError& e) {
    EXPECT_NE(std::string(e.what()).find("instance 1: \"deformations\" must be a list"), std::string::npos) << e.what();
  }
}
