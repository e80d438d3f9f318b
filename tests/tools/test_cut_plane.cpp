// A plane's axes (plane_axes) and its default up (default_plane_up): the
// rule's answers worked out by hand, the axes' orthonormality for random
// normals, and the cut's caps textured along those axes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "expect_vec3.hpp"
#include "mesh_corpus.hpp"
#include "tools/cut_by_plane.hpp"
#include "tools/cut_plane.hpp"

using tools::CutPlane;
using tools::CutRectangle;
using tools::PolygonMesh;
using tools::Vec2;
using testvec::expect_near;
using tools::Vec3;

TEST(CutPlane, DefaultUpIsWorldUpExceptOnLevelPlanes) {
  expect_near(tools::default_plane_up({1, 0, 0}), {0, 1, 0});
  expect_near(tools::default_plane_up({0, 0, -3}), {0, 1, 0});
  expect_near(tools::default_plane_up({0, 1, 0}), {0, 0, -1});
  expect_near(tools::default_plane_up({0, -2, 0}), {0, 0, -1});
  // The switch is at |n.y| = 0.9 of the unit normal (25.8 degrees from level).
  const double past = 0.91, short_of = 0.89;
  expect_near(tools::default_plane_up({std::sqrt(1 - past * past), past, 0}), {0, 0, -1});
  expect_near(tools::default_plane_up({0, short_of, std::sqrt(1 - short_of * short_of)}), {0, 1, 0});
}

TEST(CutPlane, AxesOfTheFrontAndTopViews) {
  // Upright facing +z: right +x, up +y (a front view).
  const tools::PlaneAxes front = tools::plane_axes(CutPlane{{1, 2, 3}, {0, 0, 5}, std::nullopt});
  expect_near(front.normal, {0, 0, 1});
  expect_near(front.right, {1, 0, 0});
  expect_near(front.up, {0, 1, 0});
  expect_near(front.origin, {1, 2, 3});
  // Level facing +y: right +x, up -z (a top view).
  const tools::PlaneAxes top = tools::plane_axes(CutPlane{{0, 0, 0}, {0, 1, 0}, std::nullopt});
  expect_near(top.right, {1, 0, 0});
  expect_near(top.up, {0, 0, -1});
  // Facing (1, 0, 1): up +y, right = up x n = (1, 0, -1) / sqrt 2.
  const tools::PlaneAxes diagonal = tools::plane_axes(CutPlane{{0, 0, 0}, {1, 0, 1}, std::nullopt});
  expect_near(diagonal.up, {0, 1, 0});
  expect_near(diagonal.right, Vec3(1, 0, -1) / std::sqrt(2.0));
  // A rectangle's own up is projected into the plane.
  const tools::PlaneAxes bounded = tools::plane_axes(CutPlane{{0, 0, 0}, {0, 0, 1}, CutRectangle{{0, 1, 1}, 1, 1}});
  expect_near(bounded.up, {0, 1, 0});
  expect_near(bounded.right, {1, 0, 0});
  // to_2d and to_3d are each other's inverse on the plane.
  const Vec2 q = front.to_2d({4, -1, 3});
  EXPECT_NEAR(q.x, 3.0, 1e-12);
  EXPECT_NEAR(q.y, -3.0, 1e-12);
  expect_near(front.to_3d(q), {4, -1, 3});
}

TEST(CutPlane, AxesAreOrthonormalAndRightHandedForRandomNormals) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 n(g(rng), g(rng), g(rng));
    const tools::PlaneAxes a = tools::plane_axes(CutPlane{{0, 0, 0}, n, std::nullopt});
    expect_near(a.normal, glm::normalize(n));
    EXPECT_NEAR(glm::length(a.right), 1.0, 1e-12);
    EXPECT_NEAR(glm::length(a.up), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(a.up, a.normal), 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(a.right, a.normal), 0.0, 1e-12);
    expect_near(glm::cross(a.right, a.up), a.normal);
    // Up leans the default way: the projection of default_plane_up, which
    // is at least sin(25.8 deg) = 0.436 long.
    EXPECT_GE(glm::dot(a.up, tools::default_plane_up(n)), std::sqrt(1 - 0.81) - 1e-12);
  }
}

TEST(CutPlane, BadPlanesAreRefused) {
  EXPECT_THROW((void)tools::plane_axes(CutPlane{{0, 0, 0}, {0, 0, 0}, std::nullopt}), std::invalid_argument);
  EXPECT_THROW((void)tools::plane_axes(CutPlane{{NAN, 0, 0}, {0, 1, 0}, std::nullopt}), std::invalid_argument);
  EXPECT_THROW((void)tools::plane_axes(CutPlane{{0, 0, 0}, {0, 1, 0}, CutRectangle{{0, 2, 0}, 1, 1}}),
               std::invalid_argument);
  EXPECT_THROW((void)tools::plane_axes(CutPlane{{0, 0, 0}, {0, 1, 0}, CutRectangle{{1, 0, 0}, 0, 1}}),
               std::invalid_argument);
  EXPECT_THROW((void)tools::plane_axes(CutPlane{{0, 0, 0}, {0, 1, 0}, CutRectangle{{0, 0, 0}, 1, 1}}),
               std::invalid_argument);
}

TEST(CutPlane, CapsAreTexturedAlongThePlanesAxes) {
  // A box textured (u, v) = (z, y) on every face, cut upright across x: the
  // cap's texture continues a wall's at one corner, at the walls' scale, in
  // the plane's (right, up) coordinates. With up = +y, two cap corners one
  // above the other differ in v only.
  PolygonMesh box = testcorpus::box({0, 0, 0}, {1, 2, 3});
  std::vector<Vec2> uvs;
  for (PolygonMesh::Index f = 0; f < box.face_count(); ++f)
    for (auto v : box.face(f)) uvs.emplace_back(box.position(v).z, box.position(v).y);
  box.set_corner_uvs(uvs);
  const tools::CutResult r = tools::cut_by_plane(box, CutPlane{{0.5, 0, 0}, {1, 0, 0}, std::nullopt});
  const PolygonMesh& m = r.front;
  std::size_t caps = 0;
  for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) {
    if (!r.front_is_cap[f]) continue;
    ++caps;
    const std::size_t base = m.first_corner(f);
    for (std::size_t i = 0; i < m.valence(f); ++i)
      for (std::size_t j = 0; j < m.valence(f); ++j) {
        const Vec3 d = m.position(m.face(f)[j]) - m.position(m.face(f)[i]);
        if (std::abs(d.z) > 1e-12 || std::abs(d.y) < 1e-12) continue;  // only corners one above the other
        const Vec2 duv = m.corner_uvs()[base + j] - m.corner_uvs()[base + i];
        EXPECT_NEAR(duv.x, 0.0, 1e-12);
        EXPECT_NEAR(std::abs(duv.y), std::abs(d.y), 1e-12);
      }
  }
  EXPECT_GE(caps, 1u);
}
