// Texture mode's paints outside the window: a painted part renders with its
// paint's pattern, and an export carries the paint's image and coordinates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>

#include "cli_runner.hpp"
#include "content/paint_textures.hpp"
#include "engine/png.hpp"
#include "test_support.hpp"
#include "tools/mesh_io.hpp"

using clitest::quote;
using clitest::run;

namespace {

// A 4 x 3 x 4 box (metres, as most models), faces outward, one grey material.
std::filesystem::path write_box(const std::filesystem::path& dir) {
  const auto path = dir / "block.obj";
  std::ofstream obj(path);
  obj << "v 0 0 0\nv 4 0 0\nv 4 3 0\nv 0 3 0\nv 0 0 4\nv 4 0 4\nv 4 3 4\nv 0 3 4\n"
      << "f 1 4 3 2\nf 5 6 7 8\nf 1 5 8 4\nf 2 3 7 6\nf 4 8 7 3\nf 1 2 6 5\n";
  return path;
}

// The box painted with stone, as a composition saved in `dir`.
std::filesystem::path stone_painted_box(const std::filesystem::path& dir) {
  const auto doc = dir / "painted.archcollage";
  const auto r = run("compose add " + quote(write_box(dir)) + " paint 1 stone --out " + quote(doc), dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return doc;
}

int luminance(const std::array<std::uint8_t, 4>& p) { return (299 * p[0] + 587 * p[1] + 114 * p[2]) / 1000; }

struct WallPixels {
  std::size_t count = 0, dark = 0, light = 0;
  double spread = 0.0;  ///< standard deviation of luminance
};

// The pixels of the middle of the image, where the front wall is.
WallPixels middle_of(const engine::RgbaImage& image) {
  WallPixels w;
  double sum = 0.0, sum2 = 0.0;
  for (std::uint32_t y = image.height * 3 / 8; y < image.height * 5 / 8; ++y)
    for (std::uint32_t x = image.width * 3 / 8; x < image.width * 5 / 8; ++x) {
      const int l = luminance(image.at(x, y));
      ++w.count;
      w.dark += l < 55;
      w.light += l > 75;
      sum += l, sum2 += double(l) * l;
    }
  w.spread = std::sqrt(std::max(0.0, sum2 / w.count - (sum / w.count) * (sum / w.count)));
  return w;
}

TEST(CliPaint, APaintedPartShowsItsPaintsPattern) {
  const auto dir = testsupport::scratch_dir("cli_paint_render");
  const auto box = write_box(dir);
  for (const char* paint : {"", "glass"}) {
    const std::string name = *paint ? paint : "plain";
    const auto doc = dir / (name + ".archcollage");
    auto r = run("compose add " + quote(box) + (*paint ? std::string(" paint 1 ") + paint : std::string()) +
                     " --out " + quote(doc),
                 dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto png = dir / (name + ".png");
    r = run("render " + quote(doc) + " --out " + quote(png) + " --view front --size 320x320", dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
    const WallPixels wall = middle_of(engine::read_image(png));
    if (!*paint) {
      EXPECT_LT(wall.spread, 3.0) << "an unpainted wall seen square on is one flat colour";
    } else {
      // Panes and their dark mullions: a 4 m wall spans about three 1.5 m panes.
      EXPECT_GT(wall.spread, 12.0);
      EXPECT_GT(wall.dark, wall.count / 50) << "no mullions";
      EXPECT_GT(wall.light, wall.count / 3) << "no panes";
    }
  }
}

TEST(CliPaint, ExportsCarryThePaintsImageAndCoordinates) {
  const auto dir = testsupport::scratch_dir("cli_paint_export");
  const auto doc = stone_painted_box(dir);
  ASSERT_TRUE(std::filesystem::exists(doc));
  clitest::RunResult r;
  for (const char* ext : {".obj", ".glb"}) {
    SCOPED_TRACE(ext);
    const auto out = dir / (std::string("house") + ext);
    r = run("compose --from " + quote(doc) + " --out " + quote(out), dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // The image, beside the model.
    const auto image_path = dir / "house-textures" / "stone.png";
    ASSERT_TRUE(std::filesystem::exists(image_path));
    const engine::RgbaImage image = engine::read_image(image_path);
    EXPECT_EQ(image.pixels, content::make_paint_image("stone").rgba);
    // The model refers to it and has the coordinates the composer shows.
    const tools::ImportedModel model = tools::import_mesh(out);
    const tools::PolygonMesh& m = model.mesh;
    ASSERT_TRUE(m.has_uvs());
    bool refers = false;
    for (const tools::Material& mat : m.materials())
      if (const auto n = tools::embedded_texture_index(mat.texture_path))
        refers |= std::filesystem::equivalent(model.textures.at(*n).source_path, image_path);
    EXPECT_TRUE(refers) << "no material names house-textures/stone.png";
    // Stone repeats every 2.4 m: each 4 m wide wall spans 4 / 2.4 copies.
    double widest = 0.0;
    for (tools::PolygonMesh::Index f = 0; f < m.face_count(); ++f) {
      double lo = 1e300, hi = -1e300;
      for (std::size_t c = m.first_corner(f); c < m.first_corner(f) + m.valence(f); ++c) {
        const tools::Vec2 uv = m.corner_uvs()[c];
        ASSERT_TRUE(std::isfinite(uv.x) && std::isfinite(uv.y));
        lo = std::min(lo, uv.x), hi = std::max(hi, uv.x);
      }
      widest = std::max(widest, hi - lo);
    }
    EXPECT_NEAR(widest, 4.0 / 2.4, 1e-3);
  }
  // STL keeps no materials, so no images are written for it.
  r = run("compose --from " + quote(doc) + " --out " + quote(dir / "solid.stl"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "solid.stl"));
  EXPECT_FALSE(std::filesystem::exists(dir / "solid-textures"));
}

// A paint this version does not have (a newer file, or one edited by hand):
// the part is drawn in its own colours and the note names the paint.
TEST(CliPaint, AnUnknownPaintIsNamedAndThePartDrawnInItsColours) {
  const auto dir = testsupport::scratch_dir("cli_paint_unknown");
  const auto doc = stone_painted_box(dir);
  ASSERT_TRUE(std::filesystem::exists(doc));
  std::string text;
  {
    std::ifstream in(doc);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto at = text.find("\"texture\": \"stone\"");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 18, "\"texture\": \"ultramarine\"");
  std::ofstream(doc, std::ios::trunc) << text;
  const auto r = run("render " + quote(doc) + " --out " + quote(dir / "unknown.png") + " --size 160x120", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("paint 'ultramarine'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("instance 1"), std::string::npos) << r.err;
}

}  // namespace
