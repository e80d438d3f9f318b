// Bezier patch deformation of a flat face (section 3.3.3 of Yang & Tsai).
//
// The face the user picks stands for its planar region (all edge-connected
// faces of its plane). The region is re-meshed as a uniform grid over a patch
// whose boundary is the region's own outline, so the outline stays exactly
// where it is and the component stays watertight; the four central control
// points of a bicubic Bezier net push the inside of the patch around.
//
// Construction of the patch S(u,v), (u,v) in [0,1]^2:
//  1. The region's outer boundary loop (counter-clockwise about its normal)
//     is split at four corners into four chains C0..C3. Vertices where the
//     outline turns by less than collinear_tolerance_radians are not corners.
//     - Four turning vertices: they are the corners (the paper's case).
//     - Five to twelve: every choice of four is tried on a fixed 16 x 16
//       sample of its Coons patch (step 2); the one whose smallest cell is
//       largest wins (ties: the most even chains). This keeps L-, T- and
//       U-shaped faces from folding over, where evenly spread corners would.
//     - More (round shapes): among the vertices that turn most sharply (within
//       10 degrees of the fourth sharpest turn) the four that cut the
//       perimeter into the most even chains.
//     - Three (triangles): the three, plus the middle of the longest chain
//       (an existing collinear vertex near it when there is one, else a new
//       boundary vertex there).
//  2. Each chain is parametrised by arc length. The base surface is the Coons
//     patch of the chains: C0 at v=0 (u running corner 0 -> 1), C1 at u=1,
//     C2 at v=1 and C3 at u=0 (the last two traversed backwards), minus the
//     bilinear interpolant of the corners. It lies in the face's plane and
//     reproduces the outline exactly.
//  3. The deformation adds a Bezier displacement field:
//        S(u,v) = Coons(u,v) + sum_ij B_i(u) B_j(v) offset_ij
//     with cubic Bernstein B_i. Only the four central offsets (i, j in {1,2})
//     may be non-zero, so the displacement vanishes on the boundary.
//  For a four-sided face the chains are straight, the Coons patch is the
//  bilinear map of the corners, and S is exactly the bicubic Bezier patch
//  whose net has the corners at the corners, the edge points at thirds of the
//  edges, the central points bilinearly interpolated, plus the offsets: the
//  paper's initial patch (DeformResult::initial_patch) and its deformation.
//
// The grid is N x M cells at u = i/N, v = j/M. Grid points on the boundary
// lie on the outline; the outline's own vertices between them are kept (so
// boundary cells may have more than four corners), and every new boundary
// point is also inserted into the faces on the other side of the outline's
// edges, so there are no T-junctions and no new boundary edges.
#pragma once

#include <array>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "tools/planar_regions.hpp"
#include "tools/polygon_mesh.hpp"

namespace tools {

/// Any reason a face cannot be deformed; what() says which face and why.
class DeformationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A 4x4 array indexed [i][j], i along u and j along v.
using ControlNet = std::array<std::array<Vec3, 4>, 4>;

/// The cubic Bernstein polynomials B_0..B_3 at t.
[[nodiscard]] std::array<double, 4> cubic_bernstein(double t);

/// Bicubic Bezier patch.
struct BezierPatch {
  ControlNet control{};
  [[nodiscard]] Vec3 evaluate(double u, double v) const;
};

/// Control points (i, j) of the net.
using ControlIndex = std::array<int, 2>;
/// The four central control points, the ones a deformation moves.
inline constexpr std::array<ControlIndex, 4> kCentralControlPoints{{{1, 1}, {1, 2}, {2, 1}, {2, 2}}};

/// A deformation as data, applied to the undeformed mesh each time, so the
/// resolution can change without loss, it can be undone (drop it) and it
/// survives moving the component (offsets are in the mesh's own coordinates).
struct BezierDeformation {
  using Index = PolygonMesh::Index;
  static constexpr Index kNone = ~Index(0);

