// The composer's drag-and-snap tool (paper section 3.3, Figure 8): a part
// moved by the mouse (on a horizontal plane, or with Shift a vertical one
// facing the camera) or by script offsets, shown at its tentative pose with
// its slaves carried along, snapping onto its master when their faces come
// close; released, the move is ONE undo step. Also Snap to master.
#pragma once

#include <optional>
#include <vector>

#include "gui_tool_context.hpp"
#include "tools/snap_faces.hpp"

namespace app {

class DragTool {
 public:
  explicit DragTool(ToolContext& tools) : tools_(tools) {}

  /// Starts moving instance `id` (no edit yet).
  void begin(InstanceId id);
  /// As begin, by the mouse: the part follows the cursor on a plane through
  /// `grab_point` (world), horizontal, or vertical facing the camera.
  void begin_by_mouse(InstanceId id, const tools::Vec3& grab_point, bool vertical);
  /// Tentative translation offset from where the drag began; snaps onto the master when close.
  void drag_to(const tools::Vec3& offset);
  /// A mouse drag follows the cursor. Returns false when no mouse drag is going.
  bool mouse_moved(glm::vec2 cursor);
  /// Commits the drag (snapped pose when it snapped) as one move_with_slaves.
  void end();
  /// Drops the drag without an edit.
  void cancel() { drag_.reset(); }
  [[nodiscard]] bool dragging() const { return drag_.has_value(); }
  [[nodiscard]] bool snapped() const { return drag_ && drag_->snap.has_value(); }
  /// Where the instance is drawn now: during a drag, the dragged one at its
  /// tentative (or snapped) pose and its slaves carried along with it.
  [[nodiscard]] tools::Transform shown_pose(const Instance& inst) const;
  /// The attachable faces' outlines while the drag would snap (into the scene's lines).
  void add_outlines(std::vector<engine::LineVertex>& lines) const;

  /// Snaps `id` onto its master (snap_instances), one move_with_slaves.
  /// \throw CompositionError when it has no master.
  void snap_to_master(InstanceId id);
  tools::SnapOptions& options() { return options_; }
  /// The inspector's snapping options.
  void build_options();

 private:
  struct Drag {
    InstanceId id;
    tools::Transform start;
    tools::Transform tentative;
    std::optional<tools::DragSnap> snap;
    // mouse dragging: plane through the grab point
    bool by_mouse = false;
    bool vertical = false;
    tools::Vec3 grab_point{0.0};
    tools::Vec3 plane_normal{0.0, 1.0, 0.0};
    std::vector<InstanceId> followers;  // its slaves, all the way down: they move with it
  };

  ToolContext& tools_;
  std::optional<Drag> drag_;
  tools::SnapOptions options_;
};

}  // namespace app
