// The rectangle a plane is drawn as (plane_outline) and its bars
// (plane_outline_mesh): corners worked out by hand, the model's projection
// inside the outline, and the bars closed with the volume of four boxes.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "expect_vec3.hpp"
#include "tools/edge_topology.hpp"
#include "tools/plane_outline.hpp"

using tools::Aabb;
using tools::CutPlane;
using tools::CutRectangle;
using tools::PolygonMesh;
using testvec::expect_near;
using tools::Vec3;

namespace {

Aabb box(const Vec3& lo, const Vec3& hi) {
  Aabb b;
  b.extend(lo);
  b.extend(hi);
  return b;
}

// Signed volume by the divergence theorem (each face fanned from its first corner).
double signed_volume(const PolygonMesh& m) {
  double v = 0.0;
  for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) {
    const auto face = m.face(f);
    for (std::size_t i = 1; i + 1 < face.size(); ++i)
      v += glm::dot(m.position(face[0]), glm::cross(m.position(face[i]), m.position(face[i + 1]))) / 6.0;
  }
  return v;
}

}  // namespace

TEST(PlaneOutline, BoundedPlaneIsItsOwnRectangle) {
  const CutPlane plane{{1, 2, 3}, {0, 0, 1}, CutRectangle{{0, 1, 0}, 2, 1}};
  const auto c = tools::plane_outline(plane, box({-100, -100, -100}, {100, 100, 100}));
  expect_near(c[0], {-1, 1, 3});
  expect_near(c[1], {3, 1, 3});
  expect_near(c[2], {3, 3, 3});
  expect_near(c[3], {-1, 3, 3});
}

TEST(PlaneOutline, InfinitePlaneCoversTheModelCentredOnIt) {
  // Level through y = 5 over a 4 x 2 x 6 box: right +x, up -z, half
  // extents 1.1 * (2, 3), centred over the box's centre (2, ., 3).
  const auto c = tools::plane_outline(CutPlane{{0, 5, 0}, {0, 1, 0}, std::nullopt}, box({0, 0, 0}, {4, 2, 6}));
  expect_near(c[0], {2 - 2.2, 5, 3 + 3.3});
  expect_near(c[1], {2 + 2.2, 5, 3 + 3.3});
  expect_near(c[2], {2 + 2.2, 5, 3 - 3.3});
  expect_near(c[3], {2 - 2.2, 5, 3 - 3.3});
  // A tilted plane with no margin: every box corner projects into the
  // rectangle, and the rectangle lies in the plane.
  const CutPlane tilted{{1, 1, 1}, {0.3, 0.8, -0.5}, std::nullopt};
  const Aabb b = box({-1, 0, 2}, {3, 5, 4});
  const auto r = tools::plane_outline(tilted, b, 1.0);
  const tools::PlaneAxes axes = tools::plane_axes(CutPlane{r[0], tilted.normal, std::nullopt});
  const tools::Vec2 lo = axes.to_2d(r[0]), hi = axes.to_2d(r[2]);
  for (const Vec3& corner : r) EXPECT_NEAR(glm::dot(corner - tilted.point, glm::normalize(tilted.normal)), 0.0, 1e-12);
  for (int i = 0; i < 8; ++i) {
    const Vec3 p(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z);
    const tools::Vec2 q = axes.to_2d(p);
    EXPECT_GE(q.x, lo.x - 1e-12);
    EXPECT_LE(q.x, hi.x + 1e-12);
    EXPECT_GE(q.y, lo.y - 1e-12);
    EXPECT_LE(q.y, hi.y + 1e-12);
  }
}

TEST(PlaneOutline, BarsAreFourClosedOutwardBoxes) {
  const CutPlane plane{{0, 0, 0}, {0, 0, 1}, CutRectangle{{0, 1, 0}, 3, 2}};
  const double t = 0.1;
  tools::Material material;
  material.name = "cut plane";
  const PolygonMesh m = tools::plane_outline_mesh(plane, box({-1, -1, -1}, {1, 1, 1}), t, material);
  EXPECT_EQ(m.vertex_count(), 32u);
  EXPECT_EQ(m.face_count(), 24u);
  ASSERT_EQ(m.materials().size(), 1u);
  EXPECT_EQ(m.materials()[0].name, "cut plane");
  EXPECT_EQ(tools::build_edge_topology(m).boundary_edge_count(), 0u);
  // Sides 6 and 4 long, each bar 2t past both ends, section 2t x 2t.
  const double want = 2 * (6 + 2 * t) * (2 * t) * (2 * t) + 2 * (4 + 2 * t) * (2 * t) * (2 * t);
  EXPECT_NEAR(signed_volume(m), want, 1e-12);
}

TEST(PlaneOutline, BadInputIsRefused) {
  const CutPlane plane{{0, 0, 0}, {0, 1, 0}, std::nullopt};
  EXPECT_THROW((void)tools::plane_outline(plane, Aabb{}), std::invalid_argument);
  EXPECT_THROW((void)tools::plane_outline(plane, box({0, 0, 0}, {1, 1, 1}), 0.0), std::invalid_argument);
  EXPECT_THROW((void)tools::plane_outline_mesh(plane, box({0, 0, 0}, {1, 1, 1}), 0.0), std::invalid_argument);
  EXPECT_THROW((void)tools::plane_outline(CutPlane{{0, 0, 0}, {0, 0, 0}, std::nullopt}, box({0, 0, 0}, {1, 1, 1})),
               std::invalid_argument);
}
