#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "content/paint_textures.hpp"

namespace {

using content::PaintImage;

double channel(const PaintImage& im, std::uint32_t x, std::uint32_t y, int k) {
  return im.rgba[(std::size_t(y) * im.width + x) * 4 + k] / 255.0;
}

// Mean absolute colour difference between column a and column b (or rows).
double column_step(const PaintImage& im, std::uint32_t a, std::uint32_t b) {
  double sum = 0.0;
  for (std::uint32_t y = 0; y < im.height; ++y)
    for (int k = 0; k < 3; ++k) sum += std::abs(channel(im, a, y, k) - channel(im, b, y, k));
  return sum / (3.0 * im.height);
}
double row_step(const PaintImage& im, std::uint32_t a, std::uint32_t b) {
  double sum = 0.0;
  for (std::uint32_t x = 0; x < im.width; ++x)
    for (int k = 0; k < 3; ++k) sum += std::abs(channel(im, x, a, k) - channel(im, x, b, k));
  return sum / (3.0 * im.width);
}

TEST(PaintTextures, EveryPaintIsAPatternOfItsOwnAverageColour) {
  const auto& paints = content::paint_textures();
  ASSERT_GE(paints.size(), 10u);
  EXPECT_EQ(paints.front().name, "cement");
  std::set<std::string> names;
  for (const auto& p : paints) {
    SCOPED_TRACE(p.name);
    EXPECT_TRUE(names.insert(p.name).second) << "duplicate name";
    EXPECT_GT(p.repeat_size, 0.0);
    const PaintImage im = content::make_paint_image(p.name);
    ASSERT_EQ(im.width, 256u);
    ASSERT_EQ(im.height, 256u);
    ASSERT_EQ(im.rgba.size(), 256u * 256u * 4u);
    double mean[3] = {0, 0, 0}, lum = 0.0, lum2 = 0.0;
    for (std::uint32_t y = 0; y < im.height; ++y)
      for (std::uint32_t x = 0; x < im.width; ++x) {
        EXPECT_EQ(im.rgba[(std::size_t(y) * im.width + x) * 4 + 3], 255);
        double l = 0.0;
        for (int k = 0; k < 3; ++k) mean[k] += channel(im, x, y, k), l += channel(im, x, y, k) / 3.0;
        lum += l, lum2 += l * l;
      }
    const double n = 256.0 * 256.0;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(mean[k] / n, p.colour[k], 0.01) << "channel " << k;
    // A texture, not a flat colour.
    EXPECT_GT(std::sqrt(lum2 / n - (lum / n) * (lum / n)), 0.015);
  }
}

TEST(PaintTextures, ImagesTileWithoutSeams) {
  // Across the wrap (last column to the first, last row to the first) the
  // image changes no more than somewhere between neighbouring columns (rows)
  // inside it: a joint may fall on the edge, as joints fall inside, but no
  // step appears that the pattern does not have.
  for (const auto& p : content::paint_textures()) {
    SCOPED_TRACE(p.name);
    const PaintImage im = content::make_paint_image(p.name);
    double inside_x = 0.0, inside_y = 0.0;
    for (std::uint32_t i = 0; i + 1 < 256; ++i)
      inside_x = std::max(inside_x, column_step(im, i, i + 1)), inside_y = std::max(inside_y, row_step(im, i, i + 1));
    EXPECT_LE(column_step(im, 255, 0), 1.05 * inside_x + 0.005);
    EXPECT_LE(row_step(im, 255, 0), 1.05 * inside_y + 0.005);
  }
}

TEST(PaintTextures, TheSamePixelsEveryTime) {
  EXPECT_EQ(content::make_paint_image("brick").rgba, content::make_paint_image("brick").rgba);
  EXPECT_NE(content::make_paint_image("brick").rgba, content::make_paint_image("stone").rgba);
}

TEST(PaintTextures, UnknownNamesAreRefused) {
  EXPECT_EQ(content::find_paint_texture("chocolate"), nullptr);
  ASSERT_NE(content::find_paint_texture("glass"), nullptr);
  EXPECT_EQ(content::find_paint_texture("glass")->name, "glass");
  EXPECT_THROW((void)content::make_paint_image("chocolate"), std::invalid_argument);
}

}  // namespace
