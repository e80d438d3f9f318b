// `archcollage render --style`: the collage styles as a user runs them, validation on.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <map>

#include "cli_runner.hpp"
#include "engine/png.hpp"
#include "test_support.hpp"

using clitest::quote;
using clitest::run;

namespace {

double differing_fraction(const engine::RgbaImage& a, const engine::RgbaImage& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.pixels[i + c]) - int(b.pixels[i + c])));
    n += d > 12;
  }
  return double(n) / double(a.width * a.height);
}

engine::RgbaImage render_style(const std::filesystem::path& model, const std::string& style,
                               const std::filesystem::path& dir) {
  const auto png = dir / ((style.empty() ? "default" : style) + ".png");
  const auto r = run("render " + quote(model) + " --out " + quote(png) + " --size 240x160 --no-grid" +
                         (style.empty() ? "" : " --style " + style),
                     dir);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
  return engine::read_image(png);
}

}  // namespace

// A built-in clock tower section put back at its model origin, where it stands through the
// middle of the domed church's base: each instance is an element, so back-to-front draws the
// tower whole over the roof it pierces, depth-darkening only darkens, and no --style is
// standard.
TEST(CliRenderStyles, StylesDrawACompositionsInstancesDifferently) {
  const auto dir = testsupport::scratch_dir("cli_render_styles");
  const auto list = run("library list --json", dir);
  ASSERT_EQ(list.exit_code, 0) << list.err;
  std::map<std::string, int> ids;
  for (const auto& c : nlohmann::json::parse(list.out)) ids[c["name"].get<std::string>()] = c["id"].get<int>();
  ASSERT_TRUE(ids.count("Domed church bottom") && ids.count("Clock tower central 1")) << list.out;
  const auto doc = dir / "two.archcollage";
  const auto r = run("compose add lib:" + std::to_string(ids["Domed church bottom"]) + " add lib:" +
                         std::to_string(ids["Clock tower central 1"]) + " move 2 0,0,0 --out " + quote(doc),
                     dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const engine::RgbaImage standard = render_style(doc, "standard", dir);
  const engine::RgbaImage fallback = render_style(doc, "", dir);
  const engine::RgbaImage painted = render_style(doc, "back-to-front", dir);
  const engine::RgbaImage dark = render_style(doc, "depth-darkening", dir);
  EXPECT_EQ(fallback.pixels, standard.pixels) << "the default style is standard";
  EXPECT_GT(differing_fraction(standard, painted), 0.005);
  EXPECT_GT(differing_fraction(standard, dark), 0.005);
  std::size_t brighter = 0;
  for (std::size_t i = 0; i < dark.pixels.size(); ++i) brighter += (i % 4 != 3) && dark.pixels[i] > standard.pixels[i];
  EXPECT_EQ(brighter, 0u) << "depth-darkening only darkens";
}

// A model file is one element: back-to-front draws it as standard does.
TEST(CliRenderStyles, AModelFileIsOneElement) {
  const auto dir = testsupport::scratch_dir("cli_render_styles_model");
  const auto box = clitest::write_box_obj(dir / "box.obj", 3.0, 2.0, 1.0);
  EXPECT_EQ(render_style(box, "back-to-front", dir).pixels, render_style(box, "standard", dir).pixels);
}

TEST(CliRenderStyles, AnUnknownStyleFailsWithAMessage) {
  const auto dir = testsupport::scratch_dir("cli_render_styles_bad");
  const auto box = clitest::write_box_obj(dir / "box.obj", 1.0, 1.0, 1.0);
  const auto png = dir / "x.png";
  const auto r = run("render " + quote(box) + " --out " + quote(png) + " --style sideways", dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--style"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sideways"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("back-to-front"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(png));
  const auto help = run("render --help", dir);
  EXPECT_NE(help.out.find("--style"), std::string::npos) << help.out;
}
