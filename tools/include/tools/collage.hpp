// 3D Collage (Gal, Sorkine, Popa, Sheffer and Cohen-Or, "3D Collage:
// Expressive Non-Realistic Modeling"): a target shape conveyed by library
// elements placed on it, applied to architecture.
//
// The pipeline, and what each stage reuses:
//
//   preprocess_element (per element, cacheable: encode/decode_collage_element)
//     samples, patches S_{r,p} with canonical frames and moment descriptors,
//     a local distance grid (for coverage) and an inside mask (for overlap).
//   build_library (per element set)      all patches in one k-NN index per frame mode.
//   prepare_target (per target)          samples, patches, the voxel field D_T.
//   match_target (per target x library x MatchOptions)
//     every target patch queries the index; each hit gives a candidate
//     placement (placement_from_frames), scored once: Q is kept as three
//     sums so that it can be re-evaluated for any alpha in O(1), and the
//     target samples it covers are kept as a bitset.
//   assemble_collage (per AssemblyParams; cheap, the interactive part)
//     the greedy of the paper's section 4 over the candidates, with the
//     size, visibility, overlap and proportion constraints.
//   recompute_region / swap_candidate     edits of a result.
//   finish_architectural (collage_finish.hpp)  snaps nearly touching elements.
//
// Definitions (the paper leaves them open; what is chosen here and why):
//  - Score. D_T is 1 on surface voxels (voxels the target's surface crosses),
//    g(d) = exp(-d^2 / (2 (0.01 mu)^2)) inside at depth d (mu: the largest
//    inside depth), f(x) = 1 - alpha x outside, where x is the distance to the
//    surface voxels IN UNITS OF THE TARGET'S BOUNDING-BOX DIAGONAL u: the
//    paper's "alpha = 0.6u" does not make 1 - alpha x dimensionless, while
//    alpha / u does, and then alpha reads as "f reaches 0 at 1/alpha
//    diagonals out". Q = <D_T, D_m> / A_T: D_m is the element's surface as an
//    area density (each of its score samples carries its share of the placed
//    area), not a 0/1 voxel indicator, so the sum does not depend on how
//    densely the element was sampled relative to the voxels; dividing by the
//    target's area A_T makes Q dimensionless and comparable across elements
//    and targets: an element covering the whole target surface exactly scores
//    1, an element on half of it 0.5, and protrusion lowers it.
//  - Coverage. A target coverage sample is covered by a placed element when
//    the element's surface is within coverage_distance (a fraction of u) of
//    it, measured in the element's own distance grid (so to within one cell
//    of that grid, PreprocessOptions::grid_resolution). Shares are of the
//    coverage samples, which are uniform in area: shares of surface area.
//  - Overlap. Volumes are on the target's voxel grid: the collage so far marks
//    the voxels whose centres lie inside a placed element (its inside mask);
//    a candidate's overlap is the share of its own inside voxels, mapped
//    through its placement, that land on marked voxels.
//  - Proportion. The element's placed oriented-box diagonal over the target's;
//    the constraint is |ratio / proportion - 1| <= tolerance, per element.
//  - Protrusion (report). The share of the placed elements' surface area
//    farther than coverage_distance outside the target's surface voxels.
//
// Determinism: every random choice comes from seeded generators
// (surface_sampling.hpp), the loops are serial or reduce in a fixed order,
// and ties sort by index, so the same inputs, options and seeds give
// bit-identical results on one machine.
//
// Threads: every function is reentrant; objects are not shared mutably.
// Long calls take a CollageControl to report progress and to be cancelled
// from another thread (then they throw CollageCancelled).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "tools/descriptor_index.hpp"
#include "tools/distance_field.hpp"
#include "tools/moment_descriptor.hpp"
#include "tools/oriented_box.hpp"
#include "tools/polygon_mesh.hpp"
#include "tools/transform.hpp"

