// Cutting a model in two with a plane, and patching the holes the cut opens
// (paper, section 3.2.1: "slice a model by a size-adjustable plane ... the
// resulting holes are automatically patched with polygons").
//
// Faces that straddle the plane are split; every closed intersection loop
// the cut makes (for a bounded plane, those wholly inside its rectangle) is
// capped with flat polygons on both sides, so each cap can later serve as an
// attachable face for snapping. The plane and its axes: cut_plane.hpp.
#pragma once

#include <cstdint>
#include <vector>

#include "tools/cut_plane.hpp"
#include "tools/polygon_mesh.hpp"

namespace tools {

struct CutOptions {
  /// Vertices closer to the plane than this fraction of the mesh's bounding-box
  /// diagonal count as lying on it and are moved onto it (so no sliver faces
  /// thinner than this are made, and coplanar faces are recognised).
  double plane_tolerance = 1e-10;
  /// Open chains whose ends lie closer than this fraction of the bounding-box
  /// diagonal (to each other or to their own start) are joined, and the loops
  /// that closes are capped (the bridge is a cap edge no wall shares: a gap
  /// of at most this width stays). 0 disables joining.
  double gap_tolerance = 1e-6;
  /// Which input faces are caps from an earlier cut (size face_count(), or
  /// null). Carried into CutResult::front_is_cap/back_is_cap, so caps stay
  /// caps when a piece is cut again.
  const std::vector<bool>* input_is_cap = nullptr;
  /// Count boundary edges of the input and both outputs for the report. Costs
  /// an edge hash over the whole mesh; switch off where only the meshes matter.
  bool count_boundary_edges = true;
};

/// A chain of cut edges that does not close (open or non-manifold input).
/// Both parts are cut along it, neither is capped there. Listed once, in the
/// direction the front part's cap would run.
struct OpenChain {
  std::vector<Vec3> points;        ///< in order along the chain
  double length = 0.0;             ///< along the chain
  double gap = 0.0;                ///< distance between its two ends
};

struct CutReport {
  // Intersection curves: connected sets of cut edges (a loop for closed input).
  std::size_t loops_cut = 0;             ///< cut (inside the rectangle, or all for an infinite plane)
  std::size_t loops_skipped = 0;         ///< crossing the rectangle's border: left uncut
  std::size_t loops_outside = 0;         ///< wholly outside the rectangle: left uncut
  std::size_t loops_not_separating = 0;  ///< inside, but cutting there separates nothing (e.g. one arm of a ring): left uncut
  std::size_t loops_capped = 0;          ///< closed loops patched (each gives both parts a cap)
  std::size_t caps_front = 0, caps_back = 0;            ///< cap regions (polygons, with holes where nested)
  std::size_t cap_faces_front = 0, cap_faces_back = 0;  ///< faces those caps are stored as
  std::vector<OpenChain> open_chains;                   ///< cut but could not be capped
  std::size_t gaps_bridged = 0;  ///< chain ends joined across a gap (CutOptions::gap_tolerance)
  std::size_t cap_crossings = 0;  ///< points where cap loops cross each other (self-intersecting input)
  /// Loop points that coincide with another loop's point or lie on its edge
  /// (unwelded or self-touching input). Caps there may not share the walls'
  /// vertices exactly, leaving hairline gaps.
  std::size_t cap_touching_points = 0;
  std::size_t split_faces = 0;       ///< input faces split by the cut (bounded planes: only where they cut)
  std::size_t split_pieces = 0;      ///< the faces those became
  std::size_t snapped_vertices = 0;  ///< vertices within tolerance, moved onto the plane
  std::size_t in_plane_faces = 0;    ///< faces lying in the plane (see cut_by_plane)
  // Boundary edges (one face only); 0 for closed meshes. Not counted when
  // CutOptions::count_boundary_edges is false.
  std::size_t boundary_edges_before = 0;
  std::size_t front_boundary_edges_after = 0, back_boundary_edges_after = 0;
  // Milliseconds. The stages are timed for inputs of kTimedStagesMinFaces
  // faces or more: below that a clock reading (tens of nanoseconds on a
  // virtual machine) costs as much as a stage, and they stay 0. total_ms is
  // always measured.
  static constexpr std::size_t kTimedStagesMinFaces = 4096;
  double classify_ms = 0.0, split_ms = 0.0, cap_ms = 0.0, assemble_ms = 0.0, total_ms = 0.0;

