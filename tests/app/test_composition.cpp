#include <gtest/gtest.h>

#include <fstream>
#include <limits>

#include "composition.hpp"
#include "tools/mesh_blob.hpp"
#include "base64.hpp"
#include "content/builtin_buildings.hpp"
#include "test_support.hpp"
#include "tools/atomic_file.hpp"
#include "undo_stack.hpp"

using namespace app;

namespace {

std::string add_building(Composition& doc, const std::string& name) {
  ComponentAsset a;
  a.name = name;
  a.label = "central";
  a.mesh = std::make_shared<const tools::PolygonMesh>(content::find_builtin_building(name)->generate());
  return doc.add_asset(std::move(a));
}

tools::Transform at(double x, double y, double z) { return tools::Transform::from_translation({x, y, z}); }

}  // namespace

TEST(Composition, NewInstancesChainAndMakeMasterBranches) {
  Composition doc;
  UndoStack undo(doc);
  const auto house = add_building(doc, "gabled-house");
  undo.apply(add_instance(house, "A", at(0, 0, 0)));
  undo.apply(add_instance(house, "B", at(20, 0, 0)));
  const InstanceId a = doc.instances()[0].id, b = doc.instances()[1].id;
  EXPECT_FALSE(doc.instance(a).master);
  EXPECT_EQ(doc.instance(b).master, a);
  EXPECT_EQ(doc.state().active_master, b) << "the newly loaded instance becomes the master";
  undo.apply(make_master(a));
  undo.apply(add_instance(house, "C", at(0, 20, 0)));
  const InstanceId c = doc.instances()[2].id;
  EXPECT_EQ(doc.instance(c).master, a);
  EXPECT_EQ(doc.slaves_of(a).size(), 2u) << "a master can have many slaves";
  EXPECT_EQ(doc.master_slave_pairs().size(), 2u);

  // The centroid line joins the two vertex centroids in world space.
  const auto local = doc.mesh_of(a).vertex_centroid();
  EXPECT_EQ(doc.world_centroid(c), local + tools::Vec3(0, 20, 0));
}

TEST(Composition, SwapRolesAndRejectCycles) {
  Composition doc;
  UndoStack undo(doc);
  const auto h = add_building(doc, "gabled-house");
  undo.apply(add_instance(h, "A", {}));
  undo.apply(add_instance(h, "B", {}));
  undo.apply(add_instance(h, "C", {}));
  const InstanceId a = 1, b = 2, c = 3;
  undo.apply(swap_roles(b));
  EXPECT_FALSE(doc.instance(b).master);
  EXPECT_EQ(doc.instance(a).master, b);
  EXPECT_EQ(doc.instance(c).master, b);

  const CompositionState before = doc.state();
  EXPECT_THROW(undo.apply(set_master(b, c)), CompositionError) << "b -> c -> b is a cycle";
  EXPECT_THROW(undo.apply(swap_roles(b)), CompositionError) << "b has no master";
  EXPECT_THROW(undo.apply(move_with_slaves(99, {})), CompositionError);
  EXPECT_EQ(doc.state(), before) << "a refused command leaves the document as it was";

  undo.apply(remove_instance(b));
  EXPECT_FALSE(doc.instance(a).master) << "slaves of a removed instance go to its master";
  EXPECT_FALSE(doc.instance(c).master);
}

