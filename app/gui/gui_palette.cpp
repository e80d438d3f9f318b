#include "gui_palette.hpp"

#include <imgui.h>

#include <algorithm>

#include "gui_imgui_scope.hpp"
#include "palette_filter.hpp"

namespace app {

namespace {
constexpr int kThumbnailWidth = 80, kThumbnailHeight = 60;
constexpr int kPreviewWidth = 240, kPreviewHeight = 180;  // the source model below the palette
}  // namespace

void PalettePanel::library_changed(std::optional<std::int64_t> model_id) {
  for (const std::string& label : component_labels()) palette_[label] = tools_.library.list(label);
  if (!model_id) return;
  for (const ComponentSummary& c : tools_.library.list())
    if (c.model_id == *model_id) {
      previewed_ = c.id;
      break;
    }
}

void PalettePanel::set_filter(const std::string& text) {
  filter_.fill('\0');
  std::copy_n(text.begin(), std::min(text.size(), filter_.size() - 1), filter_.begin());
}

const ThumbnailCells* PalettePanel::thumbnail(const ComponentSummary& c) {
  auto [it, inserted] = thumbnails_.try_emplace(c.id);
  if (inserted && c.has_thumbnail) {
    try {
      it->second = make_thumbnail_cells(engine::decode_image(tools_.library.thumbnail(c.id)), kThumbnailWidth,
                                        kThumbnailHeight);
    } catch (const std::exception& e) {
      tools_.report("thumbnail of " + c.name + ": " + e.what(), true);  // shown without one
    }
  }
  return it->second ? &*it->second : nullptr;
}

// The source model's components drawn together, each in place, this one in
// the highlight colour and the rest in a pale grey.
const PalettePanel::SourcePreview* PalettePanel::source_preview(std::int64_t component_id) {
  auto [it, inserted] = source_previews_.try_emplace(component_id);
  if (inserted) {
    std::optional<ComponentSummary> shown;
    try {
      shown = tools_.library.summary(component_id);
    } catch (const std::out_of_range&) {
      return nullptr;  // not in this library
    }
    SourcePreview& preview = it->second.emplace();
    preview.model_name = shown->model_name;
    try {
      tools::PolygonMesh model;
      for (const ComponentSummary& c : tools_.library.list()) {
        if (c.model_id != shown->model_id) continue;
        tools::PolygonMesh part = tools_.library.mesh(c.id);
        tools::Material m;
        m.name = c.id == component_id ? "previewed" : "rest of the model";
        m.base_color = c.id == component_id ? glm::vec4(0.95f, 0.55f, 0.15f, 1.0f) : glm::vec4(0.82f, 0.82f, 0.85f, 1.0f);
        part.materials() = {m};
        for (tools::PolygonMesh::Index f = 0; f < part.face_count(); ++f) part.set_face_material(f, 0);
        model.append(part);
      }
      if (!preview_maker_) preview_maker_ = std::make_unique<ThumbnailMaker>(tools_.gpu, kPreviewWidth, kPreviewHeight);
      preview.cells =
          make_thumbnail_cells(engine::decode_image((*preview_maker_)(model)), kPreviewWidth, kPreviewHeight);
    } catch (const std::exception& e) {
      tools_.report("source model of component " + std::to_string(component_id) + ": " + e.what(), true);
    }
  }
  return it->second ? &*it->second : nullptr;
}

std::optional<std::int64_t> PalettePanel::build() {
  const float top = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos({0.0f, top}, ImGuiCond_Always);
  ImGui::SetNextWindowSize({kWidth, ImGui::GetIO().DisplaySize.y - top}, ImGuiCond_Always);
  const auto window = gui_scope::window("Palette", nullptr,
                                        ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  std::optional<std::int64_t> add;
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::InputTextWithHint("##find", "find by name or model", filter_.data(), filter_.size());
  if (const auto tabs = gui_scope::tab_bar("labels")) {
    for (const std::string& label : component_labels())
      if (const auto tab = gui_scope::tab_item(label.c_str())) build_page(label, add);
  }
  if (const SourcePreview* preview = previewed_ ? source_preview(*previewed_) : nullptr) {
    ImGui::Separator();
    ImGui::TextWrapped("In its source model, %s:", preview->model_name.c_str());
    if (preview->cells) draw_thumbnail(*preview->cells);
  }
  return add;
}

void PalettePanel::build_page(const std::string& label, std::optional<std::int64_t>& add) {
  std::vector<const ComponentSummary*> list;
  for (const ComponentSummary& c : palette_[label])
    if (palette_matches(c, filter_.data())) list.push_back(&c);
  int& page = page_[label];
  // As many rows as the window holds above the pager and the source
  // preview (at least three), so a tall window shows more per page.
  const ImGuiStyle& style = ImGui::GetStyle();
  const float row = float(kThumbnailHeight) + 2.0f * style.ItemSpacing.y + 1.0f;
  const float below =
      ImGui::GetFrameHeightWithSpacing() + float(kPreviewHeight) + 2.0f * ImGui::GetTextLineHeightWithSpacing();
  const int per_page = std::max(3, int((ImGui::GetContentRegionAvail().y - below) / row));
  const int pages = std::max(1, int((list.size() + per_page - 1) / per_page));
  page = std::clamp(page, 0, pages - 1);
  for (int k = page * per_page; k < std::min<int>(int(list.size()), (page + 1) * per_page); ++k) {
    const ComponentSummary& c = *list[std::size_t(k)];
    const auto id = gui_scope::id(int(c.id));
    if (const ThumbnailCells* cells = thumbnail(c)) {
      draw_thumbnail(*cells);
      ImGui::SameLine();
    }
    {
      const auto group = gui_scope::group();
      ImGui::TextWrapped("%s", c.name.c_str());
      // Its size in metres is what picking a part goes by (the row has
      // room for one line); the face count is in the tooltip. A part of
      // a library from before units were kept shows its face count.
      if (c.size && c.size_in_metres)
        ImGui::TextDisabled("%s", size_text(c).c_str());
      else
        ImGui::TextDisabled("%lld faces", static_cast<long long>(c.faces));
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%lld faces, %s, from %s", static_cast<long long>(c.faces),
                          c.size ? size_text(c).c_str() : "size unknown", c.model_name.c_str());
      if (ImGui::Button("Add")) {
        add = c.id;
        preview_source(c.id);
      }
    }
    if (ImGui::IsItemHovered()) preview_source(c.id);
    ImGui::Separator();
  }
  if (list.empty())
    ImGui::TextWrapped(filter_[0] ? "No %s components match." : "No %s components in the library.", label.c_str());
  if (ImGui::ArrowButton("prev", ImGuiDir_Left)) page = std::max(0, page - 1);
  ImGui::SameLine();
  ImGui::Text("page %d / %d", page + 1, pages);
  ImGui::SameLine();
  if (ImGui::ArrowButton("next", ImGuiDir_Right)) page = std::min(pages - 1, page + 1);
}

}  // namespace app
