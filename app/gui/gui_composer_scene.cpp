#include "gui_composer_scene.hpp"

#include <algorithm>
#include <cmath>

#include "gui_geometry.hpp"
#include "gui_inspector.hpp"
#include "gui_palette.hpp"

namespace app {

namespace {
constexpr glm::vec4 kCentroidLine{0.15f, 0.35f, 0.95f, 1.0f};
constexpr glm::vec4 kMasterWire{1.0f, 0.5f, 0.0f, 1.0f};
constexpr glm::vec4 kSelectedWire{0.1f, 0.45f, 1.0f, 1.0f};
}  // namespace

ComposerScene::ComposerScene(ToolContext& tools, const PaintTool& paint, const DragTool& drag,
                             const DeformTool& deform, const CollageTool& collage)
    : tools_(tools), paint_(paint), drag_(drag), deform_(deform), collage_(collage) {
  scene_.lines_on_top = true;
  scene_.line_width = 2.0f;
  scene_.point_size = 10.0f;
}

void ComposerScene::update(std::optional<InstanceId> selected) {
  tools_.geometry.drop_stale();
  scene_.items.clear();
  scene_.lines.clear();
  scene_.points.clear();
  tools::Aabb all;
  add_instances(selected, all);
  add_centroid_lines();
  drag_.add_outlines(scene_.lines);  // the attachable faces while a drag would snap
  deform_.add_control_net(scene_);   // the control net of the face being deformed (paper Figure 11)
  collage_.add_ghost(scene_, all);   // the collage's target
  const double size = std::max(all.size().x, all.size().z);
  scene_.grid.spacing = size > 0 ? static_cast<float>(std::pow(10.0, std::floor(std::log10(size / 2.0)))) : 1.0f;
  if (!framed_once_ && !all.empty()) {
    frame_all();
    framed_once_ = true;
  }
}

void ComposerScene::add_instances(std::optional<InstanceId> selected, tools::Aabb& all) {
  const auto& state = tools_.doc.state();
  for (const Instance& inst : tools_.doc.instances()) {
    InstanceGeometry::Meshes& g = tools_.geometry.get(inst.id, paint_.shown_paint(inst));
    const tools::Transform pose = drag_.shown_pose(inst);
    const glm::mat4 model(pose.matrix());
    const bool master = state.active_master == inst.id;
    const bool picked = selected == inst.id;
    auto draw = [&](const engine::GpuMesh* mesh, const engine::Texture* texture) {
      engine::DrawItem item;
      item.mesh = mesh;
      item.texture = texture;
      item.model = model;
      item.colour = glm::vec4(1.0f);  // no tint: it would falsify the paints of texture mode
      item.wireframe = master || picked;
      item.element = std::uint32_t(inst.id);  // one part, one element of the collage styles
      item.wireframe_colour = picked ? kSelectedWire : kMasterWire;
      scene_.items.push_back(item);
    };
    if (const engine::GpuMesh* preview = deform_.preview(inst.id))
      draw(preview, deform_.preview_texture());
    else
      for (std::size_t k = 0; k < g.gpu.size(); ++k) draw(g.gpu[k].get(), g.gpu_texture[k]);
    const tools::Aabb local = g.local->bounding_box();
    if (!local.empty())
      for (int c = 0; c < 8; ++c)
        all.extend(pose.apply_point({c & 1 ? local.max.x : local.min.x, c & 2 ? local.max.y : local.min.y,
                                     c & 4 ? local.max.z : local.min.z}));
  }
}

// Centroid lines between each master and slave (paper Figure 8).
void ComposerScene::add_centroid_lines() {
  const Composition& doc = tools_.doc;
  for (const auto& [m, s] : doc.master_slave_pairs()) {
    auto centroid = [&](InstanceId id) {
      return glm::vec3(drag_.shown_pose(doc.instance(id)).apply_point(doc.mesh_of(id).vertex_centroid()));
    };
    scene_.lines.push_back({centroid(m), kCentroidLine});
    scene_.lines.push_back({centroid(s), kCentroidLine});
  }
}

// The panels cover the window's sides: frame into the part between them.
void ComposerScene::frame_all() { frame(scene_.bounds()); }

void ComposerScene::frame_instance(InstanceId id) {
  const tools::Aabb box = tools_.geometry.world_box(id, paint_.shown_paint(tools_.doc.instance(id)));
  engine::Bounds b;
  if (!box.empty()) b.extend(glm::vec3(box.min)), b.extend(glm::vec3(box.max));
  frame(b);
}

void ComposerScene::frame(const engine::Bounds& b) {
  const glm::vec2 size = tools_.viewport();
  if (!b.valid() || size.y < 1.0f) return;
  const float left = std::min(PalettePanel::kWidth, size.x / 3), right = std::min(Inspector::kWidth, size.x / 3);
  const float free = std::max(1.0f, size.x - left - right);
  tools_.window.camera().frame(b, free / size.y);
  tools_.window.camera().pan({(left - right) * 0.5f, 0.0f}, size);
}

std::optional<std::pair<InstanceId, tools::RayHit>> ComposerScene::pick(glm::vec2 cursor) {
  const engine::Ray ray = tools_.window.camera().ray_from_pixel(cursor, tools_.viewport());
  return tools_.geometry.pick(tools::Vec3(ray.origin), tools::Vec3(ray.direction),
                              [this](const Instance& inst) { return paint_.shown_paint(inst); });
}

}  // namespace app