namespace tools {

/// Every error of the collage functions: empty target, no elements, a target
/// with no surface, NaN coordinates, parameters out of range, bad bytes.
struct CollageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// Thrown when a CollageControl asked to stop.
struct CollageCancelled : CollageError {
  CollageCancelled() : CollageError("collage: cancelled") {}
};

struct CollageControl {
  /// Called now and then with the stage's name and its done fraction in
  /// [0, 1], on the calling thread; returning false cancels.
  std::function<bool(std::string_view stage, double fraction)> progress;
  /// Polled with the progress calls; true cancels.
  const std::atomic<bool>* cancel = nullptr;
};

// ---------------------------------------------------------------------------
// Pre-processing of one element (the paper's database pre-processing).

struct PreprocessOptions {
  std::size_t samples = 6000;          ///< uniform surface samples patches are cut from
  std::size_t patch_centres = 200;     ///< patch centres: the first samples (a uniform subset)
  /// Patch radii as fractions of R(S), the oriented bounding box's diagonal (paper: 0.05 to 0.2).
  std::vector<double> patch_radii{0.05, 0.1, 0.15, 0.2};
  std::size_t min_patch_points = 12;   ///< smaller patches are dropped (moments of order 7 need points)
  std::size_t score_samples = 1024;    ///< uniform samples standing for the surface in Q
  int grid_resolution = 40;            ///< local distance grid: voxels along the longest side
  std::uint64_t seed = 1;
  FrameTolerances tolerances;
};

/// One patch S_{r,p}: its canonical frame and raw (unweighted) moments.
struct PatchRecord {
  PatchFrame frame;
  Descriptor moments{};
  std::uint32_t centre = 0;   ///< index of the centre sample (< patch_centres)
  std::uint8_t radius = 0;    ///< index into patch_radii
};

/// Patches of a shape in both frame modes.
struct PatchSet {
  std::vector<PatchRecord> upright, free;
  [[nodiscard]] const std::vector<PatchRecord>& of(FrameMode mode) const { return mode == FrameMode::upright ? upright : free; }
};

/// Everything matching needs of one element, in the element's own frame. A
/// value type: encode_collage_element / decode_collage_element round-trip it.
struct CollageElement {
  PreprocessOptions options;      ///< as used
  OrientedBox box;                ///< oriented bounding box
  double diagonal = 0.0;          ///< R(S) = box.diagonal()
  Aabb bounds;                    ///< axis-aligned, local frame
  double area = 0.0;              ///< surface area
  std::vector<Vec3> patch_centres;  ///< positions of the centre samples
  std::vector<Vec3> score_samples;  ///< uniform, each standing for area / count
  PatchSet patches;
  VoxelGrid grid;                   ///< local grid around bounds
  std::vector<float> distance;      ///< per voxel: distance from its centre to the surface, local units
  std::vector<std::uint8_t> inside; ///< per voxel: 1 inside (six-ray vote)
  std::uint32_t inside_count = 0;
};

/// \throw CollageError for a mesh without faces of positive area, a non-finite
///        coordinate, or options out of range; CollageCancelled.
[[nodiscard]] CollageElement preprocess_element(const PolygonMesh& mesh, const PreprocessOptions& options = {},
                                                const CollageControl& control = {});

/// Version of the encoded form; decode refuses others.
inline constexpr std::uint16_t kCollageElementVersion = 1;
/// Little-endian bytes: "ACCOLE" magic, u16 version, then every field.
[[nodiscard]] std::vector<std::uint8_t> encode_collage_element(const CollageElement& element);
/// \throw CollageError naming what is wrong: truncated, bad magic, other
///        version, sizes that do not agree, non-finite values.
[[nodiscard]] CollageElement decode_collage_element(std::span<const std::uint8_t> bytes);

// ---------------------------------------------------------------------------
// The library: every element's patches in one index per frame mode.

struct LibraryOptions {
  IndexOptions index;               ///< see docs/collage.md for the measured choice
  DescriptorWeighting weighting = DescriptorWeighting::per_order;
};

struct CollageLibrary {
  struct Entry {
    std::uint32_t element = 0;
    std::uint32_t patch = 0;        ///< into the element's patches.of(mode)
  };
  LibraryOptions options;
  std::vector<CollageElement> elements;
  DescriptorIndex upright_index, free_index;
  std::vector<Entry> upright_entries, free_entries;  ///< parallel to the indexes' ids

