#include "engine/mesh.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace engine {

MeshData make_box(glm::vec3 lo, glm::vec3 hi, glm::vec4 colour) {
  MeshData mesh;
  // Each face: outward normal and its four corners counter-clockwise seen from outside.
  const struct Face {
    glm::vec3 normal;
    glm::vec3 c[4];
  } faces[6] = {
      {{1, 0, 0}, {{hi.x, lo.y, hi.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}}},
      {{-1, 0, 0}, {{lo.x, lo.y, lo.z}, {lo.x, lo.y, hi.z}, {lo.x, hi.y, hi.z}, {lo.x, hi.y, lo.z}}},
      {{0, 1, 0}, {{lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z}}},
      {{0, -1, 0}, {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, lo.y, hi.z}, {lo.x, lo.y, hi.z}}},
      {{0, 0, 1}, {{lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}}},
      {{0, 0, -1}, {{hi.x, lo.y, lo.z}, {lo.x, lo.y, lo.z}, {lo.x, hi.y, lo.z}, {hi.x, hi.y, lo.z}}},
  };
  const glm::vec2 uvs[4] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  for (const Face& f : faces) {
    const auto base = uint32_t(mesh.vertices.size());
    for (int i = 0; i < 4; ++i) mesh.vertices.push_back({f.c[i], f.normal, colour, uvs[i]});
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
    for (uint32_t i : {0u, 1u, 1u, 2u, 2u, 3u, 3u, 0u}) mesh.edge_indices.push_back(base + i);
  }
  return mesh;
}

MeshData make_sphere(glm::vec3 centre, float radius, uint32_t rings, uint32_t segments, glm::vec4 colour) {
  if (rings < 2 || segments < 3) throw std::invalid_argument("make_sphere: needs at least 2 rings and 3 segments");
  MeshData mesh;
  constexpr float pi = 3.14159265358979f;
  mesh.vertices.reserve(std::size_t(rings + 1) * (segments + 1));
  for (uint32_t r = 0; r <= rings; ++r) {
    const float theta = pi * float(r) / float(rings);
    for (uint32_t s = 0; s <= segments; ++s) {
      const float phi = 2.0f * pi * float(s) / float(segments);
      const glm::vec3 n{std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)};
      mesh.vertices.push_back({centre + n * radius, n, colour, {float(s) / segments, float(r) / rings}});
    }
  }
  mesh.indices.reserve(std::size_t(rings) * segments * 6);
  for (uint32_t r = 0; r < rings; ++r) {
    for (uint32_t s = 0; s < segments; ++s) {
      const uint32_t a = r * (segments + 1) + s, b = a + segments + 1;
      mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
  return mesh;
}

namespace {

bool usable(const glm::vec3& n) {
  const float len2 = glm::dot(n, n);
  return std::isfinite(len2) && len2 > 1e-12f;
}

}  // namespace

std::vector<Vertex> with_usable_normals(const MeshData& data) {
  bool all_usable = true;
  for (const Vertex& v : data.vertices) all_usable = all_usable && usable(v.normal);
  if (all_usable) return {};
  // Area-weighted face normals (the unnormalised cross product) of the triangles around each vertex.
  std::vector<glm::vec3> sum(data.vertices.size(), glm::vec3(0.0f));
  for (std::size_t t = 0; t + 2 < data.indices.size(); t += 3) {
    const uint32_t a = data.indices[t], b = data.indices[t + 1], c = data.indices[t + 2];
    const glm::vec3 face = glm::cross(data.vertices[b].position - data.vertices[a].position,
                                      data.vertices[c].position - data.vertices[a].position);
    sum[a] += face;
    sum[b] += face;
    sum[c] += face;
  }
  std::vector<Vertex> out = data.vertices;
  for (std::size_t i = 0; i < out.size(); ++i)
    if (!usable(out[i].normal)) out[i].normal = usable(sum[i]) ? glm::normalize(sum[i]) : glm::vec3(0.0f, 1.0f, 0.0f);
  return out;
}

GpuMesh::GpuMesh(const Context& context, const MeshData& data) {
  if (data.indices.empty() || data.indices.size() % 3 != 0)
    throw std::invalid_argument("engine::GpuMesh: the index list must hold a positive multiple of 3 indices (got " +
                                std::to_string(data.indices.size()) + ")");
  if (data.edge_indices.size() % 2 != 0)
    throw std::invalid_argument("engine::GpuMesh: the edge index list must hold pairs");
  const std::size_t n = data.vertices.size();
  for (const Vertex& v : data.vertices) {
    if (!std::isfinite(v.position.x) || !std::isfinite(v.position.y) || !std::isfinite(v.position.z))
      throw std::invalid_argument("engine::GpuMesh: vertex " + std::to_string(&v - data.vertices.data()) +
                                  " has a non-finite position");
    bounds_.extend(v.position);
  }
  positions_.reserve(n);
  for (const Vertex& v : data.vertices) positions_.push_back(v.position);
  for (const auto* list : {&data.indices, &data.edge_indices})
    for (uint32_t i : *list)
      if (i >= n)
        throw std::invalid_argument("engine::GpuMesh: index " + std::to_string(i) + " is out of range (" +
                                    std::to_string(n) + " vertices)");

  const std::vector<Vertex> repaired = with_usable_normals(data);
  const std::vector<Vertex>& vertices = repaired.empty() ? data.vertices : repaired;
  vertices_ = Buffer::with_data(context, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, vertices.data(), n * sizeof(Vertex));
  indices_ = Buffer::with_data(context, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, data.indices.data(),
                               data.indices.size() * sizeof(uint32_t));
  index_count_ = uint32_t(data.indices.size());
  if (!data.edge_indices.empty()) {
    edges_ = Buffer::with_data(context, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, data.edge_indices.data(),
                               data.edge_indices.size() * sizeof(uint32_t));
    edge_index_count_ = uint32_t(data.edge_indices.size());
  }
}

}  // namespace engine
