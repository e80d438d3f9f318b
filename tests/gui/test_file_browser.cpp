// The composer's file panel without a window: what a folder lists and what
// clicking through it chooses (gui_file_browser.hpp).
#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "gui_file_browser.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

void touch(const fs::path& p) { std::ofstream(p) << "x"; }

std::vector<std::string> names(const std::vector<app::FolderEntry>& entries) {
  std::vector<std::string> out;
  for (const auto& e : entries) out.push_back(e.is_folder ? e.name + "/" : e.name);
  return out;
}

}  // namespace

TEST(FileBrowser, ListsFoldersFirstThenMatchingFilesByNameIgnoringCase) {
  const auto dir = testsupport::scratch_dir("file_browser_list");
  fs::create_directories(dir / "zoo");
  fs::create_directories(dir / "Art");
  fs::create_directories(dir / ".git");
  for (const char* f : {"b.glb", "A.OBJ", "c.fbx", "notes.txt", ".hidden.obj", "d.archcollage"}) touch(dir / f);
  fs::create_symlink(dir / "zoo", dir / "link-to-zoo");
  fs::create_symlink(dir / "gone.obj", dir / "dangling.obj");
  const std::vector<std::string> models{".fbx", ".glb", ".obj"};
  EXPECT_EQ(names(app::list_folder(dir, models)),
            (std::vector<std::string>{"Art/", "link-to-zoo/", "zoo/", "A.OBJ", "b.glb", "c.fbx"}));
  const std::vector<std::string> compositions{".archcollage"};
  EXPECT_EQ(names(app::list_folder(dir, compositions)),
            (std::vector<std::string>{"Art/", "link-to-zoo/", "zoo/", "d.archcollage"}));
  // No extensions: every file (not hidden ones, not dangling links).
  EXPECT_EQ(app::list_folder(dir, {}).size(), 8u);
}

TEST(FileBrowser, AFolderThatCannotBeListedIsNamedInTheError) {
  const auto dir = testsupport::scratch_dir("file_browser_missing");
  try {
    (void)app::list_folder(dir / "nowhere", {});
    FAIL() << "listed a folder that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "nowhere").string()), std::string::npos) << e.what();
  }
  // The browser says so in its panel rather than throwing: a click on Up still works.
  app::FileBrowser b;
  b.show(dir / "nowhere", "", {});
  EXPECT_TRUE(b.entries().empty());
  b.pick("..");
  EXPECT_EQ(b.folder(), dir);
}

TEST(FileBrowser, ClickingIntoFoldersAndOnAFileChoosesItsPath) {
  const auto dir = testsupport::scratch_dir("file_browser_pick");
  fs::create_directories(dir / "models" / "kit");
  touch(dir / "models" / "kit" / "wall.fbx");
  app::FileBrowser b;
  b.show(dir, "", {".fbx"});
  EXPECT_EQ(b.folder(), dir);
  EXPECT_TRUE(b.chosen().empty()) << "nothing chosen yet";
  b.pick("models");
  b.pick("kit");
  EXPECT_EQ(b.folder(), dir / "models" / "kit");
  b.pick("wall.fbx");
  EXPECT_EQ(b.chosen(), dir / "models" / "kit" / "wall.fbx");
  b.pick("..");
  EXPECT_EQ(b.folder(), dir / "models");
  EXPECT_EQ(b.chosen(), dir / "models" / "wall.fbx") << "the name is taken in the folder shown";
  EXPECT_THROW(b.pick("roof.fbx"), std::runtime_error);
  // A name given up front (saving), and an absolute path, which stands alone.
  b.show(dir / "models" / "", "house.archcollage", {".archcollage"});
  EXPECT_EQ(b.folder(), dir / "models") << "a trailing slash names the same folder";
  EXPECT_EQ(b.chosen(), dir / "models" / "house.archcollage");
  b.show(dir, "/tmp/elsewhere.archcollage", {".archcollage"});
  EXPECT_EQ(b.chosen(), fs::path("/tmp/elsewhere.archcollage"));
}

TEST(FileBrowser, ARelativeFolderIsShownAbsolute) {
  const auto dir = testsupport::scratch_dir("file_browser_relative");
  fs::create_directories(dir / "sub");
  const fs::path here = fs::current_path();
  fs::current_path(dir);
  app::FileBrowser b;
  b.show("sub", "", {});
  fs::current_path(here);
  EXPECT_EQ(b.folder(), dir / "sub");
}
