#include "gui_thumbnail.hpp"

#include <imgui.h>

#include <cstdlib>
#include <stdexcept>

namespace app {

ThumbnailCells make_thumbnail_cells(const engine::RgbaImage& image, int width, int height, int tolerance) {
  if (image.width == 0 || image.height == 0 || image.pixels.size() != std::size_t(image.width) * image.height * 4)
    throw std::invalid_argument("thumbnail image is empty or truncated");
  if (width < 1 || height < 1 || std::uint32_t(width) > image.width || std::uint32_t(height) > image.height)
    throw std::invalid_argument("thumbnail size must be between 1x1 and the image's size");
  ThumbnailCells out;
  out.width = width;
  out.height = height;
  std::vector<std::array<int, 4>> row(static_cast<std::size_t>(width));
  for (int y = 0; y < height; ++y) {
    const std::uint32_t py0 = std::uint32_t(y) * image.height / std::uint32_t(height);
    const std::uint32_t py1 = std::max(py0 + 1, std::uint32_t(y + 1) * image.height / std::uint32_t(height));
    for (int x = 0; x < width; ++x) {
      const std::uint32_t px0 = std::uint32_t(x) * image.width / std::uint32_t(width);
      const std::uint32_t px1 = std::max(px0 + 1, std::uint32_t(x + 1) * image.width / std::uint32_t(width));
      std::array<int, 4> sum{};
      for (std::uint32_t py = py0; py < py1; ++py)
        for (std::uint32_t px = px0; px < px1; ++px) {
          const auto p = image.at(px, py);
          for (int c = 0; c < 4; ++c) sum[std::size_t(c)] += p[std::size_t(c)];
        }
      const int n = int((py1 - py0) * (px1 - px0));
      for (int c = 0; c < 4; ++c) row[std::size_t(x)][std::size_t(c)] = sum[std::size_t(c)] / n;
    }
    for (int x0 = 0; x0 < width;) {
      const auto& first = row[std::size_t(x0)];
      int x1 = x0 + 1;
      auto close = [&](const std::array<int, 4>& c) {
        for (int k = 0; k < 4; ++k)
          if (std::abs(c[std::size_t(k)] - first[std::size_t(k)]) > tolerance) return false;
        return true;
      };
      while (x1 < width && close(row[std::size_t(x1)])) ++x1;
      // The run shows its cells' mean, not its first cell: a run usually
      // starts at an object's anti-aliased edge and goes on across flat
      // background, which in the edge's shade reads as a streak.
      std::array<int, 4> sum{};
      for (int x = x0; x < x1; ++x)
        for (int k = 0; k < 4; ++k) sum[std::size_t(k)] += row[std::size_t(x)][std::size_t(k)];
      std::array<std::uint32_t, 4> mean{};
      for (int k = 0; k < 4; ++k) mean[std::size_t(k)] = std::uint32_t((sum[std::size_t(k)] + (x1 - x0) / 2) / (x1 - x0));
      const std::uint32_t rgba = mean[0] | mean[1] << 8 | mean[2] << 16 | mean[3] << 24;
      out.runs.push_back({std::uint16_t(x0), std::uint16_t(x1), std::uint16_t(y), rgba});
      x0 = x1;
    }
  }
  return out;
}

void draw_thumbnail(const ThumbnailCells& cells) {
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImDrawList* list = ImGui::GetWindowDrawList();
  for (const auto& r : cells.runs)
    list->AddRectFilled({origin.x + r.x0, origin.y + r.y}, {origin.x + r.x1, origin.y + r.y + 1.0f}, r.rgba);
  ImGui::Dummy({float(cells.width), float(cells.height)});
}

}  // namespace app
