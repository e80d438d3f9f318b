#include "composition_geometry.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "engine/png.hpp"
#include "paints.hpp"
#include "tools/atomic_file.hpp"
#include "tools/mesh_blob.hpp"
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

namespace {

// The images an export writes beside its model: one file per distinct image,
// named after it (made unique where two differ), by content.
class ExportImages {
 public:
  explicit ExportImages(std::filesystem::path folder) : folder_(std::move(folder)) {}

  /// The absolute path the image will have; `name` gives its file name.
  std::string add(const std::string& name, std::vector<std::uint8_t> bytes) {
    const std::string hash = tools::content_hash(bytes);
    auto [it, inserted] = by_hash_.try_emplace(hash);
    if (inserted) {
      std::filesystem::path file = std::filesystem::path(name).filename();
      if (file.empty() || file == "." || file == "..") file = "texture.png";
      const std::string stem = file.stem().string(), ext = file.extension().string();
      for (int k = 2; !used_names_.insert(file.string()).second; ++k) file = stem + "-" + std::to_string(k) + ext;
      it->second = std::filesystem::absolute(folder_ / file).string();
      files_.push_back({it->second, std::move(bytes)});
    }
    return it->second;
  }
  [[nodiscard]] bool empty() const { return files_.empty(); }

  void write() const {
    std::error_code ec;
    std::filesystem::create_directories(folder_, ec);
    if (ec) throw tools::FileError("cannot create " + folder_.string() + " for the texture images: " + ec.message());
    for (const auto& [path, bytes] : files_)
      tools::write_file_atomically(path, {reinterpret_cast<const char*>(bytes.data()), bytes.size()});
  }

 private:
  std::filesystem::path folder_;
  std::map<std::string, std::string> by_hash_;  // content hash -> path
  std::set<std::string> used_names_;
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> files_;
};

}  // namespace

void export_composition(const Composition& doc, const std::filesystem::path& path) {
  ExportImages images(path.parent_path() / (path.stem().string() + "-textures"));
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
    // The part's own textures, from the composition or from their files.
    tools::PolygonMesh part = instance_world_mesh(doc, i.id);
    const ComponentAsset& asset = doc.asset(i.component);
    for (tools::Material& m : part.materials()) {
      if (m.texture_path.empty()) continue;
      try {
        if (m.texture_path[0] == '*') {
          const tools::EmbeddedTexture& t = asset.textures.at(std::stoul(m.texture_path.substr(1)));
          std::string name = t.name.empty() ? m.name : t.name;
          if (std::filesystem::path(name).extension().empty()) name += "." + (t.format_hint.empty() ? "png" : t.format_hint);
          m.texture_path = images.add(name, t.bytes);
        } else {
          const std::string bytes = tools::read_file(m.texture_path);
          m.texture_path = images.add(m.texture_path, {bytes.begin(), bytes.end()});
        }
      } catch (const std::exception&) {
        m.texture_path.clear();  // nothing to refer to: the material's colour stays
      }
    }
    mesh.append(part);
  }
  // The model first: it checks the path and the format, and a failure there
  // leaves no image folder behind.
  tools::export_mesh(mesh, path);
  // STL and PLY keep no materials: nothing would refer to the images.
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (images.empty() || ext == ".stl" || ext == ".ply") return;
  images.write();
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
