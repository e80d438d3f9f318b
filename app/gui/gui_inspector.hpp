// The composer's inspector (the "Composition" panel down the window's right
// side): the mode (normal, or texture with the paint tool's choices), the
// tool (move or deform face) and its controls, the instances with their
// master links, the selected part's buttons, and the status line.
#pragma once

#include <optional>
#include <string>

#include "gui_deform_tool.hpp"
#include "gui_drag_tool.hpp"
#include "gui_paint_tool.hpp"
#include "gui_tool_context.hpp"

namespace app {

/// Which tool the left mouse button uses in normal mode.
enum class ComposerTool { move, deform };

class Inspector {
 public:
  static constexpr float kWidth = 280.0f;

  /// An edit of the selected part asked for by its buttons.
  struct Edit {
    enum class What { make_master, swap_with_master, snap_to_master, remove, turn, scale };
    What what;
    InstanceId id = 0;
    double amount = 0.0;  ///< degrees to turn or factor to scale by
  };

  Inspector(ToolContext& tools, PaintTool& paint, DragTool& drag, DeformTool& deform)
      : tools_(tools), paint_(paint), drag_(drag), deform_(deform) {}

  /// Draws the panel. Choices of mode, tool and selection take effect at
  /// once; an edit is returned for the composer to apply once every panel is drawn.
  [[nodiscard]] std::optional<Edit> build(ComposerTool& tool, std::optional<InstanceId>& selected,
                                          const std::string& status, bool status_error);

 private:
  void build_mode_and_tool(ComposerTool& tool);
  void build_instances(std::optional<InstanceId>& selected);
  [[nodiscard]] std::optional<Edit> build_selected(InstanceId id);

  ToolContext& tools_;
  PaintTool& paint_;
  DragTool& drag_;
  DeformTool& deform_;
};

}  // namespace app
