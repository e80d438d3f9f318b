// The composer's palette (paper section 3.3, Figure 6): the library's
// components by label, a page at a time, with thumbnails, a find box, and
// below them the previewed component in its source model.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gui_thumbnail.hpp"
#include "gui_tool_context.hpp"
#include "thumbnail_maker.hpp"

namespace app {

class PalettePanel {
 public:
  static constexpr float kWidth = 270.0f;

  explicit PalettePanel(ToolContext& tools) : tools_(tools) { library_changed(); }

  /// Reads the library's components again (after some were added to it);
  /// the source preview shows the first of `model_id`'s when given.
  void library_changed(std::optional<std::int64_t> model_id = std::nullopt);
  /// What the find box holds (palette_filter.hpp); the pages show only matches.
  void set_filter(const std::string& text);
  /// Shows below the palette where the component sits in its source model.
  void preview_source(std::int64_t component_id) { previewed_ = component_id; }
  /// Draws the panel down the window's left side; returns the component
  /// whose Add button was pressed (the composer adds it once the panel is drawn).
  [[nodiscard]] std::optional<std::int64_t> build();

 private:
  struct SourcePreview {
    std::string model_name;
    std::optional<ThumbnailCells> cells;  // none when it could not be drawn
  };
  void build_page(const std::string& label, std::optional<std::int64_t>& add);
  const ThumbnailCells* thumbnail(const ComponentSummary& c);
  const SourcePreview* source_preview(std::int64_t component_id);

  ToolContext& tools_;
  std::map<std::string, std::vector<ComponentSummary>> palette_;
  std::map<std::string, int> page_;
  std::array<char, 64> filter_{};  // the find box, as ImGui edits it
  std::map<std::int64_t, std::optional<ThumbnailCells>> thumbnails_;  // decoded on first show
  std::optional<std::int64_t> previewed_;  // the component whose source model the palette shows
  std::map<std::int64_t, std::optional<SourcePreview>> source_previews_;  // made on first show; none: not in the library
  std::unique_ptr<ThumbnailMaker> preview_maker_;
};

}  // namespace app
