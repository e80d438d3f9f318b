#include <GLFW/glfw3.h>
#include <fcntl.h>
#include <imgui.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <cstdlib>
#include <iostream>

#include "commands.hpp"
#include "tools/atomic_file.hpp"
#include "engine/imgui_overlay.hpp"
#include "gui_composer.hpp"
#include "gui_script.hpp"
#include "render_bridge.hpp"

namespace app {

const CommandSpec& gui_spec() {
  static const CommandSpec spec{
      "gui",
      "[COMPOSITION] [options]",
      "open the composer window (also what 'archcollage' alone does)",
      "Opens the interactive composer, with COMPOSITION (.archcollage) when given.\n"
      "Palettes (left) load library components next to the active master; the new part\n"
      "becomes the master. Left-drag moves the selected part (Shift: vertically) and snaps\n"
      "it onto its master when their faces come close; middle-drag orbits, right-drag pans,\n"
      "the wheel zooms, F frames. Ctrl+Z undoes, Ctrl+Shift+Z or Ctrl+Y redoes, Ctrl+S saves,\n"
      "Delete removes the selected part. Texture mode paints parts by clicking them; the\n"
      "'deform face' tool shapes a face with a Bezier patch (drag its red control points).\n"
      "--script runs one action per frame (see app/gui/gui_script.hpp), for tests.",
      {{"library", "PATH", "component library (default: the per-user library)"},
       {"script", "FILE", "run the actions in FILE, one per frame"},
       {"screenshot", "FILE.png", "after the script (or a few frames), save the window's image and close"},
       {"size", "WxH", "window size (default 1400x850)"},
       {"device", "NAME", "use the Vulkan device whose name contains NAME"}},
      0,
      1};
  return spec;
}

namespace {

// ARCHCOLLAGE_FRAME_COUNTER=FILE: the number of frames begun so far, rewritten
// in place at the start of each, after the frame's input events were polled.
// Tests that drive the window with real X input (xdotool) wait on it for
// frames instead of sleeping: two frames after an event, it has been handled.
class FrameCounterFile {
 public:
  FrameCounterFile() {
    const char* path = std::getenv("ARCHCOLLAGE_FRAME_COUNTER");
    if (!path || !*path) return;
    fd_ = ::open(path, O_WRONLY | O_CREAT | O_TRUNC | O_NOFOLLOW | O_CLOEXEC, 0600);
    if (fd_ < 0) throw std::runtime_error(std::string("ARCHCOLLAGE_FRAME_COUNTER: cannot write ") + path);
  }
  ~FrameCounterFile() {
    if (fd_ >= 0) ::close(fd_);
  }
  FrameCounterFile(const FrameCounterFile&) = delete;
  FrameCounterFile& operator=(const FrameCounterFile&) = delete;
  void count_frame() {
    if (fd_ < 0) return;
    char text[24];
    // Fixed width, so a reader never sees a shorter number's leftover digits.
    const int n = std::snprintf(text, sizeof text, "%20llu\n", static_cast<unsigned long long>(++frames_));
    if (::pwrite(fd_, text, static_cast<std::size_t>(n), 0) != n) {
      ::close(fd_);
      fd_ = -1;  // a test hook: stop rather than fail the session
    }
  }

 private:
  int fd_ = -1;
  std::uint64_t frames_ = 0;
};

// ARCHCOLLAGE_FRAME_TIMES=FILE: each frame's duration (from the start of one
// frame's callback to the next one's) in milliseconds and whether the
// collage worker was busy (running, or its result not yet collected) when
// it began, one "MS BUSY" line a frame, written when the window closes.
// Tests compare the frames during a run with the frames before it.
class FrameTimesFile {
 public:
  FrameTimesFile() {
    if (const char* path = std::getenv("ARCHCOLLAGE_FRAME_TIMES"); path && *path) path_ = path;
  }
  void frame_began(bool collage_busy) {
    if (path_.empty()) return;
    const auto now = std::chrono::steady_clock::now();
    if (last_) text_ += std::to_string(std::chrono::duration<double, std::milli>(now - *last_).count()) + " " +
                        (last_busy_ ? "1" : "0") + "\n";
    last_ = now;
    last_busy_ = collage_busy;
  }
  void write() const {
    if (!path_.empty()) tools::write_file_atomically(path_, std::span<const char>(text_.data(), text_.size()));
  }

 private:
  std::filesystem::path path_;
  std::optional<std::chrono::steady_clock::time_point> last_;
  bool last_busy_ = false;
  std::string text_;
};

}  // namespace

int run_gui(const ParsedArgs& args) {
  const auto size = args.value("size") ? parse_size("--size", *args.value("size")) : std::array<int, 2>{1400, 850};
  const auto screenshot = args.value("screenshot");
  std::optional<ScriptRunner> script;
  if (auto file = args.value("script")) script.emplace(read_gui_script(*file));
  // A composition that cannot be read fails before any window opens.
  std::optional<Composition> initial;
  if (!args.positionals().empty()) initial = load_composition(args.positionals()[0]);
  ComponentLibrary library =
      open_library(args.value("library") ? std::optional<std::filesystem::path>(*args.value("library")) : std::nullopt);

  auto context = make_context({true, args.value("device").value_or("")});
  int code = 0;
  {
    engine::Window window(*context, {.title = "archcollage", .width = size[0], .height = size[1]});
    window.camera().set_preset(engine::ViewPreset::Iso);
    Composer composer(*context, window, std::move(library));
    if (initial) composer.open(std::move(*initial), args.positionals()[0]);
    composer.offer_recovery(find_recoverable_work());
    engine::ImGuiOverlay ui(*context, window);
    ui.build = [&] { composer.build_ui(); };
    window.on_mouse_button = [&](engine::MouseButton b, bool pressed, glm::vec2 cursor, int mods) {
      composer.mouse_button(b, pressed, cursor, mods);
    };
    window.on_key = [&](int key, int action, int mods) { composer.key(key, action, mods); };

    int settle = 0;  // frames drawn after the script, before the final screenshot
    bool capture_requested = false;
    bool closing = false;  // closed by the script or the screenshot: no question asked
    auto close = [&](engine::Window& w) {
      closing = true;
      w.request_close();
    };
    FrameCounterFile frame_counter;
    FrameTimesFile frame_times;
    window.run(composer.scene(), [&](engine::Window& w) {
      frame_counter.count_frame();
      frame_times.frame_began(composer.collage_busy());
      if (!closing && glfwWindowShouldClose(w.glfw_window()) && !composer.confirm_close())
        glfwSetWindowShouldClose(w.glfw_window(), GLFW_FALSE);
      double x = 0, y = 0;
      glfwGetCursorPos(w.glfw_window(), &x, &y);
      composer.mouse_moved({float(x), float(y)});
      if (script) {
        try {
          script->step(composer, w);
        } catch (const std::exception& e) {
          std::cerr << "archcollage gui: " << e.what() << "\n";
          code = 1;
          close(w);
        }
      }
      composer.update_scene();
      const bool script_done = !script || script->finished();
      if (script && script->quit_requested() && script_done) close(w);
      if (screenshot && script_done) {
        if (auto image = w.take_capture()) {
          tools::write_file_atomically(*screenshot, std::span<const std::uint8_t>(engine::encode_png(*image)));
          close(w);
        } else if (++settle >= 3 && !capture_requested) {
          w.request_capture();
          capture_requested = true;
        }
      }
    });
    frame_times.write();
  }
  return finish_with_validation(*context, code);
}

}  // namespace app