  [[nodiscard]] const DescriptorIndex& index(FrameMode m) const { return m == FrameMode::upright ? upright_index : free_index; }
  [[nodiscard]] const std::vector<Entry>& entries(FrameMode m) const { return m == FrameMode::upright ? upright_entries : free_entries; }
};

/// \throw CollageError when there are no elements or the options are out of range.
[[nodiscard]] CollageLibrary build_library(std::vector<CollageElement> elements, const LibraryOptions& options = {});

// ---------------------------------------------------------------------------
// The target.

struct TargetOptions {
  std::size_t samples = 8000;          ///< samples patches are cut from
  std::size_t patch_centres = 300;     ///< the query points (candidate lists are per centre)
  std::vector<double> patch_radii{0.05, 0.1, 0.15, 0.2};  ///< fractions of R(T)
  std::size_t min_patch_points = 12;
  std::size_t coverage_samples = 2048; ///< what coverage shares count
  int field_resolution = 64;           ///< voxels along the field's longest side
  double field_margin = 0.15;          ///< field padding, fraction of u on each side
  std::uint64_t seed = 7;
  FrameTolerances tolerances;
};

struct CollageTarget {
  TargetOptions options;
  Aabb bounds;
  double diagonal = 0.0;        ///< u: bounding-box diagonal (score and distance units)
  double box_diagonal = 0.0;    ///< R(T): oriented bounding box diagonal (patch radii, proportions)
  double area = 0.0;
  double ground = 0.0;          ///< lowest y of the target
  std::vector<Vec3> patch_centres;
  std::vector<Vec3> surface_points;     ///< all patch samples (what refinement fits to)
  std::vector<Vec3> coverage_samples;
  PatchSet patches;
  // D_T (see collage.hpp's header comment)
  VoxelGrid grid;
  std::vector<float> signed_distance;  ///< world units; 0 on surface voxels, negative inside
  std::vector<std::uint8_t> surface;   ///< 1 on surface voxels
  double max_depth = 0.0;              ///< mu
  /// Per voxel, what the score reads: D for surface and inside voxels (0
  /// outside), and the outside distance in diagonals (-1 on surface and inside voxels).
  std::vector<float> inner_value, outside_x;
};

/// \throw CollageError for an empty target, one with no surface (no face of
///        positive area), a non-finite coordinate, options out of range; CollageCancelled.
[[nodiscard]] CollageTarget prepare_target(const PolygonMesh& target, const TargetOptions& options = {},
                                           const CollageControl& control = {});

/// D_T at a point for a given alpha (voxel lookup, as the score uses it).
[[nodiscard]] double biased_field(const CollageTarget& target, const Vec3& p, double alpha);

// ---------------------------------------------------------------------------
// Matching: candidate placements, scored.

struct MatchOptions {
  FrameMode mode = FrameMode::upright;
  std::size_t neighbours = 6;          ///< k of the k-NN query per target patch (and frame variant)
  double coverage_distance = 0.02;     ///< fraction of u
  /// Refinement (beyond the paper): a placement from two PCA frames is only
  /// as good as the two patches agree, and patches cut at different radii
  /// on target and element rarely cover the same region. The best
  /// `refine_per_origin` candidates of each target spot (by Q at
  /// refine_alpha) are fitted to the target's samples by a few rounds of
  /// trimmed closest-point alignment (upright: turn about +Y, uniform scale
  /// and translation, in closed form; free: scale and translation only, the
  /// frame's turn kept), then scored again. 0 turns it off.
  std::size_t refine_per_origin = 1;
  int refine_iterations = 8;
  double refine_alpha = 80.0;
  /// Elements that may be matched (indices into the library); empty: all.
  std::vector<std::uint32_t> elements;
  /// Threads scoring and refining candidates (the result does not depend on it); 0: hardware threads.
  unsigned threads = 0;
};

struct Candidate {
  std::uint32_t element = 0;
  std::uint32_t origin = 0;          ///< target patch centre whose query found it
  Transform transform;               ///< element frame -> target frame, uniform scale
  float descriptor_distance2 = 0.0f;
  // Q(alpha) = surface_term + outside_area - alpha * outside_moment (all over A_T).
  double surface_term = 0.0;         ///< D over surface and inside samples
  double outside_area = 0.0;         ///< area of outside samples
  double outside_moment = 0.0;       ///< area-weighted distance of outside samples, in units of u
  double protruding_area = 0.0;      ///< over A_T: outside farther than the coverage distance
  double placed_area = 0.0;          ///< over A_T
  double proportion = 0.0;           ///< placed R(element) / R(target)
  std::uint32_t covered_count = 0;   ///< coverage samples it covers

