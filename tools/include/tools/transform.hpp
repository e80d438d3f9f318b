// Placement of a component in the world: translation, rotation and scale, no shear.
//
// The matrix is M = T * R * S: a local point is scaled per axis first, then
// rotated, then translated. Keeping the three factors apart (rather than a
// bare 4x4) is what lets snapping rotate about a face normal and rescale
// about a face centroid without the rounding drift of repeated matrix
// products, and what keeps normals exact (R * S^-1 n, no inverse-transpose).
//
// Per-axis scale does not compose with rotation into another T*R*S in
// general (R1*S1*R2*S2 shears), so compose() and inverse() require the
// factor that would shear to be uniform; apply_inverse_* always work.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "tools/polygon_mesh.hpp"

namespace tools {

using Quat = glm::dquat;

struct Transform {
  Vec3 translation{0.0};
  Quat rotation{1.0, 0.0, 0.0, 0.0};  ///< unit quaternion (w, x, y, z)
  Vec3 scale{1.0};                    ///< per-axis, each > 0

  /// Exact equality of the three factors (what undo/redo must restore).
  bool operator==(const Transform&) const = default;

  [[nodiscard]] static Transform identity() { return {}; }
  [[nodiscard]] static Transform from_translation(const Vec3& t) { return {t, Quat(1, 0, 0, 0), Vec3(1.0)}; }
  [[nodiscard]] static Transform from_rotation(const Quat& q) { return {Vec3(0.0), q, Vec3(1.0)}; }
  [[nodiscard]] static Transform from_uniform_scale(double s) { return {Vec3(0.0), Quat(1, 0, 0, 0), Vec3(s)}; }

  /// True when the scale is the same on every axis to a relative 1e-12.
  [[nodiscard]] bool has_uniform_scale() const;

  [[nodiscard]] Vec3 apply_point(const Vec3& p) const { return translation + rotation * (scale * p); }
  /// A direction or offset (no translation): R * S * v.
  [[nodiscard]] Vec3 apply_vector(const Vec3& v) const { return rotation * (scale * v); }
  /// A surface normal, returned unit length: normalize(R * S^-1 * n). (0,0,0) stays (0,0,0).
  [[nodiscard]] Vec3 apply_normal(const Vec3& n) const;

  [[nodiscard]] Vec3 apply_inverse_point(const Vec3& p) const { return (glm::conjugate(rotation) * (p - translation)) / scale; }
  [[nodiscard]] Vec3 apply_inverse_vector(const Vec3& v) const { return (glm::conjugate(rotation) * v) / scale; }

  /// Factor by which the transform multiplies the area of a planar patch with
  /// local unit normal n: |det(R S)| * |S^-1 n|.
  [[nodiscard]] double area_factor(const Vec3& local_normal) const;

  /// The 4x4 matrix T * R * S (column-major, glm convention).
  [[nodiscard]] glm::dmat4 matrix() const;
  /// The 3x3 linear part R * S.
  [[nodiscard]] glm::dmat3 linear() const;

  /// Normalises the rotation quaternion (call after accumulating many products).
  void renormalize();
};

/// `outer * inner`: applying the result equals applying inner, then outer.
/// \pre outer has uniform scale, or inner's rotation is the identity
///      (otherwise S_outer * R_inner shears).
/// \throw std::invalid_argument when the product is not a T*R*S transform.
[[nodiscard]] Transform compose(const Transform& outer, const Transform& inner);

/// The inverse transform. \pre uniform scale, or identity rotation.
/// \throw std::invalid_argument otherwise (use apply_inverse_* instead) or when a scale is 0 or not finite.
[[nodiscard]] Transform inverse(const Transform& t);

/// Rotation taking unit vector `from` onto unit vector `to` about their common
/// perpendicular (the shortest arc). For antiparallel vectors the arc is not
/// unique: the half-turn is taken about the axis perpendicular to `from` that
/// is closest to `preferred_axis` (any axis when that is parallel to `from`).
/// \pre from, to unit length.
[[nodiscard]] Quat rotation_between(const Vec3& from, const Vec3& to, const Vec3& preferred_axis = Vec3(0, 0, 1));

}  // namespace tools
