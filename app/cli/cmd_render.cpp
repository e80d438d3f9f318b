#include <chrono>
#include <iostream>

#include "commands.hpp"
#include "tools/atomic_file.hpp"
#include "model_source.hpp"
#include "render_bridge.hpp"

namespace app {

const CommandSpec& render_spec() {
  static const CommandSpec spec{
      "render",
      "MODEL --out FILE.png [--size WxH] [--view iso|front|back|left|right|top|bottom] [options]",
      "render a model or a composition to a PNG, headless",
      "Renders MODEL (a model file, or a .archcollage composition) offscreen and writes\n"
      "a PNG. Needs no display. The view frames the whole model.\n"
      "Collage styles (3D Collage, section 6): back-to-front draws each element (a\n"
      "composition's instance; a model file is one) whole, farthest first, so parts that\n"
      "intersect look stacked; depth-darkening darkens what lies just behind a nearer\n"
      "edge, so intersections read as cut out.",
      {{"out", "FILE.png", "the image to write (required)"},
       {"size", "WxH", "image size in pixels (default 1280x720)"},
       {"view", "VIEW", "iso (default), front, back, left, right, top or bottom"},
       {"style", "STYLE", "standard (default), back-to-front or depth-darkening"},
       {"wireframe", "", "draw polygon outlines over the shading"},
       {"no-grid", "", "leave out the ground grid"},
       {"device", "NAME", "use the Vulkan device whose name contains NAME"}},
      1,
      1};
  return spec;
}

int run_render(const ParsedArgs& args) {
  const auto out = args.value("out");
  if (!out) throw UsageError("--out FILE.png is required");
  const auto size = args.value("size") ? parse_size("--size", *args.value("size")) : std::array<int, 2>{1280, 720};
  const auto view = args.value("view") ? parse_view("view", *args.value("view")) : engine::ViewPreset::Iso;
  engine::RenderOptions style;
  if (const auto name = args.value("style")) {
    const auto parsed = engine::parse_render_style(*name);
    if (!parsed) throw UsageError("--style: '" + *name + "' is not a style (standard, back-to-front, depth-darkening)");
    style.style = *parsed;
  }

  std::vector<std::string> notes;
  const auto drawables = load_drawables(args.positionals()[0], &notes);
  auto context = make_context({false, args.value("device").value_or("")});
  {
    DrawableScene s = make_scene(*context, drawables, args.flag("wireframe"));
    for (const std::string& m : s.missing_textures) notes.push_back("texture not shown (drawn in its colour): " + m);
    print_notes(notes);
    s.scene.grid.visible = !args.flag("no-grid");
    engine::OffscreenTarget target(*context, {.width = std::uint32_t(size[0]), .height = std::uint32_t(size[1])});
    engine::Camera camera;
    camera.set_preset(view);
    camera.frame(s.scene.bounds(), float(size[0]) / float(size[1]));
    target.render(s.scene, camera, style);
    // Through the atomic writer: a full disk keeps the old image and fails.
    tools::write_file_atomically(*out, std::span<const std::uint8_t>(engine::encode_png(target.read_pixels())));
  }
  return finish_with_validation(*context, 0);
}

}  // namespace app
