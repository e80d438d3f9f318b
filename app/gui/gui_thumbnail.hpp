// Palette thumbnails as runs of coloured cells.
//
// Dear ImGui 1.86's Vulkan backend binds only its font texture (user
// textures came with 1.87), so a thumbnail cannot be an ImGui image. It is
// drawn instead as filled rectangles: the image is box-filtered down to the
// size shown and each row is cut into runs of nearly equal colour, so the
// flat background and faces of a rendered component cost a few rectangles a
// row rather than one per pixel.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "engine/png.hpp"

namespace app {

struct ThumbnailCells {
  struct Run {
    std::uint16_t x0 = 0, x1 = 0;  ///< cells [x0, x1) of row y
    std::uint16_t y = 0;
    std::uint32_t rgba = 0;  ///< R in the low byte (ImGui's IM_COL32 order)
  };
  int width = 0, height = 0;  ///< in cells
  std::vector<Run> runs;
};

/// Box-filters `image` down to width x height cells (each cell the mean of the
/// pixels it covers) and merges neighbouring cells of a row whose channels
/// differ from the run's first cell by at most `tolerance`.
/// \throw std::invalid_argument for an empty image or a size < 1 or larger than the image.
[[nodiscard]] ThumbnailCells make_thumbnail_cells(const engine::RgbaImage& image, int width, int height,
                                                  int tolerance = 6);

/// Draws the cells at ImGui's cursor, one screen pixel per cell, and moves the cursor past them.
void draw_thumbnail(const ThumbnailCells& cells);

}  // namespace app
