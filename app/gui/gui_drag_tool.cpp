#include "gui_drag_tool.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "composition_geometry.hpp"
#include "gui_geometry.hpp"

namespace app {

namespace {
constexpr glm::vec4 kMasterFace{1.0f, 0.55f, 0.0f, 1.0f};
constexpr glm::vec4 kSlaveFace{0.1f, 0.85f, 0.2f, 1.0f};
}  // namespace

void DragTool::begin(InstanceId id) {
  const Instance& i = tools_.doc.instance(id);
  drag_ = Drag{i.id, i.transform, i.transform, std::nullopt};
  drag_->followers = descendants_of(tools_.doc.state(), i.id);
}

void DragTool::begin_by_mouse(InstanceId id, const tools::Vec3& grab_point, bool vertical) {
  begin(id);
  drag_->by_mouse = true;
  drag_->vertical = vertical;
  drag_->grab_point = grab_point;
  if (vertical) {
    // A vertical plane facing the camera: moves up and down (and sideways).
    tools::Vec3 f = tools::Vec3(tools_.window.camera().forward());
    f.y = 0.0;
    drag_->plane_normal = glm::length(f) > 1e-9 ? glm::normalize(f) : tools::Vec3(0, 0, 1);
  } else {
    drag_->plane_normal = {0.0, 1.0, 0.0};
  }
}

tools::Transform DragTool::shown_pose(const Instance& inst) const {
  if (!drag_) return inst.transform;
  const tools::Transform& dragged = drag_->snap ? drag_->snap->snap.slave_transform : drag_->tentative;
  if (drag_->id == inst.id) return dragged;
  if (std::find(drag_->followers.begin(), drag_->followers.end(), inst.id) != drag_->followers.end())
    return carried_pose(drag_->start, dragged, inst.transform);
  return inst.transform;
}

void DragTool::drag_to(const tools::Vec3& offset) {
  if (!drag_) throw CompositionError("nothing is selected to drag");
  drag_->tentative = drag_->start;
  drag_->tentative.translation += offset;
  drag_->snap.reset();
  const Instance& i = tools_.doc.instance(drag_->id);
  if (!i.master) return;
  const Instance& master_instance = tools_.doc.instance(*i.master);
  InstanceGeometry::Meshes& master = tools_.geometry.get(*i.master, tools_.shown_paint(master_instance));
  InstanceGeometry::Meshes& slave = tools_.geometry.get(i.id, tools_.shown_paint(i));
  if (!master.error.empty() || !slave.error.empty()) return;
  master.snap.transform = master_instance.transform;
  slave.snap.transform = drag_->tentative;
  drag_->snap = tools::snap_while_dragging(master.snap, slave.snap, drag_->tentative, options_);
}

bool DragTool::mouse_moved(glm::vec2 cursor) {
  if (!drag_ || !drag_->by_mouse) return false;
  const engine::Ray ray = tools_.window.camera().ray_from_pixel(cursor, tools_.viewport());
  const tools::Vec3 o = tools::Vec3(ray.origin), d = tools::Vec3(ray.direction);
  const double denom = glm::dot(d, drag_->plane_normal);
  if (std::abs(denom) < 1e-9) return true;
  const double t = glm::dot(drag_->grab_point - o, drag_->plane_normal) / denom;
  if (t <= 0.0) return true;
  tools::Vec3 offset = o + t * d - drag_->grab_point;
  if (drag_->vertical) offset = {0.0, offset.y, 0.0};
  drag_to(offset);
  return true;
}

void DragTool::end() {
  if (!drag_) return;
  const Drag d = std::move(*drag_);
  drag_.reset();
  const tools::Transform final_pose = d.snap ? d.snap->snap.slave_transform : d.tentative;
  if (final_pose == d.start) return;
  Command c = move_with_slaves(d.id, final_pose);
  const Instance& i = tools_.doc.instance(d.id);
  c.name = d.snap ? "Snap " + i.name + " onto " + tools_.doc.instance(*i.master).name : "Move " + i.name;
  tools_.apply(c);
}

void DragTool::add_outlines(std::vector<engine::LineVertex>& lines) const {
  if (!drag_ || !drag_->snap) return;
  auto outline = [&](const std::vector<std::vector<tools::Vec3>>& loops, glm::vec4 colour) {
    for (const auto& loop : loops)
      for (std::size_t k = 0; k < loop.size(); ++k) {
        lines.push_back({glm::vec3(loop[k]), colour});
        lines.push_back({glm::vec3(loop[(k + 1) % loop.size()]), colour});
      }
  };
  outline(drag_->snap->master_outline, kMasterFace);
  outline(drag_->snap->slave_outline, kSlaveFace);
}

void DragTool::snap_to_master(InstanceId id) {
  const Instance& slave = tools_.doc.instance(id);
  if (!slave.master) throw CompositionError("instance " + std::to_string(id) + " has no master to snap onto");
  const tools::SnapResult r = snap_instances(tools_.doc, *slave.master, id, options_);
  Command c = move_with_slaves(id, r.slave_transform);
  c.name = "Snap " + slave.name + " onto " + tools_.doc.instance(*slave.master).name;
  tools_.apply(c);
}

void DragTool::build_options() {
  bool fit = options_.auto_resize != tools::AutoResize::off;
  if (ImGui::Checkbox("Auto-resize when snapping", &fit))
    options_.auto_resize = fit ? tools::AutoResize::fit_inside : tools::AutoResize::off;
}

}  // namespace app
