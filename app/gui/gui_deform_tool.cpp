#include "gui_deform_tool.hpp"

#include <imgui.h>

#include <algorithm>

#include "composition_geometry.hpp"
#include "gui_geometry.hpp"
#include "render_bridge.hpp"

namespace app {

void DeformTool::begin(InstanceId id, tools::PolygonMesh::Index face) {
  const InstanceGeometry::Meshes& g = tools_.geometry.get(id, tools_.shown_paint(tools_.doc.instance(id)));
  if (!g.error.empty()) throw CompositionError(g.error);
  if (face >= g.local->face_count())
    throw CompositionError("instance " + std::to_string(id) + " has no face " + std::to_string(face));
  Deform d;
  d.id = id;
  d.base = *g.local;
  d.deformation = tools::make_bezier_deformation(d.base, face);
  d.prepared = std::make_unique<tools::PreparedBezierDeformation>(d.base, d.deformation);
  d.normal = d.base.face_normal(face);
  d.scale = std::max(1e-6, d.base.bounding_box().diagonal() / 400.0);
  end();
  deform_ = std::move(d);
}

void DeformTool::deform_to(double height) {
  if (!deform_) throw CompositionError("no face is being deformed");
  deform_->height = height;
  update_preview();
}

void DeformTool::update_preview() {
  Deform& d = *deform_;
  d.deformation.offsets = {};
  for (std::size_t k = 0; k < 4; ++k)
    if (d.picked[k]) {
      const auto [i, j] = tools::kCentralControlPoints[k];
      d.deformation.offsets[i][j] = d.normal * d.height;
    }
  const tools::DeformResult r = d.prepared->apply(d.deformation.offsets);
  tools_.retire(std::move(d.preview));
  // Shown as the part is drawn: in its paint, else in its material colours.
  if (const Paint* paint = tools_.shown_paint(tools_.doc.instance(d.id))) {
    d.preview = std::make_unique<engine::GpuMesh>(tools_.gpu, to_mesh_data(painted_mesh(r.mesh, *paint)));
    d.preview_texture = &tools_.geometry.paint_texture(*paint);
  } else {
    d.preview = std::make_unique<engine::GpuMesh>(tools_.gpu, to_mesh_data(r.mesh));
    d.preview_texture = nullptr;
  }
}

void DeformTool::commit() {
  if (!deform_) return;
  Deform& d = *deform_;
  const Deformations& list = tools_.doc.instance(d.id).deformations;
  if (!d.committed_index || *d.committed_index >= list.size()) d.committed_index = list.size();
  Command c = set_deformations(d.id, list.with(*d.committed_index, d.deformation));
  c.name = "Deform a face of " + tools_.doc.instance(d.id).name;
  tools_.apply(c);
}

void DeformTool::end() {
  if (deform_) tools_.retire(std::move(deform_->preview));
  deform_.reset();
}

void DeformTool::set_resolution(int n) {
  if (!deform_) return;
  n = std::clamp(n, 1, 64);
  deform_->deformation.resolution_u = deform_->deformation.resolution_v = n;
  deform_->prepared = std::make_unique<tools::PreparedBezierDeformation>(deform_->base, deform_->deformation);
  update_preview();
}

const engine::GpuMesh* DeformTool::preview(InstanceId id) const {
  return deform_ && deform_->id == id ? deform_->preview.get() : nullptr;
}

glm::vec3 DeformTool::control_point(int i, int j) const {
  const tools::Transform& t = tools_.doc.instance(deform_->id).transform;
  const tools::BezierPatch& p = deform_->prepared->initial_patch();
  return glm::vec3(t.apply_point(p.control[i][j] + deform_->deformation.offsets[i][j]));
}

void DeformTool::add_control_net(engine::Scene& scene) const {
  if (!deform_) return;
  const glm::vec4 net{0.2f, 0.2f, 0.2f, 1.0f};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      if (i < 3) scene.lines.push_back({control_point(i, j), net}), scene.lines.push_back({control_point(i + 1, j), net});
      if (j < 3) scene.lines.push_back({control_point(i, j), net}), scene.lines.push_back({control_point(i, j + 1), net});
      bool central = false, picked = false;
      for (std::size_t k = 0; k < 4; ++k)
        if (tools::kCentralControlPoints[k] == tools::ControlIndex{i, j}) central = true, picked = deform_->picked[k];
      scene.points.push_back(
          {control_point(i, j), central ? (picked ? glm::vec4(1, 0.1f, 0.1f, 1) : glm::vec4(1, 0.9f, 0.1f, 1)) : net});
    }
}

bool DeformTool::mouse_pressed(glm::vec2 cursor, bool ctrl) {
  if (!deform_) return false;
  for (std::size_t k = 0; k < 4; ++k) {
    const auto [i, j] = tools::kCentralControlPoints[k];
    const glm::vec3 s = tools_.window.camera().project(control_point(i, j), tools_.viewport());
    if (glm::length(glm::vec2(s) - cursor) >= 12.0f) continue;
    if (ctrl) {
      deform_->picked[k] = !deform_->picked[k];
    } else {
      if (!deform_->picked[k]) deform_->picked = {false, false, false, false};
      deform_->picked[k] = true;
      deform_->dragging = true;
      deform_->drag_start_y = cursor.y;
      deform_->drag_start_height = deform_->height;
    }
    return true;
  }
  return false;
}

bool DeformTool::mouse_moved(glm::vec2 cursor) {
  if (!deform_ || !deform_->dragging) return false;
  deform_to(deform_->drag_start_height + double(deform_->drag_start_y - cursor.y) * deform_->scale);
  return true;
}

void DeformTool::mouse_released() {
  if (!deform_ || !deform_->dragging) return;
  deform_->dragging = false;
  commit();
}

void DeformTool::build_controls() {
  if (!deform_) return;
  ImGui::TextUnformatted("Deforming a face");
  ImGui::TextWrapped("Drag a red control point up/down; Ctrl+click adds/removes a point.");
  if (ImGui::Button("Group all four")) deform_->picked = {true, true, true, true};
  ImGui::SameLine();
  if (ImGui::Button("Ungroup")) deform_->picked = {true, false, false, false};
  int res = deform_->deformation.resolution_u;
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.6f);
  if (ImGui::SliderInt("resolution", &res, 1, 64)) set_resolution(res);
  if (ImGui::IsItemDeactivatedAfterEdit() && deform_->committed_index) commit();
  if (ImGui::Button("Done")) end();
  ImGui::Separator();
}

}  // namespace app
