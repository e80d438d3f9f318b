// The composer's menu bar (File, Edit, View, and the document's name on the
// right): drawn from what it shows, it returns the item chosen, which the
// composer carries out once the bar is drawn.
#pragma once

#include <optional>
#include <string>

#include "engine/render_style.hpp"

namespace app {

struct MenuShows {
  std::string document_name;  ///< "untitled" when it has no file
  bool modified = false;
  std::optional<std::string> undo_name, redo_name;  ///< none: nothing to undo (redo)
  engine::RenderStyle style = engine::RenderStyle::standard;
};

struct MenuChoice {
  enum class What { none, new_document, open, save, save_as, export_model, segment, collage, quit, undo, redo,
                    frame_all, style };
  What what = What::none;
  engine::RenderStyle style = engine::RenderStyle::standard;  ///< for What::style
};

/// Draws the main menu bar. \return the item chosen this frame (What::none if none).
[[nodiscard]] MenuChoice build_main_menu(const MenuShows& shows);

}  // namespace app
