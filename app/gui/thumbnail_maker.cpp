#include "thumbnail_maker.hpp"

#include "model_source.hpp"

namespace app {

ThumbnailMaker::ThumbnailMaker(engine::Context& context, std::uint32_t width, std::uint32_t height)
    : context_(context), target_(context, {.width = width, .height = height}) {}

std::vector<std::uint8_t> ThumbnailMaker::operator()(const tools::PolygonMesh& mesh) {
  // Drawn as `render` draws a model, each material with its texture file, so
  // that a textured part looks in the palette as it will in the view.
  const DrawableScene drawn = make_scene(context_, {LoadedDrawable{"", mesh, embedded_, nullptr}}, false);
  engine::Scene scene = drawn.scene;
  scene.grid.visible = false;
  engine::Camera camera;
  camera.set_preset(engine::ViewPreset::Iso);
  const auto extent = target_.extent();
  camera.frame(scene.bounds(), float(extent.width) / float(extent.height));
  target_.render(scene, camera);
  return engine::encode_png(target_.read_pixels());
}

}  // namespace app
