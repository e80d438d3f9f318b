// A plane placed in a box by fractions (box_cut_plane): the point, normal and
// rectangle worked out by hand for each axis, the lean's angle, and the
// rectangle's corners (through plane_outline) at the fractions of the box.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "expect_vec3.hpp"
#include "tools/box_cut.hpp"
#include "tools/plane_outline.hpp"

using testvec::expect_near;
using tools::Aabb;
using tools::BoxCut;
using tools::Vec3;

namespace {

Aabb box() {
  Aabb b;
  b.extend(Vec3(0, 0, 0));
  b.extend(Vec3(4, 2, 6));
  return b;
}

}  // namespace

TEST(BoxCut, InfinitePlaneAcrossEachAxis) {
  for (int axis = 0; axis < 3; ++axis) {
    const tools::CutPlane p = tools::box_cut_plane(box(), BoxCut{.axis = axis, .position = 0.25});
    Vec3 want_point(2, 1, 3), want_normal(0.0);
    want_point[axis] = 0.25 * Vec3(4, 2, 6)[axis];
    want_normal[axis] = 1.0;
    expect_near(p.point, want_point);
    expect_near(p.normal, want_normal);
    EXPECT_FALSE(p.rectangle);
  }
}

TEST(BoxCut, RectangleCornersAreAtTheFractionsOfTheBox) {
  // A level cut halfway up, its rectangle centred at x = 1/4, z = 1/2 of the
  // box, half extents 1/4 of x (1) and 1/10 of z (0.6): x in [0, 2], z in [2.4, 3.6].
  const BoxCut level{.axis = 1, .position = 0.5, .bounded = true, .centre = {0.25, 0.5}, .half_extent = {0.25, 0.1}};
  const tools::CutPlane p = tools::box_cut_plane(box(), level);
  expect_near(p.point, {1, 1, 3});
  ASSERT_TRUE(p.rectangle);
  EXPECT_NEAR(p.rectangle->half_width, 1.0, 1e-12);
  EXPECT_NEAR(p.rectangle->half_height, 0.6, 1e-12);
  for (const Vec3& c : tools::plane_outline(p, box())) {
    EXPECT_NEAR(c.y, 1.0, 1e-12);
    EXPECT_NEAR(std::abs(c.x - 1.0), 1.0, 1e-12);
    EXPECT_NEAR(std::abs(c.z - 3.0), 0.6, 1e-12);
  }
  // Upright across x: width along y, height along z.
  const BoxCut upright{.axis = 0, .position = 1.0, .bounded = true, .centre = {0.5, 0.5}, .half_extent = {0.5, 0.5}};
  for (const Vec3& c : tools::plane_outline(tools::box_cut_plane(box(), upright), box())) {
    EXPECT_NEAR(c.x, 4.0, 1e-12);
    EXPECT_NEAR(std::abs(c.y - 1.0), 1.0, 1e-12);
    EXPECT_NEAR(std::abs(c.z - 3.0), 3.0, 1e-12);
  }
}

TEST(BoxCut, TiltLeansTheNormalAndTheRectangleAboutTheFirstOtherAxis) {
  // A level cut leaning 30 degrees about x: the normal stays across x, at
  // 30 degrees from +y; the rectangle's up stays in the plane.
  const BoxCut cut{.axis = 1, .position = 0.5, .bounded = true, .tilt_degrees = 30.0};
  const tools::CutPlane p = tools::box_cut_plane(box(), cut);
  EXPECT_NEAR(p.normal.x, 0.0, 1e-12);
  EXPECT_NEAR(glm::dot(p.normal, Vec3(0, 1, 0)), std::cos(std::numbers::pi / 6.0), 1e-12);
  EXPECT_NEAR(glm::length(p.normal), 1.0, 1e-12);
  ASSERT_TRUE(p.rectangle);
  EXPECT_NEAR(glm::dot(p.rectangle->up, p.normal), 0.0, 1e-12);
  EXPECT_NEAR(p.rectangle->up.x, 0.0, 1e-12);
}

TEST(BoxCut, BadInputIsRefused) {
  EXPECT_THROW((void)tools::box_cut_plane(box(), BoxCut{.axis = 3}), std::invalid_argument);
  EXPECT_THROW((void)tools::box_cut_plane(Aabb{}, BoxCut{}), std::invalid_argument);
}