TEST(Composition, EveryCommandUndoesAndRedoesExactly) {
  Composition doc;
  UndoStack undo(doc);
  const auto house = add_building(doc, "gabled-house");
  const auto tower = add_building(doc, "clock-tower");
  tools::Transform tilted = at(1, 2, 3);
  tilted.rotation = glm::normalize(tools::Quat(0.9, 0.1, 0.3, -0.2));
  tilted.scale = {1.5, 1.5, 1.5};
  const std::vector<Command> commands = {
      add_instance(house, "base", {}),     add_instance(tower, "tower", at(0, 10, 0)),
      add_instance(house, "wing", at(12, 0, 0)), move_with_slaves(2, tilted),
      make_master(1),                       set_master(3, 1),
      swap_roles(3),                        set_texture(2, "brick"),
      set_deformations(1, Deformations({tools::BezierDeformation{.seed_face = 3}})),
      rename_instance(2, "spire"),          remove_instance(3),
  };
  std::vector<CompositionState> states = {doc.state()};
  for (const Command& c : commands) {
    undo.apply(c);
    states.push_back(doc.state());
    EXPECT_NE(states.back(), states[states.size() - 2]) << c.name << " changed nothing";
  }
  for (std::size_t k = commands.size(); k-- > 0;) {
    ASSERT_TRUE(undo.can_undo());
    undo.undo();
    EXPECT_EQ(doc.state(), states[k]) << "undo of " << commands[k].name;
  }
  EXPECT_FALSE(undo.can_undo());
  for (std::size_t k = 0; k < commands.size(); ++k) {
    undo.redo();
    EXPECT_EQ(doc.state(), states[k + 1]) << "redo of " << commands[k].name;
  }
  EXPECT_FALSE(undo.can_redo());
  undo.undo();
  undo.apply(rename_instance(1, "fresh"));
  EXPECT_FALSE(undo.can_redo()) << "a new edit drops the redo history";
}

TEST(Composition, SaveLoadSaveIsByteIdentical) {
  const auto dir = testsupport::scratch_dir("composition_files");
  Composition doc;
  UndoStack undo(doc);
  const auto house = add_building(doc, "gabled-house");
  const auto keep = add_building(doc, "castle-keep");
  undo.apply(add_instance(house, "house", {}));
  tools::Transform t = at(0.1, 1.0 / 3.0, 1e-17);
  t.rotation = glm::normalize(tools::Quat(0.3, 0.4, 0.5, 0.6));
  t.scale = {0.7, 0.7, 0.7};
  undo.apply(add_instance(keep, "keep", t));
  undo.apply(set_texture(2, "stone"));

  const auto first = dir / "a.archcollage";
  const auto second = dir / "b.archcollage";
  save_composition(doc, first);
  const Composition loaded = load_composition(first);
  EXPECT_EQ(loaded.state(), doc.state());
  EXPECT_EQ(loaded.mesh_of(2).positions(), doc.mesh_of(2).positions()) << "meshes travel inside the file";
  save_composition(loaded, second);
  EXPECT_EQ(tools::read_file(first), tools::read_file(second));
}

TEST(Composition, DamagedFilesGiveClearErrors) {
  const auto dir = testsupport::scratch_dir("composition_damaged");
  Composition doc;
  UndoStack undo(doc);
  undo.apply(add_instance(add_building(doc, "pagoda"), "p", {}));
  const auto good = dir / "good.archcollage";
  save_composition(doc, good);
  const std::string text = tools::read_file(good);

  auto expect_error = [&](const std::string& name, const std::string& content, const std::string& needle) {
    const auto path = dir / name;
    std::ofstream(path, std::ios::binary) << content;
    try {
      (void)load_composition(path);
      ADD_FAILURE() << name << " loaded";
    } catch (const std::exception& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(name), std::string::npos) << what;
      EXPECT_NE(what.find(needle), std::string::npos) << what;
    }
  };
  expect_error("empty.archcollage", "", "empty");
  expect_error("truncated.archcollage", text.substr(0, text.size() / 2), "JSON");
  expect_error("other.archcollage", "{\"hello\": 1}", "not an archcollage composition");
  std::string newer = text;
  newer.replace(newer.find("\"version\": 1"), 12, "\"version\": 7");
  expect_error("newer.archcollage", newer, "newer");
  std::string damaged = text;
  const auto mesh_at = damaged.find("\"mesh\": \"") + 20;
  damaged[mesh_at] = damaged[mesh_at] == 'A' ? 'B' : 'A';
  expect_error("damaged.archcollage", damaged, "hash");
  EXPECT_THROW((void)load_composition(dir / "missing.archcollage"), tools::FileError);
}