  [[nodiscard]] double score(double alpha) const { return surface_term + outside_area - alpha * outside_moment; }
};

struct CollageMatches {
  const CollageTarget* target = nullptr;    ///< must outlive the matches
  const CollageLibrary* library = nullptr;  ///< must outlive the matches
  MatchOptions options;
  std::vector<Candidate> candidates;
  std::size_t words = 0;                    ///< 64-bit words per candidate's coverage bitset
  std::vector<std::uint64_t> coverage;      ///< candidates.size() * words
  /// Candidate ids per target patch centre (the paper's per-point lists), in discovery order.
  std::vector<std::vector<std::uint32_t>> per_origin;
  std::size_t queries = 0;                  ///< k-NN queries made (frame variants included)
  std::size_t refined = 0;                  ///< candidates refined
  double seconds = 0.0;

  [[nodiscard]] std::span<const std::uint64_t> covered_bits(std::uint32_t candidate) const {
    return {coverage.data() + std::size_t(candidate) * words, words};
  }
};

/// One placement scored as match_target scores its candidates (element and
/// origin fields left 0), with the coverage bits when `covered` is given
/// (resized to the target's coverage sample count, 1 = covered).
/// \throw CollageError on a non-positive or non-uniform scale or a coverage distance out of (0, 0.5].
[[nodiscard]] Candidate score_placement(const CollageTarget& target, const CollageElement& element, const Transform& placement,
                                        double coverage_distance = 0.02, std::vector<std::uint8_t>* covered = nullptr);

/// \throw CollageError when target or library is empty, an element index is
///        out of range, or the options are; CollageCancelled.
[[nodiscard]] CollageMatches match_target(const CollageTarget& target, const CollageLibrary& library,
                                          const MatchOptions& options = {}, const CollageControl& control = {});

// ---------------------------------------------------------------------------
// Assembly (paper section 4) and its edits.

struct AssemblyParams {
  /// Protrusion penalty: f(x) = 1 - alpha x, x in diagonals; >= 0. The
  /// default makes f reach 0 at 1/80 of the diagonal, about one voxel of the
  /// default field: gentler values let oversized elements win (their extra
  /// area outweighs a thin protrusion; see docs/collage.md).
  double alpha = 80.0;
  double min_size = 0.03;         ///< size: share of the target a candidate covers, at least; [0, 1]
  double visibility = 0.35;       ///< M: share of a candidate's coverage already covered, at most; [0, 1]
  double overlap = 0.35;          ///< X: share of its volume inside the collage so far, at most; [0, 1]
  /// Proportion per element (index into the library; 0 or missing: unconstrained) ...
  std::vector<double> proportions;
  double proportion_tolerance = 0.25;  ///< ... epsilon, relative; >= 0
  double min_score = 0.0;         ///< candidates scoring less are never placed
  double target_coverage = 0.95;  ///< stop when this share is covered; (0, 1]
  std::size_t max_elements = 64;
};

struct PlacedElement {
  std::uint32_t element = 0;
  std::uint32_t candidate = 0;        ///< into CollageMatches::candidates
  Transform transform;
  double score = 0.0;                 ///< Q at the assembly's alpha
  double share = 0.0;                 ///< target share it covers
  double new_share = 0.0;             ///< of which not covered before it
  /// Candidate ids for the same target spot (its origin), best Q first, this one included.
  std::vector<std::uint32_t> alternatives;
  bool kept = false;                  ///< carried over by recompute_region
};

struct CollageTimes {
  double preprocess = 0.0, library = 0.0, target = 0.0, match = 0.0, assemble = 0.0, finish = 0.0;  ///< seconds
};

struct CollageResult {
  AssemblyParams params;
  std::vector<PlacedElement> placed;   ///< in placement order
  std::vector<std::uint8_t> covered;   ///< per target coverage sample
  double coverage = 0.0;               ///< share of the target covered
  double protrusion = 0.0;             ///< share of the placed surface protruding (collage.hpp header)
  std::size_t candidates_considered = 0;
  CollageTimes times;
};

/// \throw CollageError when the matches are empty or parameters out of range; CollageCancelled.
[[nodiscard]] CollageResult assemble_collage(const CollageMatches& matches, const AssemblyParams& params = {},
                                             const CollageControl& control = {});

/// A region of the target recomputed (paper section 4's controls).
struct RegionEdit {
  /// Target coverage samples of the region; empty: the whole target.
  std::vector<std::uint32_t> region;
  /// Elements allowed in the region (library indices); empty: all.
  std::vector<std::uint32_t> elements;
  AssemblyParams params;
  /// Placed elements (indices into previous.placed) kept as they are ...
  std::vector<std::uint32_t> keep;
  /// ... and removed, their candidates not placed again.
  std::vector<std::uint32_t> disregard;
};

/// Placed elements of `previous` outside the region (most of their coverage
/// outside it) or in `keep` stay; the others are removed and the region is
/// re-assembled from candidates found there, with the region's parameters,
/// the kept elements counting as covered area and occupied volume.
/// \throw CollageError on an index out of range or parameters out of range; CollageCancelled.
[[nodiscard]] CollageResult recompute_region(const CollageMatches& matches, const CollageResult& previous,
                                             const RegionEdit& edit, const CollageControl& control = {});

/// `previous` with placed element `placed` replaced by candidate `candidate`
/// (one of its alternatives, or any), constraints not checked; coverage and
/// protrusion recomputed. \throw CollageError on an index out of range.
[[nodiscard]] CollageResult swap_candidate(const CollageMatches& matches, const CollageResult& previous,
                                           std::size_t placed, std::uint32_t candidate);

/// Every placed element's transform and score as bytes, for comparing runs bit for bit.
[[nodiscard]] std::vector<std::uint8_t> encode_collage_result(const CollageResult& result);

// ---------------------------------------------------------------------------
// The whole pipeline in one call.

struct CollageOptions {
  PreprocessOptions preprocess;
  LibraryOptions library;
  TargetOptions target;
  MatchOptions match;
  AssemblyParams assembly;
};

/// preprocess_element on each element, build_library, prepare_target,
/// match_target and assemble_collage; the result's times hold each stage.
/// Placed elements' `element` indexes `elements`.
/// \throw CollageError as the stages; CollageCancelled.
[[nodiscard]] CollageResult make_collage(const PolygonMesh& target, std::span<const PolygonMesh> elements,
                                         const CollageOptions& options = {}, const CollageControl& control = {});

}  // namespace tools
