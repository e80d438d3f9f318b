// archcollage collage through the command line: a known answer (a target
// composed of library parts at known upright similarity transforms, found
// again among distractors), determinism of the saved file, the library's
// cache of pre-processing, and the bad inputs.
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <map>

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "../tools/collage_meshes.hpp"
#include "cli_runner.hpp"
#include "component_library.hpp"
#include "sqlite_db.hpp"
#include "test_support.hpp"

using clitest::quote;
using clitest::run;
using collagetest::PolygonMesh;
using collagetest::Transform;
using collagetest::Vec3;

namespace {

void write_obj(const std::filesystem::path& path, const PolygonMesh& mesh) {
  std::ofstream f(path);
  f.precision(17);
  for (const Vec3& p : mesh.positions()) f << "v " << p.x << " " << p.y << " " << p.z << "\n";
  for (PolygonMesh::Index i = 0; i < mesh.face_count(); ++i) {
    f << "f";
    for (const auto v : mesh.face(i)) f << " " << v + 1;
    f << "\n";
  }
}

// The parts of the known answer first, then the distractors.
struct Part {
  const char* name;
  PolygonMesh mesh;
};
std::vector<Part> parts() {
  using namespace collagetest;
  return {{"lblock", l_block(6, 5, 3)},      {"house", gabled_house(4, 2.5, 4, 5)}, {"tower", polygon_tower(8, 1.2, 7)},
          {"box", box(3, 3, 3)},             {"wedge", wedge(3, 2, 3)},             {"stairs", stairs(4, 1, 0.7, 2)},
          {"plus", plus_block(5, 1.5)},      {"tee", t_block(5, 2.5)},              {"spire", spire_tower(2, 4, 2)}};
}

Transform transform_of(const nlohmann::json& j) {
  Transform t;
  t.translation = {j["translation"][0], j["translation"][1], j["translation"][2]};
  t.rotation = tools::Quat(j["rotation"][0].get<double>(), j["rotation"][1].get<double>(), j["rotation"][2].get<double>(),
                           j["rotation"][3].get<double>());
  t.scale = {j["scale"][0], j["scale"][1], j["scale"][2]};
  return t;
}

std::vector<Vec3> placed_vertices(const PolygonMesh& m, const Transform& t) {
  std::vector<Vec3> out;
  for (const Vec3& p : m.positions()) out.push_back(t.apply_point(p));
  return out;
}

// Symmetric Hausdorff distance between two vertex sets: a symmetric part
// found in one of its equivalent poses (a box turned a quarter) still matches.
double vertex_hausdorff(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  auto one_way = [](const std::vector<Vec3>& x, const std::vector<Vec3>& y) {
    double worst = 0.0;
    for (const Vec3& p : x) {
      double best = 1e300;
      for (const Vec3& q : y) best = std::min(best, glm::length(p - q));
      worst = std::max(worst, best);
    }
    return worst;
  };
  return std::max(one_way(a, b), one_way(b, a));
}

std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// A library of the nine parts, made once through `library add` (which also
// fills the collage cache) and copied into each test's folder.
class CliCollage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // By process: ctest runs each test in a process of its own, side by side.
    const auto dir = testsupport::scratch_dir("cli_collage_library_" + std::to_string(::getpid()));
    for (const Part& p : parts()) {
      const auto obj = dir / (std::string(p.name) + ".obj");
      write_obj(obj, p.mesh);
      // A library of its own: the default one would start as a copy of the built-in library.
      const auto r = run("library add " + quote(obj) + " --no-thumbnails --name " + p.name + " --library " +
                             quote(dir / "parts.sqlite"),
                         dir);
      ASSERT_EQ(r.exit_code, 0) << r.err;
    }
    const auto r = run("library list --json --library " + quote(dir / "parts.sqlite"), dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const auto& c : nlohmann::json::parse(r.out)) {
      ids_[c["model"].get<std::string>()] = c["id"].get<std::int64_t>();
      labels_[c["model"].get<std::string>()] = c["label"].get<std::string>();
    }
    ASSERT_EQ(ids_.size(), parts().size()) << "one component per part expected";
    library_ = new std::filesystem::path(dir / "parts.sqlite");
  }
  static void TearDownTestSuite() {
    if (library_) std::filesystem::remove_all(library_->parent_path());
    delete library_;
    library_ = nullptr;
  }

  // A fresh folder holding a copy of the library.
  static std::filesystem::path folder(const std::string& name) {
    const auto dir = testsupport::scratch_dir(name);
    std::filesystem::copy_file(*library_, dir / "library.sqlite");
    return dir;
  }

  static std::map<std::string, std::int64_t> ids_;
  static std::map<std::string, std::string> labels_;
  static std::filesystem::path* library_;
};
std::map<std::string, std::int64_t> CliCollage::ids_;
std::map<std::string, std::string> CliCollage::labels_;
std::filesystem::path* CliCollage::library_ = nullptr;