// A part keeps the textures its materials name: only those, renumbered, and
// stored once in the file however many parts share them; damage is named.
TEST(Composition, PartsCarryTheTexturesTheirMaterialsName) {
  const auto dir = testsupport::scratch_dir("composition_textures");
  tools::PolygonMesh mesh = content::find_builtin_building("gabled-house")->generate();
  tools::Material roof;
  roof.name = "roof";
  roof.texture_path = "*2";
  mesh.set_face_material(0, mesh.add_material(roof));
  std::vector<tools::EmbeddedTexture> model_textures;
  for (int k = 0; k < 3; ++k)
  {
    // Real images (a document keeps only what decodes as one), each its own colour.
    const auto png = testsupport::png_bytes(2, 2, 0x10203000u + unsigned(k));
    model_textures.push_back({"t" + std::to_string(k) + ".png", std::vector<std::uint8_t>(png.begin(), png.end()), "png", 0, 0});
  }

  Composition doc;
  UndoStack undo(doc);
  const ComponentAsset made = make_component_asset("house", "central", std::nullopt, mesh, model_textures);
  ASSERT_EQ(made.textures.size(), 1u);  // the one named, not the model's three
  EXPECT_EQ(made.textures[0].name, "t2.png");
  EXPECT_EQ(made.mesh->materials().back().texture_path, "*0");
  const std::string house = doc.add_asset(made);
  // A second part of the same model naming the same image.
  tools::PolygonMesh other = mesh;
  other.positions()[0].x += 1.0;
  const std::string shifted = doc.add_asset(make_component_asset("house 2", "central", std::nullopt, other, model_textures));
  undo.apply(add_instance(house, "a", {}));
  undo.apply(add_instance(shifted, "b", at(5, 0, 0)));

  const auto path = dir / "textured.archcollage";
  save_composition(doc, path);
  const std::string text = tools::read_file(path);
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j.at("textures").size(), 1u) << "one image, stored once";
  const Composition loaded = load_composition(path);
  ASSERT_EQ(loaded.asset(house).textures.size(), 1u);
  EXPECT_EQ(loaded.asset(house).textures[0].bytes, model_textures[2].bytes);
  EXPECT_EQ(loaded.asset(house).textures[0].format_hint, "png");
  EXPECT_EQ(loaded.asset(shifted).textures[0].bytes, model_textures[2].bytes);

  EXPECT_THROW((void)make_component_asset("bad", "central", std::nullopt, mesh, {}), CompositionError);

  // One mesh in two colourways (as kits ship a model): two components, not one.
  std::vector<tools::EmbeddedTexture> other_colourway = model_textures;
  other_colourway[2].bytes.assign(40, 9);
  const std::string recoloured =
      doc.add_asset(make_component_asset("house", "central", std::nullopt, mesh, other_colourway));
  EXPECT_NE(recoloured, house);
  undo.apply(add_instance(recoloured, "c", at(10, 0, 0)));
  save_composition(doc, dir / "colourways.archcollage");
  const Composition both = load_composition(dir / "colourways.archcollage");
  EXPECT_EQ(both.asset(house).textures.at(0).bytes, model_textures[2].bytes);
  EXPECT_EQ(both.asset(recoloured).textures.at(0).bytes, other_colourway[2].bytes);

  auto expect_error = [&](const std::string& name, const std::string& content, const std::string& needle) {
    std::ofstream(dir / name, std::ios::binary) << content;
    try {
      (void)load_composition(dir / name);
      ADD_FAILURE() << name << " loaded";
    } catch (const CompositionError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  nlohmann::json damaged = j;
  auto& data = damaged["textures"].begin().value()["data"];
  std::string d = data.get<std::string>();
  d[0] = d[0] == 'A' ? 'B' : 'A';
  data = d;
  expect_error("damaged-texture.archcollage", damaged.dump(), "does not match its hash");
  nlohmann::json missing = j;
  missing["textures"] = nlohmann::json::object();
  expect_error("missing-texture.archcollage", missing.dump(), "is not in the file");

  // Files saved while textured parts were keyed by their mesh alone still open, images and all.
  nlohmann::json mesh_keyed = j;
  nlohmann::json components = nlohmann::json::object();
  std::string mesh_key;
  for (auto& [key, c] : mesh_keyed["components"].items()) {
    const std::string by_mesh = tools::content_hash(app::base64_decode(c["mesh"].get<std::string>()));
    if (key == house) mesh_key = by_mesh;
    components[by_mesh] = c;
  }
  mesh_keyed["components"] = components;
  for (auto& i : mesh_keyed["instances"])
    for (auto& [key, c] : j["components"].items())
      if (i["component"] == key) i["component"] = tools::content_hash(app::base64_decode(c["mesh"].get<std::string>()));
  std::ofstream(dir / "mesh-keyed.archcollage") << mesh_keyed.dump();
  const Composition old = load_composition(dir / "mesh-keyed.archcollage");
  ASSERT_EQ(old.asset(mesh_key).textures.size(), 1u);
  EXPECT_EQ(old.asset(mesh_key).textures[0].bytes, model_textures[2].bytes);
  // A damaged mesh is still caught under either key.
  nlohmann::json damaged_mesh = mesh_keyed;
  auto& mesh_text = damaged_mesh["components"][mesh_key]["mesh"];
  std::string m = mesh_text.get<std::string>();
  m[20] = m[20] == 'A' ? 'B' : 'A';
  mesh_text = m;
  expect_error("damaged-mesh.archcollage", damaged_mesh.dump(), "does not match its hash");
}

// A stack A <- B <- C (C is B's slave, B is A's): moving B carries C along as
// if fixed to it, leaves A where it is, and one undo puts both back.
TEST(Composition, MovingAnInstanceCarriesItsSlavesAlong) {
  Composition doc;
  UndoStack undo(doc);
  const auto house = add_building(doc, "gabled-house");
  undo.apply(add_instance(house, "A", at(0, 0, 0)));
  undo.apply(add_instance(house, "B", at(0, 10, 0)));
  undo.apply(add_instance(house, "C", at(1, 20, 2)));
  const InstanceId a = doc.instances()[0].id, b = doc.instances()[1].id, c = doc.instances()[2].id;
  ASSERT_EQ(doc.instance(c).master, b);
  EXPECT_EQ(descendants_of(doc.state(), a), (std::vector<InstanceId>{b, c}));
  const CompositionState before = doc.state();
  // C's corner relative to B, in B's frame, before the move.
  const tools::Vec3 corner = doc.mesh_of(c).bounding_box().max;
  const tools::Vec3 in_b = doc.instance(b).transform.apply_inverse_point(doc.instance(c).transform.apply_point(corner));

  tools::Transform moved = doc.instance(b).transform;
  moved.translation = {5, 12, -3};
  moved.rotation = glm::angleAxis(0.7, glm::normalize(tools::Vec3(0.2, 1, 0.1)));
  undo.apply(move_with_slaves(b, moved));
  EXPECT_EQ(doc.instance(b).transform, moved);
  EXPECT_EQ(doc.instance(a).transform, before.instances[0].transform) << "the master does not follow its slave";
  const tools::Vec3 now_in_b =
      doc.instance(b).transform.apply_inverse_point(doc.instance(c).transform.apply_point(corner));
  EXPECT_LT(glm::length(now_in_b - in_b), 1e-9) << "the slave came loose from the part it sits on";
  EXPECT_NE(doc.instance(c).transform, before.instances[2].transform);

  undo.undo();
  EXPECT_EQ(doc.state(), before) << "one undo puts the whole stack back";
}

TEST(Composition, CarriedPoseFollowsNonUniformlyScaledMasters) {
  // Uniform scales: the slave follows exactly, scale included.
  const tools::Transform from = at(1, 2, 3);
  tools::Transform to = at(4, 0, 0);
  to.rotation = glm::angleAxis(1.1, tools::Vec3(0, 1, 0));
  to.scale = tools::Vec3(2.0);
  const tools::Transform slave = at(1, 5, 3);
  const tools::Transform carried = carried_pose(from, to, slave);
  const tools::Vec3 p(0.3, -0.2, 0.5);
  const tools::Vec3 expected = to.apply_point(from.apply_inverse_point(slave.apply_point(p)));
  EXPECT_LT(glm::length(carried.apply_point(p) - expected), 1e-12);

  // A non-uniform scale change: the slave's origin follows the master, its scale stays.
  tools::Transform stretched = from;
  stretched.scale = {1, 3, 1};
  const tools::Transform carried2 = carried_pose(from, stretched, slave);
  EXPECT_LT(glm::length(carried2.translation - tools::Vec3(1, 2 + 3 * 3, 3)), 1e-12);
  EXPECT_EQ(carried2.scale, slave.scale);
}

// Keys are SHA-256 (the standard test vectors), and a file from before,
// keyed by 64-bit FNV-1a, still loads and is keyed anew.
TEST(Composition, KeysAreSha256AndOldFnvFilesStillLoad) {
  const std::string abc = "abc";
  EXPECT_EQ(tools::content_hash(std::span(reinterpret_cast<const std::uint8_t*>(abc.data()), abc.size())),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(tools::content_hash({}), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");

  Composition doc;
  UndoStack undo(doc);
  undo.apply(add_instance(add_building(doc, "pagoda"), "p", {}));
  nlohmann::json j = composition_to_json(doc);
  ASSERT_EQ(j["components"].size(), 1u);
  const std::string sha_key = j["components"].begin().key();
  EXPECT_EQ(sha_key.size(), 64u);
  // The same document as an older build wrote it: the key is FNV-1a of the mesh blob.
  const std::string blob_b64 = j["components"][sha_key]["mesh"];
  const std::vector<std::uint8_t> blob = base64_decode(blob_b64);
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::uint8_t b : blob) h = (h ^ b) * 0x100000001b3ull;
  char fnv[17];
  std::snprintf(fnv, sizeof fnv, "%016llx", static_cast<unsigned long long>(h));
  nlohmann::json old = j;
  old["components"] = nlohmann::json::object({{fnv, j["components"][sha_key]}});
  for (auto& i : old["instances"]) i["component"] = fnv;
  const Composition loaded = composition_from_json(old);
  ASSERT_EQ(loaded.instances().size(), 1u);
  EXPECT_EQ(loaded.instances()[0].component, sha_key) << "not keyed anew with SHA-256";
  // A wrong FNV key is still caught.
  old["components"] = nlohmann::json::object({{"0123456789abcdef", j["components"][sha_key]}});
  for (auto& i : old["instances"]) i["component"] = "0123456789abcdef";
  EXPECT_THROW((void)composition_from_json(old), CompositionError);
}

// Damaged or hand-edited documents: each field is checked, with the instance named.
TEST(Composition, EveryTransformFieldAndMasterChainIsChecked) {
  Composition doc;
  UndoStack undo(doc);
  const std::string hash = add_building(doc, "pagoda");
  undo.apply(add_instance(hash, "a", {}));
  undo.apply(add_instance(hash, "b", at(0, 5, 0)));
  undo.apply(add_instance(hash, "c", at(0, 10, 0)));
  const nlohmann::json good = composition_to_json(doc);
  ASSERT_NO_THROW((void)composition_from_json(good));
  auto expect_error = [&](nlohmann::json j, const std::string& needle) {
    try {
      (void)composition_from_json(j);
      ADD_FAILURE() << "loaded: " << needle;
    } catch (const CompositionError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  // The first instance's master chain runs into one whose master is missing
  // (checked only later in a one-pass walk: undefined behaviour before).
  nlohmann::json chain = good;
  chain["instances"][0]["master"] = chain["instances"][1]["id"];
  chain["instances"][1]["master"] = 99;
  chain["instances"][2]["master"] = nullptr;
  expect_error(chain, "master 99 that does not exist");
  nlohmann::json scaled = good;
  scaled["instances"][1]["rotation"] = {2, 0, 0, 0};
  expect_error(scaled, "not a unit quaternion");
  nlohmann::json vanished = good;
  vanished["instances"][1]["rotation"] = {0, 0, 0, 0};
  expect_error(vanished, "not a unit quaternion");
  nlohmann::json far = good;
  far["instances"][2]["translation"] = {0, std::numeric_limits<double>::infinity(), 0};
  expect_error(far, "instance");
}

// Deformations nested a million deep (built from a valid file) are refused
// with a message, not a stack overflow.
TEST(Composition, DeeplyNestedValuesAreRefused) {
  const auto dir = testsupport::scratch_dir("composition_deep");
  Composition doc;
  UndoStack undo(doc);
  undo.apply(add_instance(add_building(doc, "pagoda"), "p", {}));
  std::string text = composition_to_json(doc).dump();
  const std::string key = "\"deformations\":[]";
  const auto at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, key.size(), "\"deformations\":" + std::string(1000000, '[') + std::string(1000000, ']'));
  std::ofstream(dir / "deep.archcollage") << text;
  try {
    (void)load_composition(dir / "deep.archcollage");
    FAIL() << "loaded";
  } catch (const CompositionError& e) {
    EXPECT_NE(std::string(e.what()).find("deeper"), std::string::npos) << e.what();
  }
}
