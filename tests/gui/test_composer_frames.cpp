// The composer in this process, frame by frame, in a real window: what it
// does to the GPU and to ImGui while the user edits.
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_internal.h>
#include <sqlite3.h>

#include <cstdlib>

#include "cli_runner.hpp"
#include "component_library.hpp"
#include "engine/engine.hpp"
#include "engine/imgui_overlay.hpp"
#include "gui_composer.hpp"
#include "test_support.hpp"

namespace {

class ComposerFrames : public ::testing::Test {
 protected:
  void SetUp() override {
    REQUIRE_DISPLAY();
    dir_ = testsupport::scratch_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    // Any command makes the private library, a copy of the built-in one.
    const auto r = clitest::run("library list", dir_);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ::setenv("ARCHCOLLAGE_AUTOSAVE_DIR", (dir_ / "autosave").c_str(), 1);
    engine::ContextCreateInfo info;
    info.enable_validation = true;
    info.enable_presentation = true;
    info.on_validation_message = [this](const std::string& m) { messages_.push_back(m); };
    context_ = std::make_unique<engine::Context>(info);
  }
  void TearDown() override {
    ui_.reset();
    composer_.reset();
    window_.reset();
    context_.reset();
    for (const std::string& m : messages_) ADD_FAILURE() << "validation message: " << m;
  }
  void open_composer() {
    window_ = std::make_unique<engine::Window>(*context_, engine::WindowCreateInfo{.width = 900, .height = 600});
    composer_ = std::make_unique<app::Composer>(*context_, *window_, app::ComponentLibrary(dir_ / "library.sqlite"));
    ui_ = std::make_unique<engine::ImGuiOverlay>(*context_, *window_);
    ui_->build = [this] {
      composer_->build_ui();
      // What a missing End() or Pop() would leave: more than ImGui's own fallback window open.
      const ImGuiContext& g = *GImGui;
      if (g.CurrentWindowStack.Size != 1 || g.ColorStack.Size != 0 || g.GroupStack.Size != 0 ||
          g.DisabledStackSize != 0 || g.CurrentWindow->IDStack.Size != 1)
        ++unbalanced_frames_;
    };
    ui_->input = [this] {
      if (!mouse_) return;
      ImGui::GetIO().MousePos = {mouse_->x, mouse_->y};
      ImGui::GetIO().MouseDown[0] = mouse_down_;
    };
  }
  bool frame() {
    window_->poll_events();
    composer_->update_scene();
    ++frames_;
    return window_->render(composer_->scene());
  }
  /// A left click at `at` as ImGui sees one: over it, pressed, released (a frame each).
  void click(ImVec2 at) {
    mouse_ = at;
    mouse_down_ = false;
    frame();
    mouse_down_ = true;
    frame();
    mouse_down_ = false;
    frame();
  }