  /// Adds another cut's counts, chains and times (several cuts summed, as
  /// segment_by_planes does per plane). Defined beside the fields, so a new
  /// field is summed where it is declared.
  CutReport& operator+=(const CutReport& other);
};

struct CutResult {
  static constexpr PolygonMesh::Index kCapFace = ~PolygonMesh::Index(0);

  PolygonMesh front;  ///< the side the normal points to
  PolygonMesh back;
  /// Per output face: the input face it came from, or kCapFace for a new cap.
  std::vector<PolygonMesh::Index> front_source_face, back_source_face;
  /// Per output face: whether it is a cap, of this cut or an earlier one.
  std::vector<bool> front_is_cap, back_is_cap;
  CutReport report;
};

/// Cuts `mesh` with `plane` into a front and a back mesh and caps the holes.
///
/// - Straddling faces are split; each cut edge gets exactly one new vertex,
///   keyed by the edge, so walls and caps share vertices and closed input
///   gives closed output. Split edges interpolate corner UVs. Caps continue
///   the walls' texture: plane coordinates at the walls' texture scale along
///   the cut, equal to a wall's UVs at one corner of each loop (a tiled
///   texture goes on at its scale; a palette, one texel per face, gives a cap
///   the plain colour of a wall it borders).
/// - Faces lying in the plane belong to neither cut interior: one whose normal
///   points against `plane.normal` goes to the front (it faces away from the
///   front part, as the front's cap would), otherwise to the back.
/// - Caps: an area is capped where the oriented loops wind around it
///   (nonzero winding). Loops whose bounding boxes overlap are triangulated
///   together by an exact-predicate constrained Delaunay triangulation; a
///   loop alone is its own cap once an exact test proves it simple (the
///   same result, without the triangulation), or simple but for the flaws
///   unwelded input leaves: corners at one place, or a corner a hair past its
///   neighbour where the loop runs straight back. That cap keeps every corner,
///   so it shares each wall edge exactly. For consistently
///   oriented input that is the even/odd nesting by 2D containment (a hole's
///   loop runs the other way); for overlapping parts it caps their union, and
///   caps always run against the walls they close. A cap region bounded by one
///   simple loop is stored as that loop, one n-gon; a region with holes (or
///   touching loops) as its triangles. Front caps face -normal, back caps
///   +normal (for outward-oriented input); they take the material of a face
///   they border. Front and back caps are mirror images of each other.
/// - Bounded plane: only curves wholly inside the rectangle are cut. The
///   surface region they cut off goes to its side; every region not bounded
///   by such a curve stays whole (faces not split) and goes with the side its
///   vertex centroid lies on (ties to the back). A curve crossing the border
///   (loops_skipped), wholly outside it (loops_outside) or inside but
///   separating nothing (loops_not_separating) is left uncut.
/// - Open, non-manifold or self-intersecting input is cut anyway; chains that
///   do not close are reported in CutReport::open_chains, never guessed at.
/// - Caps are laid out and textured in the plane's axes (plane_axes: for an
///   infinite plane, the default up of cut_plane.hpp).
///
/// Either output may be empty when the plane misses the model.
/// \pre plane.normal non-zero and finite; the rectangle (when given) has
///      positive finite half extents and an up direction not parallel to the
///      normal (plane_axes); the tolerances are finite and non-negative.
/// \throw std::invalid_argument on a bad plane, non-finite vertex coordinates,
///        a negative or non-finite tolerance, or an input_is_cap of the wrong size.
[[nodiscard]] CutResult cut_by_plane(const PolygonMesh& mesh, const CutPlane& plane, const CutOptions& options = {});

}  // namespace tools
