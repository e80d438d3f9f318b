#include "add_placement.hpp"

#include "composition_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "tools/attachable_face.hpp"
#include "tools/planar_regions.hpp"
#include "tools/polygon2d.hpp"
#include "tools/snap_faces.hpp"
#include "tools/triangulate.hpp"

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

namespace {

// Where an added part and its master meet: on a mesh's largest planar region
// facing `dir` (within 5 degrees) that lies at the mesh's extreme along `dir`
// (within `depth_fraction` of its extent that way), the region's centroid
// where that lies on the region, else (a ring's centroid lies in its hole)
// the centroid of the region's triangle nearest it. Nothing when no such
// region exists (of the 32 largest facing `dir`).
// With `any_side`, `dir` is ignored and the largest region facing
// sideways (within 5 degrees of level) at its own extreme is taken.
struct Landing {
  tools::Vec3 point;
  tools::Vec3 normal;
};
std::optional<Landing> landing(const tools::PolygonMesh& mesh, const tools::Vec3& dir, double depth_fraction,
                               bool any_side = false) {
  const double cos_max_tilt = std::cos(5.0 * std::numbers::pi / 180.0);
  const double sin_max_tilt = std::sin(5.0 * std::numbers::pi / 180.0);
  const auto regions = tools::find_planar_regions(mesh, tools::build_edge_topology(mesh));
  // The mesh's extent along a direction: its farthest vertex and its depth.
  auto extreme = [&](const tools::Vec3& d) {
    double hi = -std::numeric_limits<double>::infinity(), lo = std::numeric_limits<double>::infinity();
    for (const tools::Vec3& p : mesh.positions()) hi = std::max(hi, glm::dot(p, d)), lo = std::min(lo, glm::dot(p, d));
    return std::pair{hi, hi - lo};
  };
  // The facing regions, largest first; the first at its extreme wins (each
  // test walks every vertex, so only the few largest are tried).
  std::vector<std::size_t> facing;
  for (std::size_t r = 0; r < regions.size(); ++r) {
    const tools::Vec3 n = regions[r].normal;
    if (any_side ? std::abs(n.y) <= sin_max_tilt : glm::dot(n, dir) >= cos_max_tilt) facing.push_back(r);
  }
  std::sort(facing.begin(), facing.end(), [&](std::size_t a, std::size_t b) { return regions[a].area > regions[b].area; });
  std::optional<tools::PlanarRegionSet::View> best;
  for (std::size_t k = 0; k < facing.size() && k < 32 && !best; ++k) {
    const auto r = regions[facing[k]];
    const auto [far, depth] = extreme(r.normal);
    if (glm::dot(r.centroid, r.normal) >= far - depth_fraction * depth) best = r;
  }
  if (!best) return std::nullopt;
  // The region's triangles seen along its normal.
  const tools::Vec3 n = best->normal;
  const tools::PlaneFrame frame = tools::plane_frame(n);
  auto cross = [](const tools::Vec2& o, const tools::Vec2& a, const tools::Vec2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  const tools::Triangulation tris = tools::triangulate(mesh);
  const tools::Vec2 target = frame.flat(best->centroid);
  std::optional<tools::Vec3> nearest;
  for (std::size_t t = 0; t < tris.triangles.size(); ++t) {
    if (!std::binary_search(best->faces.begin(), best->faces.end(), tris.triangle_face[t])) continue;
    const auto& [a, b, c] = tris.triangles[t];
    const tools::Vec3 &pa = mesh.position(a), &pb = mesh.position(b), &pc = mesh.position(c);
    const tools::Vec2 qa = frame.flat(pa), qb = frame.flat(pb), qc = frame.flat(pc);
    const double d1 = cross(qa, qb, target), d2 = cross(qb, qc, target), d3 = cross(qc, qa, target);
    if ((d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0)) return Landing{best->centroid, n};
    const tools::Vec3 centre = (pa + pb + pc) / 3.0;
    if (!nearest || glm::distance(centre, best->centroid) < glm::distance(*nearest, best->centroid)) nearest = centre;
  }
  if (!nearest) return std::nullopt;
  return Landing{*nearest, n};
}

}  // namespace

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
    if (const auto own = landing(part, up, 0.02, true))
      if (const auto wall = landing(world, -own->normal, 0.15))
        return {tools::Transform::from_translation(wall->point + wall->normal * lift - own->point)};
    const tools::Vec3 at(m.max.x + lift + 0.5 * box.size().x, m.min.y, m.center().z);
    return {tools::Transform::from_translation(at - bottom_centre)};
  }
  // The part is set down by its own largest face looking the other way (a
  // hall and its tower by the hall's floor, not by the middle between them),
  // so that that face and the master's are the ones held against each other.
  const bool below = label == "bottom";
  const tools::Vec3 toward = below ? -up : up;
  const auto own = landing(part, -toward, 0.02);
  const auto onto = landing(world, toward, 0.02);
  const tools::Vec3 anchor =
      own ? own->point : tools::Vec3(box.center().x, below ? box.max.y : box.min.y, box.center().z);
  tools::Vec3 at = onto ? onto->point : tools::Vec3(m.center().x, below ? m.min.y : m.max.y, m.center().z);
  at += toward * lift;
  return {tools::Transform::from_translation(at - anchor)};
}

}  // namespace app
