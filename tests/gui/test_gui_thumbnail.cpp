// Palette thumbnails drawn as runs of cells (gui_thumbnail.hpp): no window needed.
#include <gtest/gtest.h>

#include <stdexcept>

#include "gui_thumbnail.hpp"

namespace {

engine::RgbaImage image(std::uint32_t w, std::uint32_t h, auto colour_at) {
  engine::RgbaImage im{w, h, std::vector<std::uint8_t>(std::size_t(w) * h * 4)};
  for (std::uint32_t y = 0; y < h; ++y)
    for (std::uint32_t x = 0; x < w; ++x) {
      const std::array<std::uint8_t, 4> c = colour_at(x, y);
      std::copy(c.begin(), c.end(), im.pixels.begin() + std::ptrdiff_t((std::size_t(y) * w + x) * 4));
    }
  return im;
}

std::array<int, 4> channels(std::uint32_t rgba) {
  return {int(rgba & 0xff), int(rgba >> 8 & 0xff), int(rgba >> 16 & 0xff), int(rgba >> 24)};
}

}  // namespace

// A flat background and one flat face make two runs a row: the cost of
// drawing a thumbnail follows its content, not its pixel count.
TEST(GuiThumbnail, FlatRegionsBecomeOneRunEach) {
  const auto im = image(40, 20, [](std::uint32_t x, std::uint32_t) {
    return x < 24 ? std::array<std::uint8_t, 4>{200, 40, 30, 255} : std::array<std::uint8_t, 4>{20, 60, 220, 255};
  });
  const auto cells = app::make_thumbnail_cells(im, 20, 10);
  EXPECT_EQ(cells.width, 20);
  EXPECT_EQ(cells.height, 10);
  ASSERT_EQ(cells.runs.size(), 20u);
  for (std::size_t k = 0; k < cells.runs.size(); k += 2) {
    const auto& left = cells.runs[k];
    const auto& right = cells.runs[k + 1];
    EXPECT_EQ(left.y, right.y);
    EXPECT_EQ(left.x0, 0);
    EXPECT_EQ(left.x1, 12);  // 24 of 40 pixels
    EXPECT_EQ(right.x0, 12);
    EXPECT_EQ(right.x1, 20);
    EXPECT_EQ(channels(left.rgba), (std::array<int, 4>{200, 40, 30, 255}));
    EXPECT_EQ(channels(right.rgba), (std::array<int, 4>{20, 60, 220, 255}));
  }
}

// Each cell is the mean of the pixels it covers; a gradient steeper than the
// tolerance keeps every cell apart.
TEST(GuiThumbnail, CellsAverageThePixelsTheyCover) {
  const auto im = image(8, 2, [](std::uint32_t x, std::uint32_t y) {
    const auto v = std::uint8_t(x * 30 + y * 10);
    return std::array<std::uint8_t, 4>{v, v, v, 255};
  });
  const auto cells = app::make_thumbnail_cells(im, 4, 1, 0);
  ASSERT_EQ(cells.runs.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    // pixels x = 2k, 2k+1 on rows 0 and 1: (60k + (60k + 30) + (60k + 10) + (60k + 40)) / 4
    EXPECT_EQ(channels(cells.runs[std::size_t(k)].rgba)[0], 60 * k + 20);
    EXPECT_EQ(cells.runs[std::size_t(k)].x1 - cells.runs[std::size_t(k)].x0, 1);
  }
}

TEST(GuiThumbnail, RejectsEmptyImagesAndImpossibleSizes) {
  const auto im = image(4, 4, [](std::uint32_t, std::uint32_t) { return std::array<std::uint8_t, 4>{1, 2, 3, 4}; });
  EXPECT_THROW((void)app::make_thumbnail_cells(engine::RgbaImage{}, 1, 1), std::invalid_argument);
  EXPECT_THROW((void)app::make_thumbnail_cells(im, 0, 2), std::invalid_argument);
  EXPECT_THROW((void)app::make_thumbnail_cells(im, 5, 2), std::invalid_argument);
  engine::RgbaImage truncated = im;
  truncated.pixels.resize(10);
  EXPECT_THROW((void)app::make_thumbnail_cells(truncated, 2, 2), std::invalid_argument);
}

// A run that starts at an object's lighter anti-aliased edge and goes on
// across the background shows the background, not a streak of the edge's
// shade (what the palette showed beside every component before).
TEST(GuiThumbnail, ARunStartingAtALighterEdgeShowsTheBackground) {
  const auto im = image(40, 4, [](std::uint32_t x, std::uint32_t) {
    return x == 0 ? std::array<std::uint8_t, 4>{165, 168, 176, 255} : std::array<std::uint8_t, 4>{160, 163, 171, 255};
  });
  const auto cells = app::make_thumbnail_cells(im, 40, 4);
  ASSERT_EQ(cells.runs.size(), 4u);  // the edge is within the tolerance: one run a row
  for (const auto& run : cells.runs) {
    EXPECT_EQ(run.x1 - run.x0, 40);
    EXPECT_EQ(channels(run.rgba), (std::array<int, 4>{160, 163, 171, 255}));
  }
}
