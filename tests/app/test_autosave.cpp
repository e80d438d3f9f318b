// Autosave (autosave.hpp): when it saves, what it leaves, what is offered.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "autosave.hpp"
#include "content/builtin_buildings.hpp"
#include "test_support.hpp"
#include "undo_stack.hpp"

using namespace app;

namespace {

std::string add_building(Composition& doc) {
  ComponentAsset a;
  a.name = "pagoda";
  a.label = "central";
  a.mesh = std::make_shared<const tools::PolygonMesh>(content::find_builtin_building("pagoda")->generate());
  return doc.add_asset(std::move(a));
}

pid_t exited_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

}  // namespace

TEST(Autosave, SavesAfterTheStatedEditsAndRemovesItsFileWhenDone) {
  const auto dir = testsupport::scratch_dir("autosave_policy");
  Composition doc;
  UndoStack undo(doc);
  const std::string hash = add_building(doc);
  std::filesystem::path file;
  {
    Autosave autosave({.edits = 2, .interval = std::chrono::hours(1)}, dir);
    file = autosave.file();
    EXPECT_FALSE(autosave.tick(doc, undo.revision(), std::nullopt));  // the starting point
    undo.apply(add_instance(hash, "a", {}));
    EXPECT_FALSE(autosave.tick(doc, undo.revision(), std::nullopt));
    EXPECT_FALSE(std::filesystem::exists(file)) << "saved after one edit of two";
    undo.apply(add_instance(hash, "b", tools::Transform::from_translation({0, 5, 0})));
    EXPECT_FALSE(autosave.tick(doc, undo.revision(), std::string("/somewhere/house.archcollage")));
    ASSERT_TRUE(std::filesystem::exists(file));
    EXPECT_EQ(load_composition(file).instances().size(), 2u);
    EXPECT_EQ(autosave.saves(), 1u);
    // Nothing changed: no new save.
    EXPECT_FALSE(autosave.tick(doc, undo.revision(), std::nullopt));
    EXPECT_EQ(autosave.saves(), 1u);
    // A live session's file is not offered.
    EXPECT_TRUE(find_recoverable_work(dir).empty());
    // Saved by the user: nothing to recover.
    autosave.saved(undo.revision());
    EXPECT_FALSE(std::filesystem::exists(file));
    // (The composer ticks every frame, so each edit is seen on its own.)
    undo.apply(add_instance(hash, "c", {}));
    EXPECT_FALSE(autosave.tick(doc, undo.revision(), std::nullopt));
    undo.apply(add_instance(hash, "d", {}));
    EXPECT_FALSE(autosave.tick(doc, undo.revision(), std::nullopt));
    EXPECT_TRUE(std::filesystem::exists(file));
  }
  EXPECT_FALSE(std::filesystem::exists(file)) << "a session that ended left its recovery file";
}

TEST(Autosave, TheIntervalSavesASingleEdit) {
  const auto dir = testsupport::scratch_dir("autosave_interval");
  Composition doc;
  UndoStack undo(doc);
  const std::string hash = add_building(doc);
  Autosave autosave({.edits = 100, .interval = std::chrono::seconds(0)}, dir);
  (void)autosave.tick(doc, undo.revision(), std::nullopt);
  undo.apply(add_instance(hash, "a", {}));
  (void)autosave.tick(doc, undo.revision(), std::nullopt);
  EXPECT_TRUE(std::filesystem::exists(autosave.file()));
}

TEST(Autosave, WorkOfAGoneSessionIsOfferedNewestFirstAndDamagedFilesAreNot) {
  const auto dir = testsupport::scratch_dir("autosave_offer");
  Composition doc;
  UndoStack undo(doc);
  const std::string hash = add_building(doc);
  undo.apply(add_instance(hash, "a", {}));
  const pid_t gone = exited_pid();
  const auto left = dir / ("session-" + std::to_string(gone) + ".archcollage");
  save_composition(doc, left);
  std::ofstream(dir / ("session-" + std::to_string(gone) + ".path")) << "/home/me/tower.archcollage";
  std::ofstream(dir / ("session-" + std::to_string(exited_pid()) + ".archcollage")) << "{ damaged";
  std::ofstream(dir / "notes.txt") << "not ours";
  const auto offered = find_recoverable_work(dir);
  ASSERT_EQ(offered.size(), 1u);
  EXPECT_EQ(offered[0].file, left);
  EXPECT_EQ(offered[0].instances, 1u);
  ASSERT_TRUE(offered[0].document.has_value());
  EXPECT_EQ(*offered[0].document, "/home/me/tower.archcollage");
  EXPECT_EQ(load_recovered(offered[0]).instances().at(0).name, "a");
  discard_recoverable(offered[0]);
  EXPECT_FALSE(std::filesystem::exists(left));
  EXPECT_TRUE(find_recoverable_work(dir).empty());
}
