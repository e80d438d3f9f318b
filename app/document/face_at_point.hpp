// Picking a face by a point on it, for commands that name faces by position
// (--face-at x,y,z): face indices change with every edit, positions do not.
#pragma once

#include "tools/polygon_mesh.hpp"

namespace app {

struct FaceAtPoint {
  tools::PolygonMesh::Index face = 0;
  double distance = 0.0;  ///< from the point to the face
};

/// The face nearest to `point` (exact point-to-triangle distance over the
/// faces' triangulation). \throw std::invalid_argument for a mesh without faces.
[[nodiscard]] FaceAtPoint face_at_point(const tools::PolygonMesh& mesh, const tools::Vec3& point);

}  // namespace app