  Index seed_face = kNone;  ///< the face the user picked
  /// The region's faces (ascending) when the deformation was made. When not
  /// empty, applying checks that the seed still grows into exactly these
  /// faces and refuses otherwise (the mesh changed underneath).
  std::vector<Index> region_faces;
  /// Corner vertices, counter-clockwise about the region normal, corner 0 at
  /// (u,v) = (0,0), 1 at (1,0), 2 at (1,1), 3 at (0,1). All kNone: chosen
  /// automatically (see the file comment), which is deterministic.
  std::array<Index, 4> corners{kNone, kNone, kNone, kNone};
  /// Offsets of the control points [i][j] in mesh coordinates. Only the four
  /// central ones may be non-zero (the boundary stays fixed).
  ControlNet offsets{};
  int resolution_u = 10;  ///< N, grid cells along u, in [1, kMaxBezierResolution]
  int resolution_v = 10;  ///< M, grid cells along v
  PlanarRegionOptions region_options;
  /// Boundary vertices turning by less than this are not corners.
  double collinear_tolerance_radians = 1e-3;
  /// The outline must lie within this fraction of its diameter of one plane.
  double flatness_tolerance = 1e-4;
};

inline constexpr int kMaxBezierResolution = 1024;

/// Adds `offset` to the listed control points (e.g. kCentralControlPoints).
/// \throw std::out_of_range for an index outside 0..3.
void offset_control_points(BezierDeformation& deformation, std::span<const ControlIndex> points, const Vec3& offset);

struct BezierDeformReport {
  using Index = PolygonMesh::Index;
  std::vector<Index> region_faces;  ///< ascending, as in the base mesh
  /// Corner vertices in the output mesh (base indices are kept; a corner
  /// made for a triangle is a new vertex).
  std::array<Index, 4> corners{};
  bool four_sided = false;  ///< the paper's case: the patch is exactly the Bezier patch
  bool added_corner = false;  ///< a triangle's fourth corner was made on its longest side
  std::size_t outline_vertices = 0;  ///< vertices of the region's outline in the base mesh
  int resolution_u = 0, resolution_v = 0;
  std::size_t new_vertices = 0;  ///< appended after the base vertices
  std::size_t patch_faces = 0;
  std::size_t neighbour_faces_split = 0;  ///< faces outside the region that got boundary vertices inserted
  /// Cells of the undeformed patch that fold over (non-positive area along the
  /// normal). 0 unless the outline is too contorted for any choice of
  /// corners (or the given corners are poor); the app may warn about it.
  std::size_t folded_cells = 0;
  /// Output faces [first_patch_face, face_count()) are the patch; the faces
  /// before it are the base faces outside the region, in their base order.
  Index first_patch_face = 0;
  double seconds = 0.0;  ///< wall time of apply (preparation included when it ran)
};

struct DeformResult {
  PolygonMesh mesh;
  BezierPatch initial_patch;  ///< fitted to the corners of the flat face
  BezierPatch patch;          ///< initial_patch with the offsets added
  /// Output vertex of grid point (i, j) at grid_vertices[j * (N + 1) + i].
  std::vector<PolygonMesh::Index> grid_vertices;
  BezierDeformReport report;
};

/// The part of a deformation that does not depend on the offsets: the region,
/// its corners and chains, the undeformed grid and the output mesh around it.
/// Build it once per (base, region, resolution) and call apply() for every
/// control-point move. It copies what it needs; `base` may go away.
class PreparedBezierDeformation {
 public:
  using Index = PolygonMesh::Index;

  /// \throw DeformationError when the face cannot be deformed: seed out of
  ///   range or degenerate; its region has holes, touches itself, is not
  ///   flat, has a zero-length or untraceable boundary, or no longer matches
  ///   deformation.region_faces; the corners given are not on the outline in
  ///   counter-clockwise order; the resolution is outside [1, kMaxBezierResolution].
  PreparedBezierDeformation(const PolygonMesh& base, const BezierDeformation& deformation);

