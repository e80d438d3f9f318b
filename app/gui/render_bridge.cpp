#include "render_bridge.hpp"

#include <cstdlib>
#include <iostream>
#include <unordered_set>

#include "cli_args.hpp"
#include "tools/triangulate.hpp"

namespace app {

std::vector<MaterialBatch> to_material_batches(const tools::PolygonMesh& mesh,
                                              const std::optional<glm::vec4>& colour_override) {
  const tools::Triangulation tri = tools::triangulate(mesh);
  const auto& normals = mesh.face_normals();
  const bool uvs = mesh.has_uvs();
  const std::size_t material_count = colour_override ? 1 : mesh.materials().size();
  std::vector<MaterialBatch> batches(material_count);
  for (std::size_t m = 0; m < material_count; ++m) batches[m].material = static_cast<tools::PolygonMesh::Index>(m);
  // Where each face's first corner landed in its batch.
  std::vector<std::uint32_t> face_base(mesh.face_count());
  std::vector<std::unordered_set<std::uint64_t>> seen(material_count);

  // One vertex per face corner: flat shading needs the face's normal at each corner.
  for (tools::PolygonMesh::Index f = 0; f < mesh.face_count(); ++f) {
    const std::size_t m = colour_override ? 0 : mesh.face_material(f);
    engine::MeshData& data = batches[m].data;
    const auto verts = mesh.face(f);
    const std::size_t corner0 = mesh.first_corner(f);
    const glm::vec3 n(normals[f]);
    const glm::vec4 colour = colour_override ? *colour_override : mesh.materials()[m].base_color;
    const auto base = static_cast<std::uint32_t>(data.vertices.size());
    face_base[f] = base;
    for (std::size_t i = 0; i < verts.size(); ++i) {
      engine::Vertex v;
      v.position = glm::vec3(mesh.position(verts[i]));
      v.normal = n;
      v.colour = colour;
      // Mesh uvs follow the OpenGL/Assimp convention (v up from the image's
      // bottom); images are uploaded top row first, so v is flipped here.
      if (uvs) v.uv = glm::vec2(mesh.corner_uvs()[corner0 + i].x, 1.0 - mesh.corner_uvs()[corner0 + i].y);
      data.vertices.push_back(v);
    }
    // Polygon outlines (no triangulation diagonals), each undirected edge once per batch.
    for (std::size_t i = 0; i < verts.size(); ++i) {
      const std::size_t j = (i + 1) % verts.size();
      const std::uint64_t a = std::min(verts[i], verts[j]), b = std::max(verts[i], verts[j]);
      if (seen[m].insert((a << 32) | b).second) {
        data.edge_indices.push_back(base + static_cast<std::uint32_t>(i));
        data.edge_indices.push_back(base + static_cast<std::uint32_t>(j));
      }
    }
  }
  // Triangles name mesh vertices; map each back to its corner within its face.
  for (std::size_t t = 0; t < tri.triangles.size(); ++t) {
    const auto f = tri.triangle_face[t];
    const std::size_t m = colour_override ? 0 : mesh.face_material(f);
    const auto verts = mesh.face(f);
    for (std::uint32_t v : tri.triangles[t]) {
      std::uint32_t corner = 0;
      while (verts[corner] != v) ++corner;
      batches[m].data.indices.push_back(face_base[f] + corner);
    }
  }
  std::erase_if(batches, [](const MaterialBatch& b) { return b.data.indices.empty(); });
  return batches;
}

engine::MeshData to_mesh_data(const tools::PolygonMesh& mesh, const std::optional<glm::vec4>& colour_override) {
  engine::MeshData out;
  for (MaterialBatch& b : to_material_batches(mesh, colour_override)) {
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    out.vertices.insert(out.vertices.end(), b.data.vertices.begin(), b.data.vertices.end());
    for (auto i : b.data.indices) out.indices.push_back(base + i);
    for (auto i : b.data.edge_indices) out.edge_indices.push_back(base + i);
  }
  return out;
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
