// Where a part set onto (under, against) a building meets it: a point on
// the largest flat face that looks a given way and lies at the mesh's
// extreme that way. Adding a part to a composition puts the part's own
// landing on the master's, so those two faces are the ones held together.
#pragma once

#include <cstddef>
#include <optional>

#include "tools/polygon_mesh.hpp"

namespace tools {

struct Landing {
  Vec3 point{0.0};   ///< on the face (see find_landing)
  Vec3 normal{0.0};  ///< the face's unit normal
};

struct LandingOptions {
  /// A face counts as looking a way when its normal is within this angle of it.
  double max_tilt_degrees = 5.0;
  /// A face lies at the extreme along its normal when its centroid is no
  /// further behind the mesh's farthest vertex that way than this fraction
  /// of the mesh's depth that way (walls stand back behind towers and
  /// buttresses: the side landing wants more than a top's 2%).
  double depth_fraction = 0.02;
  /// Only the largest this many faces looking the way are tried (each test
  /// walks every vertex).
  std::size_t faces_tried = 32;
};

/// The landing of `mesh` looking along `direction`: its largest planar
/// region (find_planar_regions) whose normal is within
/// options.max_tilt_degrees of `direction` and that lies at the mesh's
/// extreme along that normal (options.depth_fraction). The point is the
/// region's centroid where that lies on the region, else (a ring's centroid
/// lies in its hole: a roof round a courtyard) the centroid of the region's
/// triangle nearest the region's centroid. Nothing when no such region is
/// among the options.faces_tried largest looking that way. O(faces +
/// corners + faces_tried * vertices).
/// \pre `direction` non-zero and finite (its length does not matter);
///      options.max_tilt_degrees in [0, 90), depth_fraction >= 0.
/// \throw std::invalid_argument on a zero or non-finite direction.
[[nodiscard]] std::optional<Landing> find_landing(const PolygonMesh& mesh, const Vec3& direction,
                                                  const LandingOptions& options = {});

/// As find_landing, for the largest region looking sideways: its normal
/// within options.max_tilt_degrees of level (of the xz plane), at the
/// mesh's extreme along its own normal. Nothing for a mesh without such a
/// region (or without faces); it throws nothing of its own.
[[nodiscard]] std::optional<Landing> find_side_landing(const PolygonMesh& mesh, const LandingOptions& options = {});

}  // namespace tools
