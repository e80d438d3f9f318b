#include "gui_paint_tool.hpp"

#include <imgui.h>

#include <algorithm>

#include "gui_imgui_scope.hpp"

namespace app {

const Paint* PaintTool::shown_paint(const Instance& inst) const {
  if (const Paint* own = find_paint(inst.texture)) return own;
  return texture_mode_ ? &paints().front() : nullptr;
}

void PaintTool::paint(InstanceId id, const std::string& paint_name) {
  if (!paint_name.empty() && !find_paint(paint_name)) throw CompositionError("no paint named '" + paint_name + "'");
  tools_.apply(set_texture(id, paint_name));
}

// A corner of the image at about a metre a copy, enough to tell brick from stone.
const ThumbnailCells& PaintTool::swatch(const Paint& paint) {
  auto [it, inserted] = swatches_.try_emplace(paint.name);
  if (inserted) {
    const content::PaintImage& image = paint_image(paint);
    const std::uint32_t side = std::min(image.width, image.height) / 2;
    engine::RgbaImage corner{side, side, std::vector<std::uint8_t>(std::size_t(side) * side * 4)};
    for (std::uint32_t y = 0; y < side; ++y)
      std::copy_n(&image.rgba[std::size_t(y) * image.width * 4], side * 4, &corner.pixels[std::size_t(y) * side * 4]);
    it->second = make_thumbnail_cells(corner, 20, 20, 2);
  }
  return it->second;
}

void PaintTool::build_choices() {
  ImGui::TextUnformatted("Paint (click an instance)");
  int column = 0;
  for (const Paint& p : paints()) {
    if (column++ % 2 == 1) ImGui::SameLine(ImGui::GetContentRegionAvail().x * 0.5f + 8.0f);
    const auto id = gui_scope::id(p.name.c_str());
    draw_thumbnail(swatch(p));
    ImGui::SameLine();
    if (ImGui::Selectable(p.name.c_str(), current_ == p.name, 0, ImVec2(90.0f, 0.0f))) current_ = p.name;
  }
  if (ImGui::Selectable("source colours", current_.empty())) current_.clear();
}

}  // namespace app
