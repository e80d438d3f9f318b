#include "render_bridge.hpp"

#include <cstdlib>
#include <iostream>
#include <unordered_set>

#include "cli_args.hpp"
#include "tools/triangulate.hpp"

namespace app {

engine::MeshData to_mesh_data(const tools::PolygonMesh& mesh, const std::optional<glm::vec4>& colour_override) {
  engine::MeshData data;
  const tools::Triangulation tri = tools::triangulate(mesh);
  const auto& normals = mesh.face_normals();
  const bool uvs = mesh.has_uvs();
  data.vertices.resize(mesh.corner_count());
  // One vertex per face corner: flat shading needs the face's normal at each
  // corner, and corners map 1:1 onto the triangulation's vertex references.
  for (tools::PolygonMesh::Index f = 0; f < mesh.face_count(); ++f) {
    const auto verts = mesh.face(f);
    const std::size_t base = mesh.first_corner(f);
    const glm::vec3 n(normals[f]);
    const glm::vec4 colour = colour_override ? *colour_override : mesh.materials()[mesh.face_material(f)].base_color;
    for (std::size_t i = 0; i < verts.size(); ++i) {
      engine::Vertex& v = data.vertices[base + i];
      v.position = glm::vec3(mesh.position(verts[i]));
      v.normal = n;
      v.colour = colour;
      if (uvs) v.uv = glm::vec2(mesh.corner_uvs()[base + i]);
    }
  }
  // Triangles name mesh vertices; map each back to its corner within its face.
  data.indices.reserve(tri.triangles.size() * 3);
  for (std::size_t t = 0; t < tri.triangles.size(); ++t) {
    const auto f = tri.triangle_face[t];
    const auto verts = mesh.face(f);
    const std::size_t base = mesh.first_corner(f);
    for (std::uint32_t v : tri.triangles[t]) {
      std::size_t corner = 0;
      while (verts[corner] != v) ++corner;
      data.indices.push_back(static_cast<std::uint32_t>(base + corner));
    }
  }
  // Polygon outlines, each undirected edge once.
  std::unordered_set<std::uint64_t> seen;
  seen.reserve(mesh.corner_count());
  for (tools::PolygonMesh::Index f = 0; f < mesh.face_count(); ++f) {
    const auto verts = mesh.face(f);
    const std::size_t base = mesh.first_corner(f);
    for (std::size_t i = 0; i < verts.size(); ++i) {
      const std::size_t j = (i + 1) % verts.size();
      const std::uint64_t a = std::min(verts[i], verts[j]), b = std::max(verts[i], verts[j]);
      if (seen.insert((a << 32) | b).second) {
        data.edge_indices.push_back(static_cast<std::uint32_t>(base + i));
        data.edge_indices.push_back(static_cast<std::uint32_t>(base + j));
      }
    }
  }
  return data;
}

std::unique_ptr<engine::Context> make_context(const ContextOptions& options) {
  engine::ContextCreateInfo info;
  info.enable_presentation = options.presentation;
  info.device_name = options.device_name;
  if (info.device_name.empty())
    if (const char* d = std::getenv("ARCHCOLLAGE_DEVICE"); d && *d) info.device_name = d;
#ifndef NDEBUG
  info.enable_validation = true;
#endif
  if (const char* v = std::getenv("ARCHCOLLAGE_VALIDATION"); v && *v) info.enable_validation = std::string(v) != "0";
  info.on_validation_message = [](const std::string& m) { std::cerr << "vulkan validation: " << m << "\n"; };
  return std::make_unique<engine::Context>(info);
}

int finish_with_validation(const engine::Context& context, int code) {
  if (context.validation_enabled() && context.validation_message_count() > 0) {
    std::cerr << "archcollage: " << context.validation_message_count() << " Vulkan validation messages (see above)\n";
    return 3;
  }
  return code;
}

engine::ViewPreset parse_view(const std::string& option, const std::string& text) {
  using V = engine::ViewPreset;
  static const std::pair<const char*, V> names[] = {{"iso", V::Iso},     {"front", V::Front}, {"back", V::Back},
                                                    {"left", V::Left},   {"right", V::Right}, {"top", V::Top},
                                                    {"bottom", V::Bottom}};
  for (const auto& [name, v] : names)
    if (text == name) return v;
  throw UsageError("--" + option + ": '" + text + "' is not a view (iso, front, back, left, right, top, bottom)");
}

}  // namespace app

namespace app {

ThumbnailMaker::ThumbnailMaker(engine::Context& context, std::uint32_t width, std::uint32_t height)
    : context_(context), target_(context, {.width = width, .height = height}) {}

std::vector<std::uint8_t> ThumbnailMaker::operator()(const tools::PolygonMesh& mesh) {
  const engine::GpuMesh gpu(context_, to_mesh_data(mesh));
  engine::Scene scene;
  engine::DrawItem item;
  item.mesh = &gpu;
  scene.items.push_back(item);
  scene.grid.visible = false;
  engine::Camera camera;
  camera.set_preset(engine::ViewPreset::Iso);
  const auto extent = target_.extent();
  camera.frame(scene.bounds(), float(extent.width) / float(extent.height));
  target_.render(scene, camera);
  return engine::encode_png(target_.read_pixels());
}

}  // namespace app