// The target: the first three parts composed at turns about the vertical and
// uniform scales chosen here, side by side on the ground.
struct Composed {
  std::filesystem::path file;
  std::vector<Transform> truth;  // of parts 0, 1, 2
};
Composed compose_target(const std::filesystem::path& dir, const std::map<std::string, std::int64_t>& ids) {
  const char* names[3] = {"lblock", "house", "tower"};
  const char* at[3] = {"0,0,0", "10,0,1", "17,0,-1"};
  const char* turn[3] = {"0,1,0,37", "0,1,0,-115", "0,1,0,71"};
  const char* scale[3] = {"1.15", "0.9", "1.2"};
  std::string actions;
  for (int i = 0; i < 3; ++i) {
    const std::string n = std::to_string(i + 1);
    actions += " add lib:" + std::to_string(ids.at(names[i])) + " at " + at[i] + " turn " + n + " " + turn[i] +
               " scale " + n + " " + scale[i];
  }
  Composed c;
  c.file = dir / "target.archcollage";
  const auto r = run("compose" + actions + " --out " + quote(c.file) + " --json", dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const auto& i : j["instances"]) c.truth.push_back(transform_of(i["transform"]));
  return c;
}

}  // namespace

TEST_F(CliCollage, FindsTheComposedPartsAmongDistractors) {
  const auto dir = folder("cli_collage_known");
  const Composed target = compose_target(dir, ids_);
  ASSERT_EQ(target.truth.size(), 3u);
  const auto all = parts();
  tools::Aabb box;
  for (int i = 0; i < 3; ++i)
    for (const Vec3& p : placed_vertices(all[std::size_t(i)].mesh, target.truth[std::size_t(i)])) box.extend(p);
  const double tolerance = 0.02 * box.diagonal();

  const auto out = dir / "collage.archcollage";
  const auto r = run("collage " + quote(target.file) + " --out " + quote(out) + " --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  std::map<std::int64_t, const Part*> by_id;
  for (const Part& p : all) by_id[ids_.at(p.name)] = &p;
  for (int i = 0; i < 3; ++i) {
    const Part& part = all[std::size_t(i)];
    const auto truth = placed_vertices(part.mesh, target.truth[std::size_t(i)]);
    double best = 1e300;
    for (const auto& e : j["elements"])
      if (e["component"].get<std::int64_t>() == ids_.at(part.name))
        best = std::min(best, vertex_hausdorff(placed_vertices(part.mesh, transform_of(e["transform"])), truth));
    EXPECT_LE(best, tolerance) << part.name << " not found where it was placed (" << r.out << ")";
  }
  EXPECT_EQ(j["element_count"].get<std::size_t>(), j["elements"].size());
  EXPECT_GT(j["coverage"].get<double>(), 0.9);
  EXPECT_LT(j["protrusion"].get<double>(), 0.1);
  for (const auto& e : j["elements"]) {
    EXPECT_GE(e["candidates"]["count"].get<int>(), 1);
    EXPECT_FALSE(e["candidates"]["best_scores"].empty());
    EXPECT_TRUE(by_id.count(e["component"].get<std::int64_t>()));
  }
  for (const char* stage : {"preprocess", "library", "target", "match", "assemble", "finish"})
    EXPECT_TRUE(j["time_ms"].contains(stage)) << stage;

  // The file is an ordinary composition: one instance per element, at its transform.
  const auto doc = nlohmann::json::parse(file_bytes(out));
  ASSERT_EQ(doc["instances"].size(), j["elements"].size());
  const auto info = run("info " + quote(out), dir);
  EXPECT_EQ(info.exit_code, 0) << info.err;
}

TEST_F(CliCollage, SameSeedGivesTheSameFileAndTheFinishSnaps) {
  const auto dir = folder("cli_collage_seed");
  // A model file target this time: the same three parts written as one OBJ.
  const auto all = parts();
  PolygonMesh target;
  const double xs[3] = {0, 9, 16};
  for (int i = 0; i < 3; ++i) {
    Transform t;
    t.rotation = glm::angleAxis(0.4 + i, Vec3(0, 1, 0));
    t.translation = {xs[i], 0, 0};
    PolygonMesh m = all[std::size_t(i)].mesh;
    for (Vec3& p : m.positions()) p = t.apply_point(p);
    target.append(m);
  }
  write_obj(dir / "target.obj", target);
  std::string files[2];
  for (int k = 0; k < 2; ++k) {
    std::string name = std::to_string(k);
    name.insert(0, 1, 'c');  // (not "c" + ...: GCC 12 warns falsely on that)
    const auto out = dir / (name + ".archcollage");
    const auto r = run("collage " + quote(dir / "target.obj") + " --seed 3 --finish snap --out " + quote(out) + " --json", dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    files[k] = file_bytes(out);
    if (k == 0) {
      const auto j = nlohmann::json::parse(r.out);
      EXPECT_GE(j["snapped"].get<int>(), 1) << "nothing came to rest on the ground";
      for (const auto& e : j["elements"]) {
        if (e.contains("snapped") && !e["snapped"]["onto"].is_string()) {
          EXPECT_LT(e["snapped"]["onto"].get<int>(), e["instance"].get<int>()) << "a master is placed before its slave";
        }
      }
    }
  }
  EXPECT_FALSE(files[0].empty());
  EXPECT_EQ(files[0], files[1]) << "same seed, different file";
}

TEST_F(CliCollage, CacheIsUsedAndADamagedRowIsRecomputed) {
  const auto dir = folder("cli_collage_cache");
  const auto lib = dir / "library.sqlite";
  // library add stored one row per component, keyed by its mesh hash.
  {
    app::Database db(lib, false);
    auto s = db.prepare(
        "SELECT count(*), sum(e.mesh_hash IS NOT NULL) FROM components c LEFT JOIN collage_elements e ON e.mesh_hash = c.mesh_hash");
    ASSERT_TRUE(s.step());
    EXPECT_EQ(s.column_int(0), std::int64_t(ids_.size()));
    EXPECT_EQ(s.column_int(1), std::int64_t(ids_.size())) << "a component has no cached pre-processing";
  }
  const auto target = "lib:" + std::to_string(ids_.at("plus"));
  auto collage = [&] {
    const auto r = run("collage " + target + " --out " + quote(dir / "c.archcollage") + " --json", dir);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return std::pair(r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json(), r.err);
  };
  auto [first, first_err] = collage();
  EXPECT_EQ(first["cache"]["computed"], 0) << "recomputed what library add stored";
  EXPECT_EQ(first["cache"]["hits"], ids_.size() - 1) << "the target is no element";
  for (const auto& e : first["elements"]) EXPECT_NE(e["component"].get<std::int64_t>(), ids_.at("plus"));

  // A damaged row (bytes cut short) is recomputed, said once, and stored again.
  std::string hash;
  {
    app::Database db(lib, false);
    auto s = db.prepare("SELECT mesh_hash FROM components WHERE id = ?");
    s.bind(1, ids_.at("house"));
    ASSERT_TRUE(s.step());
    hash = s.column_text(0);
    db.prepare("UPDATE collage_elements SET data = substr(data, 1, 40) WHERE mesh_hash = ?").bind(1, hash).run();
  }
  auto [second, second_err] = collage();
  EXPECT_EQ(second["cache"]["computed"], 1);
  EXPECT_EQ(second["cache"]["damaged"], 1);
  EXPECT_NE(second_err.find("damaged"), std::string::npos) << second_err;
  EXPECT_EQ(second["elements"], first["elements"]) << "the recomputed element differs from the stored one";
  auto [third, third_err] = collage();
  EXPECT_EQ(third["cache"]["computed"], 0) << "the recomputed row was not stored";
  EXPECT_EQ(third_err.find("damaged"), std::string::npos) << third_err;

  // Rows of meshes no component has any more are not used, and go at the next store.
  {
    app::Database db(lib, false);
    db.exec("DELETE FROM components WHERE id = " + std::to_string(ids_.at("house")));
    db.exec("DELETE FROM collage_elements WHERE mesh_hash = (SELECT mesh_hash FROM components WHERE id = " +
            std::to_string(ids_.at("box")) + ")");
  }
  auto [fourth, fourth_err] = collage();
  EXPECT_EQ(fourth["cache"]["computed"], 1);  // the box, whose row went
  app::Database db(lib, false);
  auto s = db.prepare("SELECT count(*) FROM collage_elements WHERE mesh_hash = ?");
  s.bind(1, hash);
  ASSERT_TRUE(s.step());
  EXPECT_EQ(s.column_int(0), 0) << "the removed component's row stayed";
}

TEST_F(CliCollage, BadInputsAreUsageErrorsNamingTheProblem) {
  const auto dir = folder("cli_collage_bad");
  const Composed target = compose_target(dir, ids_);
  const std::string t = quote(target.file), out = " --out " + quote(dir / "o.archcollage");
  // An empty composition, and a model whose faces have no area.
  ASSERT_EQ(run("compose --from " + t + " remove 3 remove 2 remove 1 --out " + quote(dir / "empty.archcollage"), dir).exit_code, 0);
  std::ofstream(dir / "flat.obj") << "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nf 1 2 3\nf 2 3 4\n";
  { app::ComponentLibrary empty(dir / "empty.sqlite"); }
  const std::string other_label = labels_.at("box") == "top" ? "side" : "top";
  const struct {
    std::string args, expect;
  } cases[] = {
      {quote(dir / "empty.archcollage") + out, "empty"},
      {quote(dir / "flat.obj") + out, "flat.obj"},
      {t + out + " --library " + quote(dir / "empty.sqlite"), "empty"},
      {t + out + " --label " + other_label + " --components " + std::to_string(ids_.at("box")), "matches"},
      {t + out + " --label roof", "roof"},
      {t + out + " --components 999", "999"},
      {t + out + " --alpha -1", "--alpha"},
      {t + out + " --min-size 1.5", "--min-size"},
      {t + out + " --visibility -0.1", "--visibility"},
      {t + out + " --overlap 2", "--overlap"},
      {t + out + " --proportion 0", "--proportion"},
      {t + out + " --tolerance 0.1", "--tolerance"},
      {t + out + " --upright --free", "--free"},
      {t + out + " --finish glue", "glue"},
      {t + " --json", "--out"},
      {"lib:999" + out, "999"},
  };
  for (const auto& c : cases) {
    const auto r = run("collage " + c.args, dir);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "o.archcollage")) << c.args;
  }
}
