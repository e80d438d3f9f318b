// The composer's paint tool (texture mode, paper section 3.3): parts drawn
// in a tiling paint (cement for those without one), a click paints the part
// under the cursor with the chosen paint, or gives it back its source colours.
#pragma once

#include <map>
#include <string>

#include "gui_thumbnail.hpp"
#include "gui_tool_context.hpp"

namespace app {

class PaintTool {
 public:
  explicit PaintTool(ToolContext& tools) : tools_(tools) {}

  /// Texture mode on or off (the parts without a paint are drawn in cement while on).
  void set_texture_mode(bool on) { texture_mode_ = on; }
  [[nodiscard]] bool texture_mode() const { return texture_mode_; }
  /// The paint an instance is drawn in now: its own, cement in texture mode when it has none, else none.
  [[nodiscard]] const Paint* shown_paint(const Instance& inst) const;
  /// Paints `id` with `paint_name` ("" for its source colours), one undo step.
  /// \throw CompositionError when there is no such paint.
  void paint(InstanceId id, const std::string& paint_name);
  /// A click on a part in texture mode: paints it with the chosen paint.
  void clicked(InstanceId id) { paint(id, current_); }
  /// The inspector's choice of paint, each with a swatch.
  void build_choices();

 private:
  const ThumbnailCells& swatch(const Paint& paint);

  ToolContext& tools_;
  bool texture_mode_ = false;
  std::string current_ = "cement";
  std::map<std::string, ThumbnailCells> swatches_;  // the samples of each paint
};

}  // namespace app
