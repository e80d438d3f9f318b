#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "component_library.hpp"
#include "test_support.hpp"

using app::ComponentLibrary;

namespace {

tools::PolygonMesh tetrahedron(double offset) {
  tools::PolygonMesh m;
  m.add_vertex({offset, 0, 0});
  m.add_vertex({offset + 1, 0, 0});
  m.add_vertex({offset, 1, 0});
  m.add_vertex({offset, 0, 1});
  m.add_face({0, 2, 1});
  m.add_face({0, 1, 3});
  m.add_face({0, 3, 2});
  m.add_face({1, 2, 3});
  return m;
}

app::NewSourceModel sample_model(const std::string& name) {
  app::NewSourceModel model;
  model.name = name;
  model.source = "test:" + name;
  model.attribution = "generated";
  model.mesh = tetrahedron(0);
  model.mesh.append(tetrahedron(3));
  for (const char* label : {"top", "bottom"}) {
    app::NewComponent c;
    c.name = name + "-" + label;
    c.label = label;
    c.suggested_label = label;
    c.mesh = tetrahedron(label[0] == 't' ? 3 : 0);
    c.metadata = {{"normals", nlohmann::json::array({1, 2, 3, 4})}, {"regions", nlohmann::json::array({1, 2, 3, 4})}};
    c.placement = {{"cuts", nlohmann::json::array()}};
    c.thumbnail_png = {0x89, 'P', 'N', 'G'};
    model.components.push_back(std::move(c));
  }
  model.textures.push_back({"brick.png", {1, 2, 3}});
  return model;
}

std::size_t row_count(ComponentLibrary& lib, const std::string& table) {
  auto s = lib.database().prepare("SELECT count(*) FROM " + table);
  s.step();
  return static_cast<std::size_t>(s.column_int(0));
}

}  // namespace

TEST(ComponentLibrary, RoundTripsModelsAndComponents) {
  const auto dir = testsupport::scratch_dir("library_roundtrip");
  const auto path = dir / "sub" / "lib.sqlite";
  std::int64_t model_id = 0;
  {
    ComponentLibrary lib(path);
    model_id = lib.add(sample_model("house"));
  }
  ComponentLibrary lib(path);  // reopen: everything was committed to disk
  const auto all = lib.list();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].model_name, "house");
  EXPECT_EQ(all[0].faces, 4);
  EXPECT_EQ(all[0].normals, 4);
  EXPECT_TRUE(all[0].has_thumbnail);
  const auto tops = lib.list(std::string("top"));
  ASSERT_EQ(tops.size(), 1u);
  EXPECT_EQ(tops[0].name, "house-top");
  const tools::PolygonMesh mesh = lib.mesh(tops[0].id);
  EXPECT_EQ(mesh.positions(), tetrahedron(3).positions());
  EXPECT_EQ(lib.source_mesh(model_id).face_count(), 8u);
  EXPECT_EQ(lib.textures(model_id).at(0).bytes, (std::vector<std::uint8_t>{1, 2, 3}));
  EXPECT_EQ(lib.thumbnail(tops[0].id).size(), 4u);
  EXPECT_EQ(lib.models().at(0).components, 2);
}

TEST(ComponentLibrary, SummariesGiveEachComponentsSizeAndWhetherItIsInMetres) {
  const auto dir = testsupport::scratch_dir("library_sizes");
  ComponentLibrary lib(dir / "lib.sqlite");
  app::NewSourceModel model = sample_model("sized");
  // A library from before units were kept: a box, no units.
  model.components[0].placement["bbox"] = {{"min", {1.0, 2.0, 3.0}}, {"max", {1.5, 12.0, 203.0}}};
  // Today's: in metres.
  model.components[1].placement["bbox"] = {{"min", {0.0, 0.0, 0.0}}, {"max", {4.0, 0.25, 30.0}}};
  model.components[1].placement["units"] = {{"metres_per_unit", 0.01}, {"basis", "file"}};
  lib.add(std::move(model));
  const auto top = lib.list(std::string("top")).at(0), bottom = lib.list(std::string("bottom")).at(0);
  ASSERT_TRUE(top.size && bottom.size);
  EXPECT_EQ(*top.size, tools::Vec3(0.5, 10.0, 200.0));
  EXPECT_FALSE(top.size_in_metres);
  EXPECT_EQ(app::size_text(top), "0.5 x 10.0 x 200 file units");
  EXPECT_TRUE(bottom.size_in_metres);
  EXPECT_EQ(app::size_text(bottom), "4.0 x 0.25 x 30.0 m");
  // A placement without a box (or a broken one) has no size, and no text.
  app::NewSourceModel bare = sample_model("bare");
  bare.components[0].placement["bbox"] = {{"min", {1.0, "x", 3.0}}, {"max", {1.0, 2.0, 3.0}}};
  lib.add(std::move(bare));
  for (const auto& c : lib.list())
    if (c.model_name == "bare") {
      EXPECT_FALSE(c.size) << c.name;
      EXPECT_EQ(app::size_text(c), "");
    }
}

