#include <gtest/gtest.h>

#include <random>
#include <numbers>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "snap_meshes.hpp"
#include "tools/transform.hpp"

using tools::Quat;
using tools::Transform;
using tools::Vec3;
using tools::rotation_between;

namespace {

void expect_near(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

}  // namespace

TEST(Transform, OrderIsScaleThenRotateThenTranslate) {
  Transform t;
  t.scale = Vec3(2, 3, 4);
  t.rotation = glm::angleAxis(std::numbers::pi / 2, Vec3(0, 0, 1));  // x -> y
  t.translation = Vec3(10, 0, 0);
  // (1,1,1) -> scale (2,3,4) -> rotate about z (-3,2,4) -> translate (7,2,4)
  expect_near(t.apply_point(Vec3(1, 1, 1)), Vec3(7, 2, 4), 1e-12);
  const glm::dvec4 h = t.matrix() * glm::dvec4(1, 1, 1, 1);
  expect_near(Vec3(h), Vec3(7, 2, 4), 1e-12);
  expect_near(t.apply_inverse_point(Vec3(7, 2, 4)), Vec3(1, 1, 1), 1e-12);
}

TEST(Transform, NormalsStayPerpendicularUnderPerAxisScale) {
  std::mt19937 rng(7);
  Transform t;
  t.scale = Vec3(0.5, 3, 1.5);
  t.rotation = snaptest::random_rotation(rng);
  // The plane x + y + z = 0 contains these two directions; its normal is (1,1,1).
  const Vec3 a(1, -1, 0), b(0, 1, -1), n = glm::normalize(Vec3(1, 1, 1));
  const Vec3 wn = t.apply_normal(n);
  EXPECT_NEAR(glm::length(wn), 1.0, 1e-15);
  EXPECT_NEAR(glm::dot(wn, t.apply_vector(a)), 0.0, 1e-12);
  EXPECT_NEAR(glm::dot(wn, t.apply_vector(b)), 0.0, 1e-12);
  // Area factor: the parallelogram a x b maps to (La) x (Lb).
  const double before = glm::length(glm::cross(a, b));
  const double after = glm::length(glm::cross(t.apply_vector(a), t.apply_vector(b)));
  EXPECT_NEAR(t.area_factor(n) * before, after, 1e-12);
}

TEST(Transform, ComposeAndInverseMatchPointwise) {
  std::mt19937 rng(11);
  for (int i = 0; i < 50; ++i) {
    Transform outer = snaptest::random_rigid(rng, 5.0);
    outer.scale = Vec3(1.7);
    Transform inner = snaptest::random_rigid(rng, 5.0);
    inner.scale = Vec3(0.5, 2.0, 3.0);
    const Transform c = compose(outer, inner);
    const Transform inv = inverse(outer);
    const Vec3 p(0.3 * i, -1.0, 2.5);
    expect_near(c.apply_point(p), outer.apply_point(inner.apply_point(p)), 1e-11);
    expect_near(inv.apply_point(outer.apply_point(p)), p, 1e-11);
    expect_near(compose(inv, outer).apply_point(p), p, 1e-11);
  }
}

TEST(Transform, RefusesShearingProducts) {
  Transform stretched;
  stretched.scale = Vec3(1, 2, 1);
  stretched.rotation = glm::angleAxis(0.3, Vec3(1, 0, 0));
  const Transform rotated = Transform::from_rotation(glm::angleAxis(0.5, Vec3(0, 0, 1)));
  EXPECT_THROW((void)compose(stretched, rotated), std::invalid_argument);
  EXPECT_THROW((void)inverse(stretched), std::invalid_argument);
  EXPECT_NO_THROW((void)compose(rotated, stretched));
  Transform flat;
  flat.scale = Vec3(1, 0, 1);
  EXPECT_THROW((void)inverse(flat), std::invalid_argument);
}

TEST(Transform, RotationBetweenHandlesParallelAndAntiparallel) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (int i = 0; i < 100; ++i) {
    const Vec3 a = glm::normalize(Vec3(g(rng), g(rng), g(rng)));
    const Vec3 b = glm::normalize(Vec3(g(rng), g(rng), g(rng)));
    expect_near(rotation_between(a, b) * a, b, 1e-14);
    const Quat same = rotation_between(a, a);
    EXPECT_NEAR(std::abs(same.w), 1.0, 1e-15);
    const Quat flip = rotation_between(a, -a, b);
    expect_near(flip * a, -a, 1e-14);
    // The half-turn axis is perpendicular to a and as close to b as possible.
    const Vec3 axis(flip.x, flip.y, flip.z);
    EXPECT_NEAR(glm::dot(axis, a), 0.0, 1e-14);
    const Vec3 b_perp = glm::normalize(b - glm::dot(a, b) * a);
    EXPECT_NEAR(std::abs(glm::dot(axis, b_perp)), 1.0, 1e-12);
  }
}
