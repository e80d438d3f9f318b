#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "mesh_corpus.hpp"
#include "tools/box_uvs.hpp"

namespace {

using tools::PolygonMesh;
using tools::Vec2;
using tools::Vec3;

// Twice the signed area of face f's polygon in texture space.
double uv_area(const PolygonMesh& m, PolygonMesh::Index f) {
  const std::size_t first = m.first_corner(f), n = m.valence(f);
  double a = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = m.corner_uvs()[first + i], q = m.corner_uvs()[first + (i + 1) % n];
    a += p.x * q.y - q.x * p.y;
  }
  return a;
}

TEST(BoxUvs, WallsSpanTheirSizeInRepeatsWithVUp) {
  // Far from the origin, as many real models are.
  PolygonMesh m = testcorpus::box({1000, 2000, 3000}, {1002, 2003, 3004});
  tools::project_box_uvs(m, 0.5);
  ASSERT_TRUE(m.has_uvs());
  ASSERT_EQ(m.corner_uvs().size(), m.corner_count());
  for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) {
    const Vec3 n = m.face_normal(f);
    Vec2 lo(1e300), hi(-1e300);
    const std::size_t first = m.first_corner(f);
    for (std::size_t i = 0; i < m.valence(f); ++i) {
      const Vec2 uv = m.corner_uvs()[first + i];
      lo = glm::min(lo, uv), hi = glm::max(hi, uv);
      if (std::abs(n.y) < 0.5) {  // a wall: v is the height above the box's bottom, in repeats
        const Vec3 p = m.position(m.face(f)[i]);
        EXPECT_NEAR(uv.y, (p.y - 2000.0) / 0.5, 1e-12);
      }
    }
    // Coordinates start at the box's corner, not at the far-away origin.
    EXPECT_LE(std::max(std::abs(lo.x), std::abs(lo.y)), 8.0 + 1e-12);
    // In repeats: the box is 2 wide (x), 3 high (y), 4 deep (z).
    const Vec2 span = hi - lo;
    const Vec2 expected = std::abs(n.x) > 0.5 ? Vec2(8.0, 6.0) : std::abs(n.z) > 0.5 ? Vec2(4.0, 6.0) : Vec2(4.0, 8.0);
    EXPECT_NEAR(span.x, expected.x, 1e-12);
    EXPECT_NEAR(span.y, expected.y, 1e-12);
  }
}

TEST(BoxUvs, NoFaceOfAClosedMeshIsMirrored) {
  // Outward faces run counter-clockwise seen from outside; so must their
  // texture coordinates, or text and patterns would read backwards. Tilted
  // faces (a sphere's) included.
  for (PolygonMesh m : {testcorpus::box({0, 0, 0}, {1, 2, 3}), testcorpus::uv_sphere(2.0, 12, 24, {5, 1, -3}),
                        testcorpus::torus(3.0, 1.0, 24, 12)}) {
    tools::project_box_uvs(m, 0.7);
    std::size_t mirrored = 0, flat = 0;
    for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) {
      const double a = uv_area(m, f);
      mirrored += a < 0.0;
      flat += a == 0.0;
    }
    EXPECT_EQ(mirrored, 0u);
    EXPECT_EQ(flat, 0u);
  }
}

TEST(BoxUvs, CoordinatesScaleInverselyWithTheRepeat) {
  PolygonMesh a = testcorpus::uv_sphere(1.0, 8, 16), b = a;
  tools::project_box_uvs(a, 1.0);
  tools::project_box_uvs(b, 0.25);
  for (std::size_t c = 0; c < a.corner_count(); ++c) {
    EXPECT_NEAR(b.corner_uvs()[c].x, 4.0 * a.corner_uvs()[c].x, 1e-12);
    EXPECT_NEAR(b.corner_uvs()[c].y, 4.0 * a.corner_uvs()[c].y, 1e-12);
  }
}

TEST(BoxUvs, RefusesARepeatThatIsNotAPositiveNumber) {
  PolygonMesh m = testcorpus::box({0, 0, 0}, {1, 1, 1});
  for (double bad : {0.0, -1.0, std::nan(""), HUGE_VAL}) EXPECT_THROW(tools::project_box_uvs(m, bad), std::invalid_argument);
  EXPECT_FALSE(m.has_uvs());  // left as it was
}

TEST(BoxUvs, AnEmptyMeshStaysEmpty) {
  PolygonMesh m;
  tools::project_box_uvs(m, 1.0);
  EXPECT_EQ(m.corner_count(), 0u);
}

}  // namespace
