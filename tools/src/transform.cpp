#include "tools/transform.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace tools {

namespace {

bool is_identity_rotation(const Quat& q) {
  // q and -q are the same rotation.
  return std::abs(std::abs(q.w) - 1.0) <= 1e-14 && std::abs(q.x) + std::abs(q.y) + std::abs(q.z) <= 1e-14;
}

}  // namespace

bool Transform::has_uniform_scale() const {
  const double m = std::max({std::abs(scale.x), std::abs(scale.y), std::abs(scale.z)});
  return std::abs(scale.x - scale.y) <= 1e-12 * m && std::abs(scale.x - scale.z) <= 1e-12 * m;
}

Vec3 Transform::apply_normal(const Vec3& n) const {
  const Vec3 v = rotation * (n / scale);
  const double len = glm::length(v);
  return len > 0.0 && std::isfinite(len) ? v / len : Vec3(0.0);
}

double Transform::area_factor(const Vec3& local_normal) const {
  const double det = std::abs(scale.x * scale.y * scale.z);
  return det * glm::length(local_normal / scale);
}

glm::dmat3 Transform::linear() const {
  glm::dmat3 r = glm::mat3_cast(rotation);
  r[0] *= scale.x;
  r[1] *= scale.y;
  r[2] *= scale.z;
  return r;
}

glm::dmat4 Transform::matrix() const {
  glm::dmat4 m(linear());
  m[3] = glm::dvec4(translation, 1.0);
  return m;
}

void Transform::renormalize() { rotation = glm::normalize(rotation); }

Transform compose(const Transform& outer, const Transform& inner) {
  if (!outer.has_uniform_scale() && !is_identity_rotation(inner.rotation))
    throw std::invalid_argument(
        "compose: a per-axis scale followed by a rotation would shear; give the outer transform a uniform scale");
  Transform out;
  out.translation = outer.apply_point(inner.translation);
  if (outer.has_uniform_scale()) {
    // T_o R_o s T_i R_i S_i = T' (R_o R_i) (s S_i)
    out.rotation = glm::normalize(outer.rotation * inner.rotation);
    out.scale = outer.scale.x * inner.scale;
  } else {
    // Inner rotation is the identity: R_o S_o S_i.
    out.rotation = outer.rotation;
    out.scale = outer.scale * inner.scale;
  }
  return out;
}

Transform inverse(const Transform& t) {
  if (!(std::isfinite(t.scale.x) && std::isfinite(t.scale.y) && std::isfinite(t.scale.z)) || t.scale.x == 0.0 ||
      t.scale.y == 0.0 || t.scale.z == 0.0)
    throw std::invalid_argument("inverse: the transform's scale is zero or not finite");
  if (!t.has_uniform_scale() && !is_identity_rotation(t.rotation))
    throw std::invalid_argument(
        "inverse: a rotated per-axis scale has a sheared inverse; use apply_inverse_point/vector instead");
  Transform out;
  out.rotation = glm::conjugate(t.rotation);
  out.scale = 1.0 / t.scale;
  // p = t + R S q  =>  q = S^-1 R^-1 (p - t), which is R^-1 S^-1 (p - t) when
  // S is uniform and S^-1 (p - t) when R is the identity.
  out.translation = t.has_uniform_scale() ? -(out.rotation * (t.translation * out.scale)) : -(t.translation * out.scale);
  return out;
}

Quat rotation_between(const Vec3& from, const Vec3& to, const Vec3& preferred_axis) {
  const double c = glm::dot(from, to);
  const Vec3 axis = glm::cross(from, to);
  if (c > -1.0 + 1e-12) {
    // Half-angle form: q = (1 + c, from x to) normalised is the shortest arc,
    // exact for parallel vectors and well conditioned until near antiparallel.
    return glm::normalize(Quat(1.0 + c, axis.x, axis.y, axis.z));
  }
  // Antiparallel: half-turn about a perpendicular axis.
  Vec3 perp = preferred_axis - glm::dot(preferred_axis, from) * from;
  if (glm::length(perp) < 1e-9) {
    const Vec3 a = std::abs(from.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    perp = a - glm::dot(a, from) * from;
  }
  perp = glm::normalize(perp);
  return Quat(0.0, perp.x, perp.y, perp.z);
}

}  // namespace tools
