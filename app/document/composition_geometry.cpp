#include "composition_geometry.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>
#include <map>
#include <set>

#include "imaging/image.hpp"
#include "export_images.hpp"
#include "paints.hpp"
#include "tools/atomic_file.hpp"
#include "tools/edge_topology.hpp"
#include "tools/mesh_io.hpp"
#include "tools/planar_regions.hpp"
#include "tools/polygon2d.hpp"
#include "tools/triangulate.hpp"

namespace app {

tools::PolygonMesh instance_local_mesh(const Composition& doc, InstanceId id) {
  const Instance& instance = doc.instance(id);
  tools::PolygonMesh mesh = *doc.asset(instance.component).mesh;
  for (const tools::BezierDeformation& d : instance.deformations) mesh = tools::apply_bezier_deformation(mesh, d).mesh;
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
        file = images.add(paint->name + ".png", imaging::encode_png({image.width, image.height, image.rgba}));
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
