// Patch frames and moment descriptors for partial matching (3D Collage,
// Gal et al., section 5).
//
// A patch is a set of surface samples (the samples of a shape inside a solid
// sphere). Its canonical frame comes from PCA: the centre of mass goes to the
// origin, the principal axes onto the coordinate axes in decreasing order of
// variance, and a uniform scale makes the largest principal component (the
// standard deviation along the first axis) 1. The descriptor is the vector of
// geometric moments M_pqr = mean over the samples of x^p y^q z^r in that
// frame, p + q + r <= 7: 120 numbers, the mean (not the paper's sum) so that
// patches sampled at different densities compare.
//
// Two kinds of frame:
//  - free (the paper's): the three PCA axes of the patch;
//  - upright (architecture): +Y stays the vertical canonical axis; the
//    horizontal axes come from 2D PCA of the patch projected on the ground
//    plane (x = major horizontal axis, z = x cross y), so placements built
//    from two upright frames only turn about +Y. The scale makes the largest
//    of the horizontal major and the vertical standard deviations 1.
//
// Sign ambiguity. PCA gives axes up to sign. The sign of each axis is taken
// so that the patch's third central moment along it (its skewness) is
// positive; the third axis is then the cross product of the first two (free
// frames) or of the major axis and +Y (upright frames), so every frame is a
// proper rotation and a placement never mirrors an element. Skewness is a
// polynomial of the points, so the choice is covariant under rigid motion and
// scale: the same patch moved gets the same canonical points. Where it is
// near zero (a symmetric patch) the sign is decided by noise; such patches
// are flagged, and the query side tries each proper variant the ambiguity
// allows (frame_variants): 180-degree turns about the canonical axes, and
// 90-degree turns about the third axis (free) or +Y (upright) when the two
// leading variances are nearly equal (a square patch, common on buildings).
// Storing variants on the query side only keeps the index one entry per patch.
//
// Magnitudes. In the canonical frame the coordinates are O(1) but x^7 ranges
// over thousands, so under the plain 2-norm (the paper's) the order 6 and 7
// moments dominate. DescriptorWeighting::per_order divides each order-n
// moment by sqrt((2n-1)!!), the RMS of x^n for a unit normal variable, and by
// the square root of the number of order-n monomials, so each order weighs
// about the same; see docs/collage.md for what that changes on the
// known-answer tests.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/mat3x3.hpp>

#include "tools/polygon_mesh.hpp"
#include "tools/transform.hpp"

namespace tools {

inline constexpr int kMomentOrder = 7;
/// Monomials x^p y^q z^r with p + q + r <= 7.
inline constexpr std::size_t kDescriptorSize = 120;
using Descriptor = std::array<float, kDescriptorSize>;

enum class FrameMode : std::uint8_t { upright = 0, free = 1 };
enum class DescriptorWeighting : std::uint8_t { plain = 0, per_order = 1 };

/// Which axis signs or in-plane orientations of a frame are not determined by the patch.
enum FrameAmbiguity : std::uint8_t {
  kAmbiguousNone = 0,
  kAmbiguousSign0 = 1,    ///< first axis' skewness near zero
  kAmbiguousSign1 = 2,    ///< second axis' skewness near zero (free frames)
  kAmbiguousSwap = 4,     ///< the two leading variances nearly equal
};

/// A canonical frame: canonical point = axes^T (p - centre) / scale.
struct PatchFrame {
  Vec3 centre{0.0};
  glm::dmat3 axes{1.0};   ///< columns: the canonical x, y, z axes in the shape's space; a proper rotation
  double scale = 1.0;     ///< length of the largest principal component (standard deviation), > 0
  std::uint8_t ambiguity = kAmbiguousNone;

  [[nodiscard]] Vec3 to_canonical(const Vec3& p) const;
  [[nodiscard]] Vec3 from_canonical(const Vec3& q) const;
};

struct FrameTolerances {
  /// |skewness| (third central moment over the cube of the standard deviation) below this: sign ambiguous.
  double min_skewness = 0.1;
  /// (l1 - l2) / (l1 + l2) of the two leading variances below this: orientation ambiguous.
  double min_anisotropy = 0.05;
};

/// The canonical frame of a patch. Returns false (frame untouched) for fewer
/// than 4 points or a patch with no extent (all points equal).
bool canonical_frame(std::span<const Vec3> points, FrameMode mode, PatchFrame& frame,
                     const FrameTolerances& tolerances = {});

/// The frames equal to `frame` up to what its ambiguity flags leave open:
/// `frame` itself first, then each proper turn the flags allow (at most 8 in all).
[[nodiscard]] std::vector<PatchFrame> frame_variants(const PatchFrame& frame, FrameMode mode);

/// The 120 moments of the points in the frame (mean, not sum), monomials
/// ordered by total degree, then by descending p, then by descending q.
[[nodiscard]] Descriptor moment_descriptor(std::span<const Vec3> points, const PatchFrame& frame);

/// The moments of the same points in `variant`, a frame that differs from
/// `base` by a turn that permutes the canonical axes with signs (as
/// frame_variants makes): computed from the moments alone, no points needed.
[[nodiscard]] Descriptor variant_moments(const Descriptor& moments, const PatchFrame& base, const PatchFrame& variant);

/// Multiplies each order's block by its weight (no-op for plain): the
/// descriptor the index stores and queries with.
void apply_weighting(Descriptor& descriptor, DescriptorWeighting weighting);

/// The similarity taking the element patch's frame onto the target patch's:
/// placement(p) = target.from_canonical(element.to_canonical(p)). Uniform scale
/// target.scale / element.scale; upright frames give a turn about +Y only.
[[nodiscard]] Transform placement_from_frames(const PatchFrame& element, const PatchFrame& target);

}  // namespace tools
