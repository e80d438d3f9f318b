// Engine-level window test: a real GLFW window with a swapchain (run under Xvfb by
// scripts/run-tests.sh). Frames, resize, iconify/restore, all without validation messages.
#include "test_support.hpp"

#include <engine/engine.hpp>
#include <engine/imgui_overlay.hpp>
#include <imgui.h>
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>

#include <chrono>
#include <functional>
#include <cstdlib>
#include <thread>

#include <unistd.h>

using namespace engine;

namespace {

class WindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    REQUIRE_DISPLAY();
    ContextCreateInfo info;
    info.enable_validation = true;
    info.enable_presentation = true;
    info.on_validation_message = [this](const std::string& m) { messages_.push_back(m); };
    context_ = std::make_unique<Context>(info);
  }
  void TearDown() override {
    context_.reset();  // destruction can report leaks too
    for (const std::string& m : messages_) ADD_FAILURE() << "validation message: " << m;
  }
  Context& context() { return *context_; }

  /// Renders until `done` holds or two seconds pass (window systems apply changes asynchronously).
  static void render_until(Window& window, const Scene& scene, const std::function<bool()>& done) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (std::chrono::steady_clock::now() < deadline) {
      window.poll_events();
      window.render(scene);
      if (done()) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  std::vector<std::string> messages_;
  std::unique_ptr<Context> context_;
};

Scene red_cube_scene(const GpuMesh& cube) {
  Scene scene;
  scene.grid.visible = false;
  scene.background = {0.5f, 0.5f, 0.5f, 1.0f};
  scene.items.push_back({.mesh = &cube, .colour = {1, 0, 0, 1}});
  return scene;
}

TEST_F(WindowTest, DrawsFramesSurvivesResizeAndIconify) {
  GpuMesh cube(context(), make_box(glm::vec3(-1), glm::vec3(1)));
  const Scene scene = red_cube_scene(cube);
  Window window(context(), {.title = "engine window test", .width = 320, .height = 240});
  window.camera().set_preset(ViewPreset::Iso);
  window.camera().frame(scene.bounds(), window.aspect());

  for (int i = 0; i < 5; ++i) {
    window.poll_events();
    EXPECT_TRUE(window.render(scene));
  }
  EXPECT_EQ(window.frames_presented(), 5u);
  EXPECT_EQ(window.extent().width, 320u);

  // What is on screen: red cube in the middle, background at the corners.
  window.request_capture();
  ASSERT_TRUE(window.render(scene));
  std::optional<RgbaImage> shot = window.take_capture();
  if (window.swapchain().transfer_source()) {
    ASSERT_TRUE(shot.has_value());
    ASSERT_EQ(shot->width, 320u);
    const auto centre = shot->at(160, 120);
    EXPECT_GT(centre[0], 60);
    EXPECT_LT(centre[1], 10);
    EXPECT_NEAR(shot->at(2, 2)[0], 128, 2);
    write_png(testsupport::scratch_dir("gui-window") / "capture.png", *shot);
  }

  // Resize: the swapchain follows the framebuffer.
  const uint32_t recreations = window.swapchain_recreations();
  glfwSetWindowSize(window.glfw_window(), 480, 300);
  render_until(window, scene, [&] { return window.extent().width == 480u && window.extent().height == 300u; });
  EXPECT_EQ(window.extent().width, 480u);
  EXPECT_EQ(window.extent().height, 300u);
  EXPECT_GT(window.swapchain_recreations(), recreations);
  window.request_capture();
  window.render(scene);
  if (auto resized = window.take_capture()) {
    EXPECT_EQ(resized->width, 480u);
    EXPECT_GT(resized->at(240, 150)[0], 60);
  }

  // Iconify and restore; without a window manager iconify may be a no-op, either way
  // rendering must carry on (render() returns false while the framebuffer is 0x0).
  glfwIconifyWindow(window.glfw_window());
  for (int i = 0; i < 5; ++i) {
    window.poll_events();
    window.render(scene);
  }
  glfwRestoreWindow(window.glfw_window());
  const uint64_t before = window.frames_presented();
  render_until(window, scene, [&] { return window.frames_presented() >= before + 3; });
  EXPECT_GE(window.frames_presented(), before + 3);
}

TEST_F(WindowTest, RunLoopCallsPerFrameUntilClosed) {
  GpuMesh cube(context(), make_box(glm::vec3(-1), glm::vec3(1)));
  Scene scene = red_cube_scene(cube);
  Window window(context(), {.width = 200, .height = 150});
  window.camera().frame(scene.bounds(), window.aspect());
  int calls = 0;
  window.run(scene, [&](Window& w) {
    // The per-frame hook may edit the scene and the camera.
    scene.items[0].colour = {0, 1, 0, 1};
    w.camera().orbit(0.05f, 0.0f);
    if (++calls == 10) w.request_close();
  });
  EXPECT_EQ(calls, 10);
  EXPECT_GE(window.frames_presented(), 9u);
}

TEST_F(WindowTest, OverlayHookRunsEveryFrameOnTheSwapchainImage) {
  GpuMesh cube(context(), make_box(glm::vec3(-1), glm::vec3(1)));
  const Scene scene = red_cube_scene(cube);
  Window window(context(), {.width = 160, .height = 120});
  int overlay_calls = 0;
  window.overlay = [&](const OverlayFrame& f) {
    EXPECT_NE(f.cmd, VK_NULL_HANDLE);
    EXPECT_EQ(f.view, window.swapchain().views()[f.image_index]);
    EXPECT_EQ(f.extent.width, 160u);
    ++overlay_calls;
  };
  for (int i = 0; i < 4; ++i) window.render(scene);
  EXPECT_EQ(overlay_calls, 4);
}