TEST(ComponentLibrary, RelabelAndRemove) {
  const auto dir = testsupport::scratch_dir("library_relabel");
  ComponentLibrary lib(dir / "lib.sqlite");
  lib.add(sample_model("a"));
  const auto model_b = lib.add(sample_model("b"));
  const auto id = lib.list(std::string("top")).at(0).id;
  lib.set_label(id, "side");
  EXPECT_EQ(lib.summary(id).label, "side");
  EXPECT_EQ(lib.summary(id).suggested_label, "top") << "the suggestion is kept beside the user's choice";
  EXPECT_THROW(lib.set_label(id, "roof"), std::invalid_argument);
  EXPECT_THROW(lib.set_label(9999, "top"), std::out_of_range);
  lib.remove_component(id);
  EXPECT_THROW((void)lib.summary(id), std::out_of_range);
  lib.remove_model(model_b);
  EXPECT_EQ(lib.list().size(), 1u) << "removing a model removes its components";
  EXPECT_EQ(row_count(lib, "textures"), 1u);
}

TEST(ComponentLibrary, FailedWriteLeavesLibraryUnchanged) {
  const auto dir = testsupport::scratch_dir("library_failed_write");
  ComponentLibrary lib(dir / "lib.sqlite");
  lib.add(sample_model("kept"));
  // Make the last insert of the next add fail, after models and components were written.
  lib.database().exec(
      "CREATE TRIGGER fail_textures BEFORE INSERT ON textures BEGIN SELECT RAISE(ABORT, 'disk full'); END");
  EXPECT_THROW(lib.add(sample_model("lost")), app::DatabaseError);
  EXPECT_EQ(row_count(lib, "source_models"), 1u);
  EXPECT_EQ(row_count(lib, "components"), 2u);
}

TEST(ComponentLibrary, KillDuringWriteLeavesLibraryUnchanged) {
  const auto dir = testsupport::scratch_dir("library_kill");
  const auto path = dir / "lib.sqlite";
  {
    ComponentLibrary lib(path);
    lib.add(sample_model("kept"));
  }
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // Child: start a write, tell the parent it is half done, then wait to be killed.
    ComponentLibrary lib(path);
    app::Transaction t(lib.database());
    lib.database().exec("INSERT INTO source_models(name, source, mesh) VALUES ('half', 'x', x'00')");
    lib.database().exec("DELETE FROM components");
    const char c = 'x';
    (void)!write(ready[1], &c, 1);
    pause();
    _exit(0);
  }
  char c = 0;
  ASSERT_EQ(read(ready[0], &c, 1), 1);
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  close(ready[0]);
  close(ready[1]);
  ASSERT_TRUE(WIFSIGNALED(status));

  ComponentLibrary lib(path);
  EXPECT_EQ(row_count(lib, "source_models"), 1u);
  EXPECT_EQ(lib.list().size(), 2u);
  auto check = lib.database().prepare("PRAGMA integrity_check");
  ASSERT_TRUE(check.step());
  EXPECT_EQ(check.column_text(0), "ok");
}

TEST(ComponentLibrary, BadFilesGiveErrorsNamingTheFile) {
  const auto dir = testsupport::scratch_dir("library_bad");
  const auto garbage = dir / "garbage.sqlite";
  std::ofstream(garbage) << "this is not a database, it is a text file that is long enough to have a header......";
  try {
    ComponentLibrary lib(garbage);
    FAIL() << "opened a text file as a library";
  } catch (const app::DatabaseError& e) {
    EXPECT_NE(std::string(e.what()).find("garbage.sqlite"), std::string::npos) << e.what();
  }
  const auto newer = dir / "newer.sqlite";
  {
    app::Database db(newer, true);
    db.exec("PRAGMA user_version = 99");
  }
  try {
    ComponentLibrary lib(newer);
    FAIL() << "opened a library from the future";
  } catch (const app::DatabaseError& e) {
    EXPECT_NE(std::string(e.what()).find("newer"), std::string::npos) << e.what();
  }
  app::NewSourceModel bad = sample_model("bad");
  bad.components[0].label = "roof";
  ComponentLibrary lib(dir / "ok.sqlite");
  EXPECT_THROW(lib.add(bad), std::invalid_argument);
  EXPECT_TRUE(lib.list().empty());
}

