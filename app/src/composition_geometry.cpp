#include "composition_geometry.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>
#include <map>
#include <set>

#include "engine/png.hpp"
#include "export_images.hpp"
#include "paints.hpp"
#include "tools/atomic_file.hpp"
#include "tools/edge_topology.hpp"
#include "tools/mesh_io.hpp"
#include "tools/planar_regions.hpp"
#include "tools/polygon2d.hpp"
#include "tools/triangulate.hpp"

namespace app {

namespace {

nlohmann::json vec(const tools::Vec3& v) { return {v.x, v.y, v.z}; }

template <typename T>
T field(const nlohmann::json& j, const char* key) {
  if (!j.is_object() || !j.contains(key)) throw CompositionError(std::string("deformation: missing \"") + key + "\"");
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw CompositionError(std::string("deformation: \"") + key + "\" has the wrong type");
  }
}

}  // namespace

nlohmann::json deformation_to_json(const tools::BezierDeformation& d) {
  nlohmann::json offsets = nlohmann::json::array();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) offsets.push_back(vec(d.offsets[i][j]));
  return {{"type", "bezier"},
          {"seed_face", d.seed_face},
          {"region_faces", d.region_faces},
          {"corners", d.corners},
          {"offsets", offsets},
          {"resolution", {d.resolution_u, d.resolution_v}}};
}

tools::BezierDeformation deformation_from_json(const nlohmann::json& j) {
  if (field<std::string>(j, "type") != "bezier")
    throw CompositionError("deformation: unknown type '" + j.value("type", "") + "' (this build knows \"bezier\")");
  tools::BezierDeformation d;
  d.seed_face = field<tools::PolygonMesh::Index>(j, "seed_face");
  d.region_faces = field<std::vector<tools::PolygonMesh::Index>>(j, "region_faces");
  d.corners = field<std::array<tools::PolygonMesh::Index, 4>>(j, "corners");
  const auto offsets = field<std::vector<std::array<double, 3>>>(j, "offsets");
  if (offsets.size() != 16) throw CompositionError("deformation: \"offsets\" must hold the 16 control-point offsets");
  for (int k = 0; k < 16; ++k) d.offsets[k / 4][k % 4] = {offsets[k][0], offsets[k][1], offsets[k][2]};
  const auto resolution = field<std::array<int, 2>>(j, "resolution");
  d.resolution_u = resolution[0];
  d.resolution_v = resolution[1];
  return d;
}

tools::PolygonMesh instance_local_mesh(const Composition& doc, InstanceId id) {
  const Instance& instance = doc.instance(id);
  tools::PolygonMesh mesh = *doc.asset(instance.component).mesh;
  for (const nlohmann::json& j : instance.deformations)
    mesh = tools::apply_bezier_deformation(mesh, deformation_from_json(j)).mesh;
  return mesh;
}

tools::PolygonMesh instance_world_mesh(const Composition& doc, InstanceId id) {
  return transformed(instance_local_mesh(doc, id), doc.instance(id).transform);
}

tools::PolygonMesh instance_painted_world_mesh(const Composition& doc, InstanceId id, const Paint& paint,
                                               const std::string& texture_path) {
  return transformed(painted_mesh(instance_local_mesh(doc, id), paint, texture_path), doc.instance(id).transform);
}

std::vector<std::string> unknown_paint_notes(const Composition& doc) {
  std::vector<std::string> notes;
  for (const Instance& i : doc.instances())
    if (!i.texture.empty() && !find_paint(i.texture))
      notes.push_back("instance " + std::to_string(i.id) + " (" + i.name + "): paint '" + i.texture +
                      "' is not one of this version's paints; it is drawn in its source colours");
  return notes;
}

void export_composition(const Composition& doc, const std::filesystem::path& path) {
  ExportImages images(path);
  tools::PolygonMesh mesh;
  std::map<const Paint*, std::string> paint_files;
  for (const Instance& i : doc.instances()) {
    if (const Paint* paint = find_paint(i.texture)) {
      std::string& file = paint_files[paint];
      if (file.empty()) {
        const content::PaintImage& image = paint_image(*paint);
        file = images.add(paint->name + ".png", engine::encode_png({image.width, image.height, image.rgba}));
      }
      mesh.append(instance_painted_world_mesh(doc, i.id, *paint, file));
      continue;
    }
    tools::PolygonMesh part = instance_world_mesh(doc, i.id);
    images.take_textures_of(part, doc.asset(i.component).textures);
    mesh.append(part);
  }
  images.export_with(mesh);
}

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

tools::Transform turned_in_place(const Composition& doc, InstanceId id, const tools::Vec3& axis, double degrees) {
  const double length = glm::length(axis);
  if (!(length > 0.0) || !std::isfinite(length) || !std::isfinite(degrees))
    throw CompositionError("a turn needs a non-zero axis and a finite angle");
  const tools::Quat q = glm::angleAxis(degrees * std::numbers::pi / 180.0, axis / length);
  tools::Transform t = doc.instance(id).transform;
  const tools::Vec3 c = doc.world_centroid(id);
  t.rotation = glm::normalize(q * t.rotation);
  t.translation = c + q * (t.translation - c);
  return t;
}

tools::Transform scaled_in_place(const Composition& doc, InstanceId id, double factor) {
  if (!(factor > 0.0) || !std::isfinite(factor)) throw CompositionError("the scale must be a positive number");
  const tools::Aabb box = instance_world_mesh(doc, id).bounding_box();
  const tools::Vec3 anchor(box.center().x, box.min.y, box.center().z);
  tools::Transform t = doc.instance(id).transform;
  t.scale *= factor;
  t.translation = anchor + factor * (t.translation - anchor);
  return t;
}

tools::SnapResult snap_instances(const Composition& doc, InstanceId master, InstanceId slave,
                                 const tools::SnapOptions& options) {
  const tools::PolygonMesh master_mesh = instance_local_mesh(doc, master);
  const tools::PolygonMesh slave_mesh = instance_local_mesh(doc, slave);
  const tools::SnapComponent m = tools::make_snap_component(master_mesh, doc.instance(master).transform);
  const tools::SnapComponent s = tools::make_snap_component(slave_mesh, doc.instance(slave).transform);
  return tools::snap_faces(m, s, options);
}

}  // namespace app