TEST(WindowWithoutPresentation, IsRejectedWithAReason) {
  Context context({.enable_validation = false});  // no presentation: no display needed for this check
  try {
    Window window(context);
    ADD_FAILURE() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("enable_presentation"), std::string::npos);
  }
}

}  // namespace

namespace {

TEST_F(WindowTest, ImGuiOverlayDrawsOverTheScene) {
  GpuMesh cube(context(), make_box(glm::vec3(-1), glm::vec3(1)));
  const Scene scene = red_cube_scene(cube);
  Window window(context(), {.width = 320, .height = 240});
  window.camera().frame(scene.bounds(), window.aspect());
  int builds = 0;
  {
    ImGuiOverlay ui(context(), window);
    EXPECT_THROW(ImGuiOverlay(context(), window), std::logic_error);
    ui.build = [&] {
      ++builds;
      ImGui::SetNextWindowPos(ImVec2(0, 0));
      ImGui::SetNextWindowSize(ImVec2(120, 80));
      ImGui::Begin("panel");
      ImGui::Text("hello");
      ImGui::End();
    };
    for (int i = 0; i < 3; ++i) window.render(scene);
    window.request_capture();
    window.render(scene);
    if (auto shot = window.take_capture()) {
      write_png(testsupport::scratch_dir("gui-imgui") / "capture.png", *shot);
      // The ImGui panel's dark background covers the grey top-left corner.
      EXPECT_LT(shot->at(60, 50)[0], 100);
      EXPECT_GT(std::abs(int(shot->at(60, 50)[0]) - int(shot->at(300, 230)[0])), 30);
    }
    // Resizing rebuilds the overlay's framebuffers.
    glfwSetWindowSize(window.glfw_window(), 400, 260);
    render_until(window, scene, [&] { return window.extent().width == 400u; });
    EXPECT_EQ(window.extent().width, 400u);
  }
  EXPECT_GE(builds, 5);
  EXPECT_FALSE(window.overlay) << "the overlay unhooks itself";
  EXPECT_TRUE(window.render(scene));
}

}  // namespace

namespace {

// A mesh handed to the window's deletion queue while the frame that drew it
// may still be in flight: with two frames in flight, the frame after next
// waits for that frame's fence and only then destroys it. The validation
// layers fail the test if a buffer is destroyed while a command buffer that
// uses it is pending.
struct RetiredMesh {
  std::unique_ptr<GpuMesh> mesh;
  std::function<void()> on_destroy;
  ~RetiredMesh() {
    mesh.reset();
    on_destroy();
  }
};

TEST_F(WindowTest, ARetiredMeshIsDestroyedOnlyAfterTheFenceOfTheLastFrameThatDrewIt) {
  Window window(context(), {.width = 320, .height = 240});
  auto cube = std::make_unique<GpuMesh>(context(), make_box(glm::vec3(-1), glm::vec3(1)));
  Scene scene = red_cube_scene(*cube);
  window.camera().frame(scene.bounds(), window.aspect());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(window.render(scene));
  const std::uint64_t waits = context().idle_waits();
  const std::uint64_t drawn_by = window.frames_begun();  // the last frame that drew the cube
  bool destroyed = false;
  std::uint64_t completed_then = 0, begun_then = 0;
  window.retire(std::unique_ptr<RetiredMesh>(new RetiredMesh{std::move(cube), [&] {
    destroyed = true;
    completed_then = window.frames_completed();
    begun_then = window.frames_begun();
  }}));
  scene.items.clear();
  EXPECT_EQ(window.retired_count(), 1u);
  ASSERT_TRUE(window.render(scene));  // waits for the frame before the cube's last
  EXPECT_FALSE(destroyed) << "destroyed while the frame that drew it may still run";
  ASSERT_TRUE(window.render(scene));  // waits for the cube's last frame
  EXPECT_TRUE(destroyed);
  EXPECT_GE(completed_then, drawn_by);
  EXPECT_EQ(begun_then, drawn_by + 1) << "destroyed as soon as its frame was done, before the next began";
  EXPECT_EQ(window.retired_count(), 0u);
  EXPECT_EQ(context().idle_waits(), waits) << "retiring waited for the whole device";
}

}  // namespace

// The window's view keys (here 5: top view) turn the camera, but not while
// keyboard_captured says the keyboard is someone else's (a text field).
TEST_F(WindowTest, ViewKeysAreIgnoredWhileTheKeyboardIsCaptured) {
  if (std::system("command -v xdotool >/dev/null 2>&1") != 0) GTEST_SKIP() << "xdotool is not installed";
  GpuMesh cube(context(), make_box(glm::vec3(-1), glm::vec3(1)));
  const Scene scene = red_cube_scene(cube);
  const std::string title = "archcollage-key-test-" + std::to_string(::getpid());
  Window window(context(), {.title = title, .width = 200, .height = 150});
  window.camera().set_preset(ViewPreset::Iso);
  const float iso_pitch = window.camera().pitch;
  auto press_5 = [&] {
    render_until(window, scene, [] { return false; });  // mapped and drawing
    const std::string cmd = "xdotool search --sync --name '" + title + "' | head -1 | xargs -I{} xdotool key --window {} 5";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
  };
  bool captured = true;
  window.keyboard_captured = [&] { return captured; };
  press_5();
  render_until(window, scene, [] { return false; });
  EXPECT_EQ(window.camera().pitch, iso_pitch) << "a captured key moved the camera";

  captured = false;
  press_5();
  render_until(window, scene, [&] { return window.camera().pitch != iso_pitch; });
  EXPECT_NE(window.camera().pitch, iso_pitch) << "the view key did nothing";
}
