#include "composition_geometry.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include "engine/png.hpp"
#include "paints.hpp"
#include "tools/atomic_file.hpp"
#include "tools/mesh_io.hpp"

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

tools::PolygonMesh composition_world_mesh(const Composition& doc) {
  tools::PolygonMesh out;
  for (const Instance& i : doc.instances()) out.append(instance_world_mesh(doc, i.id));
  return out;
}

void export_composition(const Composition& doc, const std::filesystem::path& path) {
  const std::filesystem::path folder_name = path.stem().string() + "-paints";
  const std::filesystem::path folder = path.parent_path() / folder_name;
  tools::PolygonMesh mesh;
  std::set<const Paint*> used;
  for (const Instance& i : doc.instances()) {
    const Paint* paint = find_paint(i.texture);
    if (!paint) {
      mesh.append(instance_world_mesh(doc, i.id));
      continue;
    }
    used.insert(paint);
    const std::string image = std::filesystem::absolute(folder / (paint->name + ".png")).string();
    mesh.append(instance_painted_world_mesh(doc, i.id, *paint, image));
  }
  // The model first: it checks the path and the format, and a failure there
  // leaves no image folder behind.
  tools::export_mesh(mesh, path);
  // STL and PLY keep no materials: nothing would refer to the images.
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (used.empty() || ext == ".stl" || ext == ".ply") return;
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw tools::FileError("cannot create " + folder.string() + " for the paint images: " + ec.message());
  for (const Paint* paint : used) {
    const content::PaintImage& image = paint_image(*paint);
    const std::vector<std::uint8_t> png = engine::encode_png({image.width, image.height, image.rgba});
    tools::write_file_atomically(folder / (paint->name + ".png"),
                                 {reinterpret_cast<const char*>(png.data()), png.size()});
  }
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
