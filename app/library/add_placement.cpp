#include "add_placement.hpp"

#include "composition_geometry.hpp"

#include <algorithm>

#include "tools/attachable_face.hpp"
#include "tools/landing.hpp"

namespace app {

std::optional<tools::Transform> placement_beside_in_source(const Composition& doc, InstanceId master,
                                                          ComponentLibrary& library, std::int64_t component_id,
                                                          const tools::PolygonMesh& part) {
  const auto& master_id = doc.asset(doc.instance(master).component).library_id;
  if (!master_id || !library.same_source_model(*master_id, component_id)) return std::nullopt;
  const tools::Transform placement = doc.instance(master).transform;
  try {
    const tools::PolygonMesh master_mesh = instance_local_mesh(doc, master);
    const tools::SnapComponent m = tools::make_snap_component(master_mesh, placement);
    const tools::SnapComponent p = tools::make_snap_component(part, placement);
    if (tools::find_attachable_faces(m, p).master.source == tools::AttachableFace::Source::contact) return placement;
  } catch (const std::invalid_argument&) {
    // No faces to judge by (an empty or degenerate part): placed the usual way.
  }
  return std::nullopt;
}

AddedPartPlacement place_added_part(const Composition& doc, ComponentLibrary* library,
                                    std::optional<std::int64_t> component_id, const std::string& label,
                                    const tools::PolygonMesh& part, double gap) {
  const tools::Aabb box = part.bounding_box();
  const std::optional<InstanceId> master = doc.state().active_master;
  const tools::Vec3 bottom_centre(box.center().x, box.min.y, box.center().z);
  if (!master) return {tools::Transform::from_translation(-bottom_centre)};
  if (library && component_id)
    if (auto beside = placement_beside_in_source(doc, *master, *library, *component_id, part))
      return {*beside, true};

  const tools::PolygonMesh world = instance_world_mesh(doc, *master);
  const tools::Aabb m = world.bounding_box();
  const double lift = gap * std::max(box.diagonal(), m.diagonal());
  const tools::Vec3 up(0, 1, 0);
  if (label == "side") {
    // Its largest face looking sideways (a side part's cut cap, usually)
    // against the master's largest face looking back at it, else beside the
    // master on +x, on the ground. Walls stand back behind towers, buttresses
    // and columns: a face within 15% of the depth of the master's outermost
    // point counts.
    if (const auto own = tools::find_side_landing(part))
      if (const auto wall = tools::find_landing(world, -own->normal, {.depth_fraction = 0.15}))
        return {tools::Transform::from_translation(wall->point + wall->normal * lift - own->point)};
    const tools::Vec3 at(m.max.x + lift + 0.5 * box.size().x, m.min.y, m.center().z);
    return {tools::Transform::from_translation(at - bottom_centre)};
  }
  // The part is set down by its own largest face looking the other way (a
  // hall and its tower by the hall's floor, not by the middle between them),
  // so that that face and the master's are the ones held against each other.
  const bool below = label == "bottom";
  const tools::Vec3 toward = below ? -up : up;
  const auto own = tools::find_landing(part, -toward);
  const auto onto = tools::find_landing(world, toward);
  const tools::Vec3 anchor =
      own ? own->point : tools::Vec3(box.center().x, below ? box.max.y : box.min.y, box.center().z);
  tools::Vec3 at = onto ? onto->point : tools::Vec3(m.center().x, below ? m.min.y : m.max.y, m.center().z);
  at += toward * lift;
  return {tools::Transform::from_translation(at - anchor)};
}

}  // namespace app