  std::filesystem::path dir_;
  std::vector<std::string> messages_;
  std::unique_ptr<engine::Context> context_;
  std::unique_ptr<engine::Window> window_;
  std::unique_ptr<app::Composer> composer_;
  std::unique_ptr<engine::ImGuiOverlay> ui_;
  std::optional<ImVec2> mouse_;
  bool mouse_down_ = false;
  int frames_ = 0;
  int unbalanced_frames_ = 0;
};

// The highest face looking straight up.
tools::PolygonMesh::Index top_face(const tools::PolygonMesh& mesh) {
  std::optional<tools::PolygonMesh::Index> top;
  for (tools::PolygonMesh::Index f = 0; f < mesh.face_count(); ++f)
    if (mesh.face_normal(f).y > 0.999 && (!top || mesh.face_centroid(f).y > mesh.face_centroid(*top).y)) top = f;
  return top.value_or(0);
}

// Edits replace GPU meshes (a part's mesh when it is deformed or painted, a
// deformation's preview at every step, every mesh when a document opens):
// each goes through the window's deletion queue, and none waits for the
// whole device. The context counts every vkDeviceWaitIdle (Context::wait_idle).
TEST_F(ComposerFrames, EditsRetireMeshesThroughTheDeletionQueueWithoutWaitingForTheDevice) {
  open_composer();
  app::ComponentLibrary library(dir_ / "library.sqlite");
  const auto bottoms = library.list("bottom"), centrals = library.list("central");
  ASSERT_FALSE(bottoms.empty());
  ASSERT_FALSE(centrals.empty());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(frame());
  const std::uint64_t waits = context_->idle_waits();
  std::size_t most_retired = 0;
  auto frames = [&](int n) {
    for (int i = 0; i < n; ++i) {
      frame();
      most_retired = std::max(most_retired, window_->retired_count());
    }
  };
  const app::InstanceId bottom = composer_->add_component(bottoms[0].id);
  frames(2);
  const app::InstanceId central = composer_->add_component(centrals[0].id);
  frames(2);
  composer_->snap_to_master(central);
  frames(2);
  composer_->begin_deform(central, top_face(composer_->document().mesh_of(central)));
  for (double h : {0.5, 1.0, 1.5}) {
    composer_->deform_to(h);  // each step replaces the preview
    frames(1);
  }
  composer_->commit_deform();
  composer_->end_deform();
  frames(2);
  EXPECT_EQ(composer_->document().instance(central).deformations.size(), 1u);
  composer_->set_mode(app::ComposerMode::texture);  // every part drawn in a paint: new meshes
  frames(2);
  composer_->paint(bottom, "brick");
  frames(2);
  composer_->set_mode(app::ComposerMode::normal);
  composer_->undo();
  frames(2);
  composer_->save(dir_ / "two.archcollage");
  composer_->remove(central);
  frames(2);
  composer_->open(dir_ / "two.archcollage");  // every mesh of the old document retired
  frames(2);
  composer_->new_document();
  frames(2);
  EXPECT_GT(most_retired, 0u) << "no edit retired a mesh: the test exercised nothing";
  EXPECT_EQ(context_->idle_waits(), waits) << "an edit waited for the whole device";
  frames(2);  // two frames in flight: after two more, all that was retired is gone
  EXPECT_EQ(window_->retired_count(), 0u);
  EXPECT_EQ(unbalanced_frames_, 0);
}

// issue 22: an action that fails when its button is pressed (here Add, on a
// library whose component meshes are damaged) is reported in the status
// line, and the composer goes on drawing frames with ImGui balanced.
TEST_F(ComposerFrames, AnAddThatThrowsIsReportedAndTheFramesGoOn) {
  std::string damaged_name;
  {
    app::ComponentLibrary library(dir_ / "library.sqlite");
    const auto tops = library.list("top");
    ASSERT_FALSE(tops.empty());
    damaged_name = tops[0].name;
  }
  // Every "top" part's mesh damaged, so whichever Add the click hits fails.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((dir_ / "library.sqlite").c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "UPDATE components SET mesh = X'00112233' WHERE label = 'top'", nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(db);
  open_composer();
  composer_->set_palette_filter(damaged_name);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(frame());
  // The first palette row's Add button sits below the part's name and size,
  // right of its thumbnail; its height depends on the font, so try down the column.
  bool failed = false;
  for (float y = 100.0f; y <= 220.0f && !failed; y += 5.0f) {
    click({110.0f, y});
    // Hovering the row shows its source model, which fails too (and says so first).
    failed = composer_->status_is_error() && composer_->status().rfind("source model", 0) != 0;
  }
  ASSERT_TRUE(failed) << "no click reached an Add button";
  EXPECT_NE(composer_->status().find("does not match its stored hash"), std::string::npos) << composer_->status();
  EXPECT_TRUE(composer_->document().instances().empty());
  const int before = frames_;
  mouse_.reset();
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(frame()) << "a frame after the failed Add was not drawn";
  EXPECT_EQ(frames_, before + 5);
  EXPECT_EQ(unbalanced_frames_, 0) << "ImGui's stacks were left unbalanced";
  // And the composer still works: a part whose mesh is whole is added.
  app::ComponentLibrary library(dir_ / "library.sqlite");
  composer_->add_component(library.list("bottom").at(0).id);
  EXPECT_TRUE(frame());
  EXPECT_EQ(composer_->document().instances().size(), 1u);
}

}  // namespace
