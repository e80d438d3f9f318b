// Where a part lands (find_landing, find_side_landing): checked on shapes
// whose faces are known by construction (boxes, stepped towers, a ring
// round a courtyard, a pitched roof).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "expect_vec3.hpp"
#include "mesh_corpus.hpp"
#include "tools/landing.hpp"

using tools::PolygonMesh;
using testvec::expect_near;
using tools::Vec3;

namespace {

// A gable: the triangle (0,0), (4,0), (2,1) in xy extruded along z from 0 to 6.
// Its roof slopes at 26.6 degrees, so no face looks up within 5 degrees.
PolygonMesh gable() {
  PolygonMesh m;
  for (double z : {0.0, 6.0}) {
    m.add_vertex({0, 0, z});
    m.add_vertex({4, 0, z});
    m.add_vertex({2, 1, z});
  }
  m.add_face({0, 2, 1});  // z = 0, facing -z
  m.add_face({3, 4, 5});  // z = 6, facing +z
  m.add_face({0, 1, 4, 3});  // floor, facing -y
  m.add_face({1, 2, 5, 4});  // right slope
  m.add_face({2, 0, 3, 5});  // left slope
  return m;
}

}  // namespace

TEST(Landing, BoxLandsOnTheMiddleOfTheFaceLookingThatWay) {
  const PolygonMesh box = testcorpus::box({0, 0, 0}, {2, 1, 4});
  const auto top = tools::find_landing(box, {0, 1, 0});
  ASSERT_TRUE(top);
  expect_near(top->point, {1, 1, 2});
  expect_near(top->normal, {0, 1, 0});
  const auto bottom = tools::find_landing(box, {0, -7, 0});  // the length does not matter
  ASSERT_TRUE(bottom);
  expect_near(bottom->point, {1, 0, 2});
  expect_near(bottom->normal, {0, -1, 0});
  // Within the tilt (atan 0.05 = 2.9 degrees) the -z face still counts.
  const auto back = tools::find_landing(box, {0, 0.05, -1});
  ASSERT_TRUE(back);
  expect_near(back->point, {1, 0.5, 0});
}

TEST(Landing, NoFaceLooksTheWayBeyondTheTilt) {
  const PolygonMesh box = testcorpus::box({0, 0, 0}, {2, 1, 4});
  // 10 degrees off +y: past the default 5, within a 12-degree allowance.
  const Vec3 dir(0, std::cos(10.0 * M_PI / 180.0), std::sin(10.0 * M_PI / 180.0));
  EXPECT_FALSE(tools::find_landing(box, dir));
  EXPECT_TRUE(tools::find_landing(box, dir, {.max_tilt_degrees = 12.0}));
  // A pitched roof has no face looking up; its floor still looks down.
  EXPECT_FALSE(tools::find_landing(gable(), {0, 1, 0}));
  const auto floor = tools::find_landing(gable(), {0, -1, 0});
  ASSERT_TRUE(floor);
  expect_near(floor->point, {2, 0, 3});
}

TEST(Landing, TheFaceMustBeAtTheMeshsExtreme) {
  // Two towers on a slab: tower A (x 0..2) is 7 high, B (x 4..6) 4 high. Both
  // tops and the slab's uncovered top look up; only A's top is outermost.
  const PolygonMesh m = testcorpus::voxel_mesh(testcorpus::two_towers(2, 6, 3, 2));
  const auto top = tools::find_landing(m, {0, 1, 0});
  ASSERT_TRUE(top);
  expect_near(top->point, {1, 7, 1});
  // Allowing half the height, B's top (3 below A's of 7) counts too; the
  // tops are equal in area, so either may win, never the slab (6 below).
  const auto lax = tools::find_landing(m, {0, 1, 0}, {.depth_fraction = 0.5});
  ASSERT_TRUE(lax);
  EXPECT_TRUE(std::abs(lax->point.y - 7) < 1e-12 || std::abs(lax->point.y - 4) < 1e-12) << lax->point.y;
}

TEST(Landing, RingRoundACourtyardLandsOnTheRingNotInTheHole) {
  // A 5 x 5 tower 6 high with a 3 x 3 shaft: its roof is a ring whose
  // centroid (2.5, 6, 2.5) lies over the shaft.
  const PolygonMesh m = testcorpus::voxel_mesh(testcorpus::tower_with_hole(5, 6));
  const auto top = tools::find_landing(m, {0, 1, 0});
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->point.y, 6.0, 1e-12);
  const double dx = top->point.x - 2.5, dz = top->point.z - 2.5;
  // On the ring (not over the shaft, |dx| or |dz| past 1.5) and on a cell
  // touching the shaft (nearest the centroid): within 1.5 + sqrt(2) of it.
  EXPECT_GE(std::max(std::abs(dx), std::abs(dz)), 1.5);
  EXPECT_LE(std::hypot(dx, dz), 1.5 + std::sqrt(2.0));
}

TEST(Landing, SideLandingIsTheLargestFaceLookingSideways) {
  // The +-x faces (1 x 4) are larger than the +-z faces (2 x 1); either x face may win.
  const PolygonMesh box = testcorpus::box({0, 0, 0}, {2, 1, 4});
  const auto side = tools::find_side_landing(box);
  ASSERT_TRUE(side);
  EXPECT_NEAR(std::abs(side->normal.x), 1.0, 1e-12);
  EXPECT_NEAR(side->point.x, side->normal.x > 0 ? 2.0 : 0.0, 1e-12);
  EXPECT_NEAR(side->point.y, 0.5, 1e-12);
  EXPECT_NEAR(side->point.z, 2.0, 1e-12);
  // A gable's only upright faces are its two triangular ends (+-z).
  const auto end = tools::find_side_landing(gable());
  ASSERT_TRUE(end);
  EXPECT_NEAR(std::abs(end->normal.z), 1.0, 1e-12);
  EXPECT_NEAR(end->point.y, 1.0 / 3.0, 1e-12);
}

TEST(Landing, ZeroDirectionIsRefused) {
  const PolygonMesh box = testcorpus::box({0, 0, 0}, {1, 1, 1});
  EXPECT_THROW((void)tools::find_landing(box, {0, 0, 0}), std::invalid_argument);
  EXPECT_THROW((void)tools::find_landing(box, {0, NAN, 0}), std::invalid_argument);
  EXPECT_FALSE(tools::find_landing(PolygonMesh(), {0, 1, 0}));
}
