// What the composer's viewport shows, made anew each frame from the document
// and the tools: each part at its shown pose (a dragged one where the drag
// has it, a deformed one as it is being shaped) in its paint or its own
// colours, the master and the selected part outlined, the centroid lines
// between masters and slaves, the faces a drag would snap, the control net
// of a face being deformed and the collage's target. Also framing the view
// and picking the part under the cursor.
#pragma once

#include <optional>
#include <utility>

#include "gui_collage.hpp"
#include "gui_deform_tool.hpp"
#include "gui_drag_tool.hpp"
#include "gui_paint_tool.hpp"
#include "gui_tool_context.hpp"

namespace app {

class ComposerScene {
 public:
  ComposerScene(ToolContext& tools, const PaintTool& paint, const DragTool& drag, const DeformTool& deform,
                const CollageTool& collage);

  /// Rebuilds the scene (the GPU meshes that changed too); frames it the
  /// first time after frame_later() that it shows anything.
  void update(std::optional<InstanceId> selected);
  /// Frames the whole composition at the next update (after a new document or added parts).
  void frame_later() { framed_once_ = false; }
  /// Frames the whole composition, or one instance, in the viewport between the panels.
  void frame_all();
  void frame_instance(InstanceId id);
  /// The part under the cursor and where it was hit (in its own frame).
  [[nodiscard]] std::optional<std::pair<InstanceId, tools::RayHit>> pick(glm::vec2 cursor);
  [[nodiscard]] engine::Scene& scene() { return scene_; }

 private:
  void add_instances(std::optional<InstanceId> selected, tools::Aabb& all);
  void add_centroid_lines();
  void frame(const engine::Bounds& bounds);

  ToolContext& tools_;
  const PaintTool& paint_;
  const DragTool& drag_;
  const DeformTool& deform_;
  const CollageTool& collage_;
  engine::Scene scene_;
  bool framed_once_ = false;
};

}  // namespace app
