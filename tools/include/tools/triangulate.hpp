// Triangulation of a polygon mesh for rendering and for triangle-only formats.
//
// Each face is cut into exactly valence-2 triangles over its own corners (no
// new vertices), so PolygonMesh::triangle_count() triangles come out and
// every triangle knows its face. Triangles keep the face's winding.
//
// Per face: triangles as they are; quads split along the diagonal that keeps
// both halves facing the quad's normal (handles one reflex corner); larger
// convex faces fanned; other faces ear-clipped in the plane across which the
// Newell normal is largest. Ear clipping prefers clean ears, then accepts
// ears with touching or collinear vertices (zero-area triangles for repeated
// and collinear corners), and only when a polygon has no ear at all
// (self-intersecting) fans the rest and counts a fan fallback.
//
// Runs in O(corners) for triangles, quads and convex faces and O(n^2) per
// non-convex n-gon; scratch memory is reused across faces, so meshes of
// triangles and quads cause no allocation beyond the output.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "tools/polygon_mesh.hpp"

namespace tools {

struct Triangulation {
  /// Vertex indices of each triangle, wound like the face it came from.
  std::vector<std::array<std::uint32_t, 3>> triangles;
  /// Face each triangle came from (parallel to triangles).
  std::vector<std::uint32_t> triangle_face;
  /// Faces where ear clipping found no ear (self-intersecting outline) and
  /// the remaining polygon was fanned.
  std::size_t fan_fallbacks = 0;
  /// Faces with a zero Newell vector (no plane to work in), fanned.
  std::size_t degenerate_faces = 0;
};

/// Triangulates every face of the mesh. Never fails: any face of 3 or more
/// corners yields valence-2 triangles whatever its shape.
[[nodiscard]] Triangulation triangulate(const PolygonMesh& mesh);

}  // namespace tools
