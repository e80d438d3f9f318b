#include <iostream>

#include "commands.hpp"
#include "tools/atomic_file.hpp"
#include "model_source.hpp"
#include "render_bridge.hpp"

namespace app {

const CommandSpec& view_spec() {
  static const CommandSpec spec{
      "view",
      "MODEL [options]",
      "open a window showing a model or a composition",
      "Opens MODEL in a window. Mouse: middle-drag orbits, shift+middle-drag or right-drag\n"
      "pans, the wheel zooms towards the cursor. Keys: F frames the model, 0 iso, 1 front,\n"
      "2 back, 3 right, 4 left, 5 top, W toggles the wireframe, Esc closes.",
      {{"size", "WxH", "window size (default 1280x720)"},
       {"wireframe", "", "start with polygon outlines drawn"},
       {"device", "NAME", "use the Vulkan device whose name contains NAME"},
       {"screenshot", "FILE.png", "after --frames frames, save the window's image and close (for tests)"},
       {"frames", "N", "frames to draw before --screenshot (default 5)"}},
      1,
      1};
  return spec;
}

int run_view(const ParsedArgs& args) {
  const auto size = args.value("size") ? parse_size("--size", *args.value("size")) : std::array<int, 2>{1280, 720};
  const auto screenshot = args.value("screenshot");
  const int frames = args.value("frames") ? parse_int("--frames", *args.value("frames"), 1, 100000) : 5;
  const std::string path = args.positionals()[0];
  std::vector<std::string> notes;
  const auto drawables = load_drawables(path, &notes);

  auto context = make_context({true, args.value("device").value_or("")});
  {
    DrawableScene s = make_scene(*context, drawables, args.flag("wireframe"));
    for (const std::string& m : s.missing_textures) notes.push_back("texture not shown (drawn in its colour): " + m);
    print_notes(notes);
    engine::Window window(*context, {.title = "archcollage - " + path, .width = size[0], .height = size[1]});
    window.camera().set_preset(engine::ViewPreset::Iso);
    window.camera().frame(s.scene.bounds(), float(size[0]) / float(size[1]));
    window.on_key = [&](int key, int action, int) {
      if (action != 1) return;  // GLFW_PRESS
      if (key == 87)            // GLFW_KEY_W
        for (auto& item : s.scene.items) item.wireframe = !item.wireframe;
      if (key == 256) window.request_close();  // GLFW_KEY_ESCAPE
    };
    int drawn = 0;
    bool captured = false;
    window.run(s.scene, [&](engine::Window& w) {
      if (!screenshot) return;
      if (w.frames_presented() >= std::uint64_t(frames) && !captured) {
        if (auto image = w.take_capture()) {
          tools::write_file_atomically(*screenshot, std::span<const std::uint8_t>(engine::encode_png(*image)));
          captured = true;
          w.request_close();
        } else if (drawn++ == 0) {
          w.request_capture();
        }
      }
    });
  }
  return finish_with_validation(*context, 0);
}

}  // namespace app
