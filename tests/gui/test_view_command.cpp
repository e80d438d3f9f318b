#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "cli_runner.hpp"
#include "engine/png.hpp"
#include "test_support.hpp"

using clitest::quote;
using clitest::run;

// `archcollage view` opens a real window (on the Xvfb display the test runner
// provides), draws frames and, with --screenshot, saves what the window shows.
TEST(ViewCommand, WindowShowsTheModel) {
  REQUIRE_DISPLAY();
  const auto dir = testsupport::scratch_dir("gui_view");
  const auto obj = dir / "tower.obj";
  {
    std::ofstream f(obj);
    for (int i = 0; i < 8; ++i) f << "v " << (i & 1) << " " << 4 * ((i >> 1) & 1) << " " << ((i >> 2) & 1) << "\n";
    f << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  }
  const auto png = dir / "window.png";
  const auto r = run("view " + quote(obj) + " --size 400x300 --screenshot " + quote(png) + " --frames 3", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("validation"), std::string::npos) << r.err;
  const auto image = engine::read_image(png);
  ASSERT_EQ(image.width, 400u);
  ASSERT_EQ(image.height, 300u);
  // The centre shows the tower, not the blue-grey background of the corners.
  const auto centre = image.at(image.width / 2, image.height / 2);
  const auto corner = image.at(2, 2);
  EXPECT_GT(std::abs(int(centre[0]) - int(corner[0])) + std::abs(int(centre[2]) - int(corner[2])), 20)
      << "centre pixel looks like background";
  // The window draws what the headless renderer draws for the same view.
  const auto offscreen = dir / "offscreen.png";
  ASSERT_EQ(run("render " + quote(obj) + " --size 400x300 --out " + quote(offscreen), dir).exit_code, 0);
  const auto reference = engine::read_image(offscreen);
  double difference = 0.0;
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    difference += std::abs(int(image.pixels[i]) - int(reference.pixels[i]));
  EXPECT_LT(difference / image.pixels.size(), 3.0) << "window and offscreen images differ";
}

TEST(ViewCommand, MissingModelFailsBeforeOpeningAWindow) {
  const auto dir = testsupport::scratch_dir("gui_view_missing");
  const auto r = run("view " + quote(dir / "nothing.obj"), dir);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("nothing.obj"), std::string::npos) << r.err;
}