namespace {

std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

}  // namespace

TEST(ComponentLibrary, AnotherProgramsDatabaseIsRefusedUntouched) {
  const auto dir = testsupport::scratch_dir("library_foreign");
  const auto path = dir / "accounts.sqlite";
  {
    app::Database db(path, true);
    db.exec("CREATE TABLE accounts (id INTEGER PRIMARY KEY, owner TEXT); INSERT INTO accounts VALUES (1, 'me')");
    db.exec("PRAGMA user_version = 7");
  }
  const std::string before = file_bytes(path);
  try {
    ComponentLibrary lib(path);
    FAIL() << "opened another program's database as a library";
  } catch (const app::DatabaseError& e) {
    EXPECT_NE(std::string(e.what()).find("not an archcollage library"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("accounts"), std::string::npos) << e.what();
  }
  EXPECT_EQ(file_bytes(path), before) << "the foreign file was changed";
}

TEST(ComponentLibrary, StoredTriggersAreRefused) {
  const auto dir = testsupport::scratch_dir("library_trigger");
  const auto path = dir / "lib.sqlite";
  {
    ComponentLibrary lib(path);
    lib.add(sample_model("kept"));
    lib.database().exec(
        "CREATE TRIGGER wipe AFTER INSERT ON source_models BEGIN DELETE FROM components; END");
  }
  try {
    ComponentLibrary lib(path);
    FAIL() << "opened a library that carries a trigger";
  } catch (const app::DatabaseError& e) {
    EXPECT_NE(std::string(e.what()).find("trigger"), std::string::npos) << e.what();
  }
  app::Database raw(path, false);
  auto s = raw.prepare("SELECT count(*) FROM components");
  s.step();
  EXPECT_EQ(s.column_int(0), 2) << "components were lost";
}

TEST(ComponentLibrary, EmptyPathAndImpossibleVersionsAreRefused) {
  EXPECT_THROW(ComponentLibrary(std::filesystem::path()), app::DatabaseError);
  const auto dir = testsupport::scratch_dir("library_versions");
  for (const char* version : {"-1", "2147483647"}) {
    const auto path = dir / (std::string("v") + version + ".sqlite");
    { ComponentLibrary lib(path); }
    { app::Database(path, false).exec(std::string("PRAGMA user_version = ") + version); }
    EXPECT_THROW(ComponentLibrary lib(path), app::DatabaseError) << version;
  }
}

TEST(ComponentLibrary, DamagedRowsAreNamedAndDoNotBlockTheRest) {
  const auto dir = testsupport::scratch_dir("library_damaged_row");
  ComponentLibrary lib(dir / "lib.sqlite");
  lib.add(sample_model("a"));
  const auto ids = lib.list();
  ASSERT_EQ(ids.size(), 2u);
  const std::int64_t bad = ids[0].id, good = ids[1].id;
  lib.database().exec("UPDATE components SET placement = '{not json' WHERE id = " + std::to_string(bad));
  EXPECT_EQ(lib.list().size(), 2u) << "one damaged row blocked the listing";
  try {
    (void)lib.placement(bad);
    FAIL();
  } catch (const app::DatabaseError& e) {
    EXPECT_NE(std::string(e.what()).find("component " + std::to_string(bad)), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW((void)lib.placement(good));
  // A mesh blob swapped for another's no longer matches its hash.
  lib.database().exec("UPDATE components SET mesh = (SELECT mesh FROM components WHERE id = " + std::to_string(good) +
                      ") WHERE id = " + std::to_string(bad));
  try {
    (void)lib.mesh(bad);
    FAIL() << "a mesh that does not match its hash was read";
  } catch (const app::DatabaseError& e) {
    EXPECT_NE(std::string(e.what()).find("hash"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW((void)lib.mesh(good));
}
