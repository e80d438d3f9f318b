// Global measures of a polygon mesh, used to check cuts and repairs.
#pragma once

#include "tools/polygon_mesh.hpp"

namespace tools {

/// Enclosed volume by the divergence theorem over fan-triangulated faces.
/// Positive for a closed, outward-oriented mesh; meaningless for open ones.
/// Sums relative to the bounding-box centre, so building models far from the
/// origin keep their precision (the result does not depend on that choice for
/// closed meshes). Faces are assumed planar (fan choice matters otherwise).
[[nodiscard]] double mesh_volume(const PolygonMesh& mesh);

/// Same, summed relative to `reference`.
[[nodiscard]] double mesh_volume(const PolygonMesh& mesh, const Vec3& reference);

/// Total area of all faces.
[[nodiscard]] double mesh_area(const PolygonMesh& mesh);

}  // namespace tools
