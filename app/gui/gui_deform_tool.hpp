// The composer's deform tool (paper section 3.4, Figure 11): a face of a
// part shaped by a bicubic Bezier patch whose four central control points
// move along the face normal (together, or those picked); the part is shown
// deformed while it is shaped, and each release commits the deformation as
// one undo step (replacing the one this session appended).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "gui_tool_context.hpp"
#include "tools/bezier_patch.hpp"

namespace app {

class DeformTool {
 public:
  explicit DeformTool(ToolContext& tools) : tools_(tools) {}
  DeformTool(const DeformTool&) = delete;
  DeformTool& operator=(const DeformTool&) = delete;

  /// Starts shaping a deformation of `face` of the instance's current local mesh.
  /// \throw CompositionError when the part's deformations do not apply or it has no such face.
  void begin(InstanceId id, tools::PolygonMesh::Index face);
  /// Sets the offset (along the face normal, component units) of the picked central control points.
  /// \throw CompositionError when no face is being deformed.
  void deform_to(double height);
  /// Commits the current offsets (appending the deformation, or replacing the one this session appended).
  void commit();
  /// Stops shaping (what was committed stays).
  void end();
  void set_resolution(int n);
  [[nodiscard]] bool active() const { return deform_.has_value(); }
  [[nodiscard]] std::optional<InstanceId> instance() const {
    return deform_ ? std::optional(deform_->id) : std::nullopt;
  }

  /// The part being shaped as it is drawn now, or null (draw its own meshes).
  [[nodiscard]] const engine::GpuMesh* preview(InstanceId id) const;
  [[nodiscard]] const engine::Texture* preview_texture() const { return deform_ ? deform_->preview_texture : nullptr; }
  /// The control net of the patch, its central points coloured (picked: red).
  void add_control_net(engine::Scene& scene) const;
  /// A left press: a central control point near the cursor takes it (Ctrl:
  /// adds it to or removes it from the picked ones). Returns true when one did.
  bool mouse_pressed(glm::vec2 cursor, bool ctrl);
  /// While a control point is dragged, moves it with the cursor. Returns true when one is.
  bool mouse_moved(glm::vec2 cursor);
  /// Ends dragging a control point, committing the shape.
  void mouse_released();
  /// The inspector's controls for the face being shaped.
  void build_controls();

 private:
  struct Deform {
    InstanceId id;
    tools::PolygonMesh base;  // the instance's local mesh before this deformation
    tools::BezierDeformation deformation;
    std::unique_ptr<tools::PreparedBezierDeformation> prepared;
    tools::Vec3 normal{0.0};  // seed face normal, local frame
    double scale = 1.0;       // component units per pixel of vertical mouse motion
    std::array<bool, 4> picked{true, true, true, true};  // central points moved together
    double height = 0.0;
    std::optional<std::size_t> committed_index;  // where this session's deformation sits
    std::unique_ptr<engine::GpuMesh> preview;
    const engine::Texture* preview_texture = nullptr;  // the part's paint, if it is shown painted
    bool dragging = false;
    float drag_start_y = 0.0f;
    double drag_start_height = 0.0;
  };
  void update_preview();
  [[nodiscard]] glm::vec3 control_point(int i, int j) const;

  ToolContext& tools_;
  std::optional<Deform> deform_;
};

}  // namespace app
