// Snapping a slave component onto its master through their attachable faces
// (section 3.3.2 of Yang & Tsai, Figures 7, 9 and 10).
//
// Phase 1 rotates the slave so its face normal N_a meets -N_b of the master
// (the shortest arc, axis N_a x -N_b) and translates it so the faces'
// area-weighted centroids coincide. Phase 2 turns it about the master normal
// so the faces' dominant edge directions agree. Optionally the slave is then
// scaled uniformly about the shared centroid to the master face's size.
// The whole change is one similarity applied in world space on top of the
// slave's transform, so a slave with per-axis scale keeps it.
//
// Dominant direction of a face (phase 2). Edge directions are lines (modulo
// 180 degrees); a face whose edges repeat under a turn of 360/k degrees (a
// rectangle: k = 4, a regular hexagon: k = 6, a regular n-gon: k = n or 2n)
// has a direction only modulo 360/k. For each even order k = 2, 4, ... up to
// max_symmetry_order, the edges' length-weighted histogram of k * angle (mod
// 360) is searched for a peak: three adjacent bins holding at least
// `peak_share` of the boundary length. The smallest such k is the face's
// symmetry order, and the direction is refined as the circular mean of the
// edges inside the peak. A 2:1 rectangle therefore has order 2 (long sides
// match long sides), a square or a near-square rectangle order 4. When no
// order has a clear peak (a blob, an irregular polygon) the major axis of the
// face's area second moments (PCA) is used, order 2; when that too is
// isotropic the face has no direction and phase 2 does nothing.
//
// Of the equivalent phase 2 rotations (the slave direction set d_s + 360/k_s
// onto the master's d_m + 360/k_m: multiples of 360/lcm(k_s, k_m) apart) the
// smallest is taken: the one nearest the slave's current orientation.
//
// Faces that do not correspond (a triangle onto a square) are aligned all the
// same; the FitScore says how well they agree (CGAL exact 2D booleans).
#pragma once

#include <optional>
#include <vector>

#include "tools/attachable_face.hpp"
#include "tools/transform.hpp"

namespace tools {

enum class AutoResize {
  off,
  /// Largest uniform scale that keeps the slave face's bounding rectangle inside
  /// the master's, both measured along the master's dominant direction: the
  /// faces' extents then match along one axis (both, for similar faces).
  fit_inside,
  /// Equal areas: scale sqrt(master area / slave area).
  match_area,
};

struct SnapOptions {
  bool align_edges = true;  ///< phase 2
  AutoResize auto_resize = AutoResize::fit_inside;
  /// FitScore (exact booleans: tens to hundreds of microseconds); its fields are NaN when off.
  bool compute_fit = true;

  int histogram_bins = 72;
  double peak_share = 0.6;
  int max_symmetry_order = 64;
  /// PCA's major axis counts only if (l1 - l2) / (l1 + l2) of the second moments exceeds this.
  double min_anisotropy = 0.02;

  /// snap_while_dragging: snap only when the faces' centroids are closer than
  /// this fraction of the smaller face's diameter ...
  double drag_distance_fraction = 0.25;
  /// ... and the slave normal is within this angle of the reversed master normal.
  double drag_max_normal_angle_radians = 1.0471975511965976;  // 60 degrees
};

/// How a face's in-plane direction was found.
enum class DirectionSource { edge_histogram, pca, none };

struct FaceDirection {
  double angle = 0.0;  ///< radians in the face's 2D frame, meaningful modulo 2*pi/order
  int order = 2;       ///< symmetry order k (even)
  DirectionSource source = DirectionSource::none;
  double peak_share = 0.0;  ///< share of boundary length in the peak (histogram source)
};

/// Dominant edge direction of a planar polygon with holes given as 2D loops
/// (outer first). See the header comment. Loops with fewer than 3 vertices are ignored.
[[nodiscard]] FaceDirection dominant_direction(const std::vector<std::vector<Vec2>>& loops, const SnapOptions& options = {});

struct FitScore {
  /// Share of the master face's area that the snapped slave face covers, and
  /// the other way round; both 1 for identical faces. NaN when a boundary loop
  /// is not a simple polygon (the booleans need simple loops).
  double master_covered = 0.0;
  double slave_covered = 0.0;
  /// Length-weighted mean angle (radians) between each snapped slave boundary
  /// edge and the nearest direction of a master boundary edge: 0 when every
  /// slave edge parallels some master edge (a triangle on a square: 20 deg).
  double residual_angle = 0.0;
  /// Mean distance from the snapped slave's boundary vertices to the master's
  /// boundary, world units: 0 when the outlines coincide.
  double residual_offset = 0.0;
};

/// A face as it lies after the snap, world space.
struct SnappedFace {
  Vec3 normal{0.0};
  Vec3 centroid{0.0};
  double area = 0.0;
  std::vector<std::vector<Vec3>> boundary;  ///< outer first, then holes
  FaceDirection direction;                  ///< in the master face's 2D frame
};

struct SnapTimings {
  double find_faces_us = 0.0;  ///< ray casts and region growing
  double align_us = 0.0;       ///< both phases and resize
  double fit_us = 0.0;
  double total_us = 0.0;
};

struct SnapResult {
  Transform slave_transform;  ///< the slave's new placement
  /// The world-space similarity applied: slave_transform = compose(delta, old).
  Transform delta;
  Quat rotation{1, 0, 0, 0};       ///< phase 2 * phase 1 rotation (about the slave face centroid)
  Vec3 translation{0.0};           ///< slave face centroid's move
  double scale = 1.0;              ///< auto-resize factor
  double phase1_angle = 0.0;       ///< radians
  double phase2_angle = 0.0;       ///< radians, signed about the master normal
  AttachableFaces faces;           ///< as found, before the snap
  SnappedFace master_face, slave_face;
  FitScore fit;
  SnapTimings timings;
};

/// Snaps `slave` onto `master` at their current transforms.
/// \throw std::invalid_argument as find_attachable_faces, or when a face has zero area.
[[nodiscard]] SnapResult snap_faces(const SnapComponent& master, const SnapComponent& slave,
                                    const SnapOptions& options = {});

/// The alignment alone, for faces found elsewhere (e.g. picked by the user).
/// `slave_transform` is the slave's current transform (the delta is composed onto it).
[[nodiscard]] SnapResult snap_attachable_faces(const AttachableFaces& faces, const Transform& slave_transform,
                                               const SnapOptions& options = {});

struct DragSnap {
  SnapResult snap;
  /// World loops for highlighting: the master face and the slave face where it would land.
  std::vector<std::vector<Vec3>> master_outline, slave_outline;
};

/// Called on every mouse move while the user drags the slave: whether the
/// slave, at `tentative_slave_transform`, is held close enough to the master
/// to snap (see SnapOptions::drag_*), and if so where it would go. Nothing is
/// rebuilt: the cost is two ray casts, two region look-ups and the alignment.
/// Returns nothing (never throws) for a pose with no usable faces, e.g.
/// coinciding centroids.
[[nodiscard]] std::optional<DragSnap> snap_while_dragging(const SnapComponent& master, const SnapComponent& slave,
                                                          const Transform& tentative_slave_transform,
                                                          const SnapOptions& options = {});

}  // namespace tools