  /// The deformed mesh for these offsets. O(output size).
  /// \throw DeformationError for a non-zero boundary offset or a non-finite one.
  [[nodiscard]] DeformResult apply(const ControlNet& offsets) const&;
  /// The same, reusing this object's mesh instead of copying it.
  [[nodiscard]] DeformResult apply(const ControlNet& offsets) &&;

  /// The surface S(u,v) for these offsets (see the file comment). Points of the
  /// outline come out exactly only at grid parameters; elsewhere the Coons
  /// term uses the chains' arc-length parametrisation. \pre u, v in [0, 1]
  [[nodiscard]] Vec3 evaluate(double u, double v, const ControlNet& offsets) const;

  [[nodiscard]] const BezierPatch& initial_patch() const { return initial_patch_; }
  [[nodiscard]] const BezierDeformReport& report() const { return report_; }

 private:
  struct Chain {
    std::vector<Vec3> points;     // outline points from one corner to the next
    std::vector<double> lengths;  // cumulative arc length at each point
    [[nodiscard]] Vec3 at(double t) const;  // t in [0,1] by arc length
  };

  [[nodiscard]] DeformResult deform(PolygonMesh mesh, const ControlNet& offsets) const;

  // The constructor's steps, in the order it takes them; the types they
  // hand on are defined with them in bezier_patch.cpp.
  struct Outline;     // the seed's planar region and its outline, measured
  struct Corners;     // the patch's four corners on the outline
  struct Grid;        // the grid points merged into the outline's four chains
  struct Insertions;  // outline vertices the faces beyond the outline get
  static Outline trace_outline(const PolygonMesh& base, const BezierDeformation& d);
  static Corners choose_patch_corners(const PolygonMesh& base, const BezierDeformation& d, const Outline& outline,
                                      Index& next_vertex);
  static void corners_of_triangle(const PolygonMesh& base, const Outline& outline, Corners& corners,
                                  Index& next_vertex);
  Grid place_grid_on_outline(const Corners& corners, Index& next_vertex);
  std::vector<Vec3> grid_positions(const PolygonMesh& base, const Grid& grid, Index& next_vertex);
  void prepare_bases_and_initial_patch();
  static Insertions insertions_along(const Grid& grid);
  void add_faces_outside_region(const PolygonMesh& base, const Outline& outline, const std::vector<Vec3>& positions,
                                const Insertions& insertions, std::vector<Vec2>& uvs);
  void add_patch_cells(const PolygonMesh& base, Index seed, const Outline& outline, const Grid& grid,
                       const std::vector<Vec3>& positions, std::vector<Vec2>& uvs);

  std::array<Chain, 4> chains_;
  std::array<Vec3, 4> corner_positions_{};
  BezierPatch initial_patch_;
  int n_ = 0, m_ = 0;
  PolygonMesh mesh_;                    // output with the patch undeformed
  std::vector<Index> grid_vertices_;    // (N+1)(M+1), row-major in j
  std::vector<double> basis_u_, basis_v_;  // B_1, B_2 at each grid column / row
  BezierDeformReport report_;
};

/// Makes a deformation of the face the user picked: records the seed, its
/// region's faces and the corners that would be chosen, with zero offsets.
/// \throw DeformationError as PreparedBezierDeformation does.
[[nodiscard]] BezierDeformation make_bezier_deformation(const PolygonMesh& base, PolygonMesh::Index face,
                                                        int resolution_u = 10, int resolution_v = 10);

/// Applies a deformation to the undeformed mesh: prepares and applies in one go.
/// \throw DeformationError as PreparedBezierDeformation and apply() do.
[[nodiscard]] DeformResult apply_bezier_deformation(const PolygonMesh& base, const BezierDeformation& deformation);

}  // namespace tools
