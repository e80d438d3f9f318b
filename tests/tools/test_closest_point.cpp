// The nearest point of a triangle (closest_point_on_triangle), of a segment,
// and the nearest face of a mesh (face_at_point): analytic cases for every
// Voronoi region, and a brute-force search over a dense sampling of the
// triangle for random ones.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "expect_vec3.hpp"
#include "mesh_corpus.hpp"
#include "tools/closest_point.hpp"

using tools::PolygonMesh;
using tools::Vec2;
using testvec::expect_near;
using tools::Vec3;

TEST(ClosestPoint, EveryRegionOfARightTriangle) {
  const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  auto q = [&](const Vec3& p) { return tools::closest_point_on_triangle(p, a, b, c); };
  expect_near(q({0.2, 0.3, 5}), {0.2, 0.3, 0});     // over the face: its foot
  expect_near(q({0.2, 0.3, -2}), {0.2, 0.3, 0});    // either side
  expect_near(q({-1, -1, 1}), a);                    // vertex regions
  expect_near(q({2, -1, 3}), b);
  expect_near(q({-0.5, 3, 0}), c);
  expect_near(q({0.5, -2, 0}), {0.5, 0, 0});         // edge ab
  expect_near(q({-2, 0.25, 1}), {0, 0.25, 0});       // edge ca
  expect_near(q({1, 1, 0}), {0.5, 0.5, 0});          // edge bc (the hypotenuse)
  expect_near(q({0.25, 0.25, 0}), {0.25, 0.25, 0});  // a point of the triangle is its own
}

TEST(ClosestPoint, DegenerateTrianglesAreTheirEdges) {
  // Collinear corners: the nearest point of the segment they span.
  expect_near(tools::closest_point_on_triangle({1.5, 1, 0}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0}), {1.5, 0, 0});
  expect_near(tools::closest_point_on_triangle({3, 1, 0}, {0, 0, 0}, {2, 0, 0}, {1, 0, 0}), {2, 0, 0});
  // Two corners at one place.
  expect_near(tools::closest_point_on_triangle({0.5, 1, 0}, {0, 0, 0}, {0, 0, 0}, {1, 0, 0}), {0.5, 0, 0});
  // All three at one place.
  expect_near(tools::closest_point_on_triangle({4, 5, 6}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}), {1, 1, 1});
  expect_near(tools::closest_point_on_segment({4, 5, 6}, {1, 1, 1}, {1, 1, 1}), {1, 1, 1});
}

TEST(ClosestPoint, RandomTrianglesMatchBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-2.0, 2.0);
  auto random_point = [&] { return Vec3(coord(rng), coord(rng), coord(rng)); };
  constexpr int kSteps = 200;  // samples on a barycentric grid of this many steps a side
  for (int trial = 0; trial < 60; ++trial) {
    const Vec3 a = random_point(), b = random_point(), c = random_point(), p = random_point();
    const Vec3 q = tools::closest_point_on_triangle(p, a, b, c);
    // q lies on the triangle: its barycentric coordinates are in [0, 1].
    const Vec3 n = glm::cross(b - a, c - a);
    const double area2 = glm::dot(n, n);
    const double u = glm::dot(glm::cross(q - a, c - a), n) / area2, v = glm::dot(glm::cross(b - a, q - a), n) / area2;
    EXPECT_NEAR(glm::dot(q - a, n) / std::sqrt(area2), 0.0, 1e-9);
    EXPECT_GE(u, -1e-9);
    EXPECT_GE(v, -1e-9);
    EXPECT_LE(u + v, 1.0 + 1e-9);
    // No sample of the triangle is nearer; the nearest sample is within the
    // grid's spacing of q's distance.
    double nearest_sample = 1e300;
    for (int i = 0; i <= kSteps; ++i)
      for (int j = 0; i + j <= kSteps; ++j) {
        const Vec3 s = a + (b - a) * (double(i) / kSteps) + (c - a) * (double(j) / kSteps);
        nearest_sample = std::min(nearest_sample, glm::distance(p, s));
      }
    const double spacing = std::max({glm::distance(a, b), glm::distance(b, c), glm::distance(c, a)}) / kSteps;
    const double d = glm::distance(p, q);
    EXPECT_LE(d, nearest_sample + 1e-12) << "trial " << trial;
    EXPECT_GE(d, nearest_sample - spacing) << "trial " << trial;
  }
}

TEST(FaceAtPoint, BoxFacesByAPointOffEach) {
  const PolygonMesh box = testcorpus::box({0, 0, 0}, {1, 1, 1});
  const Vec3 directions[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3& d : directions) {
    const tools::FaceAtPoint hit = tools::face_at_point(box, Vec3(0.5) + 2.5 * d);
    EXPECT_NEAR(hit.distance, 2.0, 1e-12);
    expect_near(glm::normalize(box.face_normal(hit.face)), d);
  }
  // A point on the box is at distance 0 from its face.
  const tools::FaceAtPoint on = tools::face_at_point(box, {0.3, 1.0, 0.6});
  EXPECT_NEAR(on.distance, 0.0, 1e-12);
  expect_near(glm::normalize(box.face_normal(on.face)), {0, 1, 0});
}

TEST(FaceAtPoint, NonConvexFaceIsMeasuredByItsOwnArea) {
  // An L-shaped prism 1 high: over the notch of the L, at (2, 1, 2), the
  // nearest of the solid is 1 away (the inner edges and walls), though the
  // top face's convex hull covers the point.
  const PolygonMesh l = testcorpus::prism({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}}, 1.0);
  const tools::FaceAtPoint hit = tools::face_at_point(l, {2, 1, 2});
  EXPECT_NEAR(hit.distance, 1.0, 1e-12);
  EXPECT_THROW((void)tools::face_at_point(PolygonMesh(), {0, 0, 0}), std::invalid_argument);
}
