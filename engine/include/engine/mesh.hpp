// Triangle meshes: CPU-side MeshData and the uploaded GpuMesh.
#pragma once

#include "engine/buffer.hpp"
#include "engine/camera.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace engine {

/// Vertex layout shared by every mesh pipeline (48 bytes).
struct Vertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec4 colour{1.0f};  ///< multiplied with the draw item's colour (and texture)
  glm::vec2 uv{0.0f};
};
static_assert(sizeof(Vertex) == 48);

struct MeshData {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;       ///< triangle list
  std::vector<uint32_t> edge_indices;  ///< optional line list for the wireframe overlay (e.g. polygon outlines
                                       ///< without triangulation diagonals); empty: triangle edges are drawn
};

/// Axis-aligned box that makes flat-shaded normals for a simple closed box (24 vertices).
MeshData make_box(glm::vec3 min, glm::vec3 max, glm::vec4 colour = glm::vec4(1.0f));
/// UV sphere with smooth normals; about 2*rings*segments triangles.
MeshData make_sphere(glm::vec3 centre, float radius, uint32_t rings, uint32_t segments,
                     glm::vec4 colour = glm::vec4(1.0f));

/// When some vertex normals are zero or not finite (imported models without normals), a
/// copy of the vertices where those get the area-weighted normal of their triangles
/// (or +y when all of those are degenerate); empty when every normal is usable.
std::vector<Vertex> with_usable_normals(const MeshData& data);

/// Vertex, index and (optional) edge buffers of one mesh on the GPU.
/// Unusable normals are repaired with with_usable_normals().
/// \throw std::invalid_argument when the mesh has no triangles, an index is out of range,
///        or a position is not finite (the message says which).
class GpuMesh {
 public:
  GpuMesh(const Context& context, const MeshData& data);

  VkBuffer vertex_buffer() const { return vertices_.handle(); }
  VkBuffer index_buffer() const { return indices_.handle(); }
  VkBuffer edge_buffer() const { return edges_.handle(); }
  uint32_t index_count() const { return index_count_; }
  uint32_t edge_index_count() const { return edge_index_count_; }
  uint32_t triangle_count() const { return index_count_ / 3; }
  /// Bounds of the vertex positions in model space.
  const Bounds& bounds() const { return bounds_; }
  /// Vertex positions in model space, kept on the CPU: the back-to-front style needs each
  /// element's exact nearest point (its bounding box would misorder rotated or round parts).
  const std::vector<glm::vec3>& positions() const { return positions_; }

 private:
  Buffer vertices_;
  Buffer indices_;
  Buffer edges_;
  uint32_t index_count_ = 0;
  uint32_t edge_index_count_ = 0;
  Bounds bounds_;
  std::vector<glm::vec3> positions_;
};

}  // namespace engine
