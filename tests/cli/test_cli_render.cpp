#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "cli_runner.hpp"
#include "component_library.hpp"
#include "engine/png.hpp"
#include "test_support.hpp"

using clitest::quote;
using clitest::run;

namespace {

struct Coverage {
  double fraction = 0.0;             ///< of pixels that are not background
  int min_x = 1 << 30, min_y = 1 << 30, max_x = -1, max_y = -1;
  int darkest = 255, brightest = 0;  ///< luminance range over the model's pixels
};

// Background is the corner colour (no grid); everything else is the model.
Coverage coverage(const engine::RgbaImage& image) {
  Coverage c;
  const auto bg = image.at(0, 0);
  std::size_t count = 0;
  for (std::uint32_t y = 0; y < image.height; ++y)
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const auto p = image.at(x, y);
      int diff = 0;
      for (int k = 0; k < 3; ++k) diff = std::max(diff, std::abs(int(p[k]) - int(bg[k])));
      if (diff <= 6) continue;
      ++count;
      c.min_x = std::min(c.min_x, int(x));
      c.max_x = std::max(c.max_x, int(x));
      c.min_y = std::min(c.min_y, int(y));
      c.max_y = std::max(c.max_y, int(y));
      const int lum = (2 * p[0] + 5 * p[1] + p[2]) / 8;
      c.darkest = std::min(c.darkest, lum);
      c.brightest = std::max(c.brightest, lum);
    }
  c.fraction = double(count) / (double(image.width) * image.height);
  return c;
}

std::vector<std::string> shared_model_files() {
  std::vector<std::string> out;
  for (const auto& f : testsupport::model_files())
    out.push_back(std::filesystem::relative(f, testsupport::models_dir()).string());
  return out;
}

}  // namespace

// Every shared model renders headless, framed (wholly inside the image and
// filling a good part of it) and lit (faces of different brightness), with
// Vulkan validation on and silent.
TEST(CliRender, EverySharedModelRendersFramedAndLit) {
  REQUIRE_MODELS();
  const auto files = shared_model_files();
  ASSERT_GE(files.size(), 20u);
  const auto dir = testsupport::scratch_dir("cli_render_models");
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    std::string png_name = file;
    std::replace(png_name.begin(), png_name.end(), '/', '_');
    const auto png = dir / (png_name + ".png");
    const auto r = run("render " + quote(testsupport::model_path(file)) + " --out " + quote(png) +
                           " --size 240x180 --no-grid",
                       dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
    const auto image = engine::read_image(png);
    ASSERT_EQ(image.width, 240u);
    ASSERT_EQ(image.height, 180u);
    const Coverage c = coverage(image);
    EXPECT_GT(c.fraction, 0.04) << "the model is too small or missing";
    EXPECT_GT(c.min_x, 0);
    EXPECT_GT(c.min_y, 0);
    EXPECT_LT(c.max_x, 239);
    EXPECT_LT(c.max_y, 179) << "the model is cut off by the image border";
    EXPECT_GT(std::max(c.max_x - c.min_x, c.max_y - c.min_y), 90) << "the model does not fill the view";
    EXPECT_GT(c.brightest - c.darkest, 25) << "no shading: faces all look alike";
  }
}

TEST(CliRender, ViewsShowDifferentSides) {
  REQUIRE_MODELS();
  const auto dir = testsupport::scratch_dir("cli_render_views");
  const auto model = quote(testsupport::model_path("quaternius-pantheon/Pantheon.fbx"));
  std::vector<engine::RgbaImage> images;
  for (const char* view : {"front", "top", "left"}) {
    const auto png = dir / (std::string(view) + ".png");
    const auto r = run("render " + model + " --out " + quote(png) + " --size 160x120 --view " + view, dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    images.push_back(engine::read_image(png));
  }
  auto differing = [](const engine::RgbaImage& a, const engine::RgbaImage& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4) n += std::abs(int(a.pixels[i]) - int(b.pixels[i])) > 20;
    return double(n) / (a.width * a.height);
  };
  EXPECT_GT(differing(images[0], images[1]), 0.05);
  EXPECT_GT(differing(images[0], images[2]), 0.05);
}

TEST(CliRender, BadModelFilesFailCleanly) {
  const auto dir = testsupport::scratch_dir("cli_render_bad");
  std::ofstream(dir / "empty.obj").close();
  std::ofstream(dir / "garbage.glb") << "glTF this is not really a binary gltf";
  for (const char* name : {"empty.obj", "garbage.glb", "missing.fbx"}) {
    const auto r = run("render " + quote(dir / name) + " --out " + quote(dir / "x.png"), dir);
    EXPECT_EQ(r.exit_code, 1) << name;
    EXPECT_NE(r.err.find(name), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.png"));
  }
}

// Thumbnails are drawn as the view draws parts: with the model's texture,
// from a file or embedded in the model.
static void expect_textured_thumbnails(const std::string& test, bool embedded) {
  const auto dir = testsupport::scratch_dir(test);
  const auto box = embedded ? clitest::write_embedded_texture_box(dir, 40, 200, 60)
                            : clitest::write_textured_box(dir, 40, 200, 60);
  const auto r = clitest::run("library add " + clitest::quote(box) + " --cut 0,0.5,0,0,1,0", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
  app::ComponentLibrary library(dir / "library.sqlite");
  std::size_t checked = 0;
  for (const auto& c : library.list()) {
    if (c.model_name != "box") continue;
    const engine::RgbaImage image = engine::decode_image(library.thumbnail(c.id));
    std::size_t green = 0;  // clearly the texture's hue, whatever the shading
    for (std::uint32_t y = 0; y < image.height; ++y)
      for (std::uint32_t x = 0; x < image.width; ++x) {
        const auto p = image.at(x, y);
        green += p[1] > 60 && p[1] > 3 * p[0] && p[1] > 2 * p[2];
      }
    EXPECT_GT(green, image.width * image.height / 20) << c.name << ": thumbnail not textured";
    ++checked;
  }
  EXPECT_EQ(checked, 2u);
}

TEST(CliRender, LibraryThumbnailsShowTheModelsTexture) { expect_textured_thumbnails("cli_thumbnail_texture", false); }
TEST(CliRender, LibraryThumbnailsShowTheModelsEmbeddedTexture) {
  expect_textured_thumbnails("cli_thumbnail_embedded_texture", true);
}
