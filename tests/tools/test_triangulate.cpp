// Triangulation: exactly valence-2 triangles per face, covering the face
// without overlap (triangle areas, all facing along the face normal, sum to
// the face area), whatever the shape.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "test_support.hpp"
#include "tools/mesh_io.hpp"
#include "tools/triangulate.hpp"

using tools::PolygonMesh;
using tools::Vec2;
using tools::Vec3;

namespace {

// Builds a one-face mesh from a 2D outline placed in 3D by `frame` (so the
// face is not always in an axis plane).
PolygonMesh polygon(const std::vector<Vec2>& outline, const glm::dmat4& frame = glm::dmat4(1.0)) {
  PolygonMesh m;
  std::vector<PolygonMesh::Index> face;
  for (const Vec2& p : outline) face.push_back(m.add_vertex(Vec3(frame * glm::dvec4(p.x, p.y, 0.0, 1.0))));
  m.add_face(face);
  return m;
}

double shoelace(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2 &u = p[i], &v = p[(i + 1) % p.size()];
    a += u.x * v.y - v.x * u.y;
  }
  return 0.5 * a;
}

// Checks the invariants and returns the summed unsigned area of the
// triangles projected on the face's plane. Signed areas would add up to the
// face area for any set of corner triangles, overlapping or not; unsigned
// ones only when the triangles tile the face.
double checked_area(const PolygonMesh& m, const tools::Triangulation& t) {
  EXPECT_EQ(t.triangles.size(), m.triangle_count());
  EXPECT_EQ(t.triangle_face.size(), t.triangles.size());
  double area = 0;
  for (std::size_t i = 0; i < t.triangles.size(); ++i) {
    const auto f = t.triangle_face[i];
    const auto face = m.face(f);
    for (auto v : t.triangles[i]) EXPECT_NE(std::find(face.begin(), face.end(), v), face.end()) << "triangle uses a vertex not in its face";
    const Vec3 n = glm::cross(m.position(t.triangles[i][1]) - m.position(t.triangles[i][0]),
                              m.position(t.triangles[i][2]) - m.position(t.triangles[i][0]));
    area += 0.5 * std::abs(glm::dot(n, m.face_normal(f)));
  }
  return area;
}

// Each corner of the face is used by some triangle (no corner skipped).
void expect_corners_used(const PolygonMesh& m, const tools::Triangulation& t) {
  for (auto v : m.face(0)) {
    bool used = false;
    for (const auto& tri : t.triangles) used = used || tri[0] == v || tri[1] == v || tri[2] == v;
    EXPECT_TRUE(used) << "corner " << v;
  }
}

// Brute force: does any pair of non-adjacent edges of face f's outline,
// projected on the plane of its Newell normal, meet (cross, touch or
// overlap)? Repeated corners count as touching.
bool outline_crosses_itself(const PolygonMesh& m, PolygonMesh::Index f) {
  const Vec3 n = m.face_normal(f);
  const Vec3 u = glm::normalize(std::abs(n.x) < 0.9 ? glm::cross(n, Vec3(1, 0, 0)) : glm::cross(n, Vec3(0, 1, 0)));
  const Vec3 v = glm::cross(n, u);
  std::vector<Vec2> p;
  for (auto i : m.face(f)) p.push_back({glm::dot(m.position(i), u), glm::dot(m.position(i), v)});
  const std::size_t k = p.size();
  auto orient = [](Vec2 a, Vec2 b, Vec2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); };
  auto on_segment = [](Vec2 a, Vec2 b, Vec2 c) {
    return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y && c.y <= std::max(a.y, b.y);
  };
  auto meet = [&](Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
    const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
    if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return true;
    return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) || (o3 == 0 && on_segment(c, d, a)) ||
           (o4 == 0 && on_segment(c, d, b));
  };
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = i + 1; j < k; ++j) {
      if (p[i] == p[j]) return true;
      if (j == i + 1 || (i == 0 && j == k - 1)) continue;  // adjacent edges share a corner
      if (meet(p[i], p[(i + 1) % k], p[j], p[(j + 1) % k])) return true;
    }
  return false;
}

const glm::dmat4 kTilted = glm::rotate(glm::translate(glm::dmat4(1.0), Vec3(100, -50, 7)), 0.7, glm::normalize(Vec3(1, 2, 3)));

}  // namespace

TEST(Triangulate, Square) {
  const std::vector<Vec2> sq{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const PolygonMesh m = polygon(sq);
  const auto t = tools::triangulate(m);
  ASSERT_EQ(t.triangles.size(), 2u);
  EXPECT_NEAR(checked_area(m, t), 1.0, 1e-12);
  EXPECT_EQ(t.fan_fallbacks, 0u);
}

TEST(Triangulate, ConcaveQuadSplitsAtItsReflexCorner) {
  // Arrowhead: corner 1 is reflex, so the 0-2 diagonal lies outside.
  for (int rotate = 0; rotate < 4; ++rotate) {
    std::vector<Vec2> dart{{0, 0}, {1, 0.3}, {2, 0}, {1, 2}};
    std::rotate(dart.begin(), dart.begin() + rotate, dart.end());
    const PolygonMesh m = polygon(dart, kTilted);
    const auto t = tools::triangulate(m);
    EXPECT_NEAR(checked_area(m, t), shoelace(dart), 1e-9) << "rotation " << rotate;
  }
}

TEST(Triangulate, LShape) {
  const std::vector<Vec2> l{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  for (int rotate = 0; rotate < 6; ++rotate) {
    std::vector<Vec2> r = l;
    std::rotate(r.begin(), r.begin() + rotate, r.end());
    const PolygonMesh m = polygon(r, kTilted);
    const auto t = tools::triangulate(m);
    EXPECT_NEAR(checked_area(m, t), 3.0, 1e-9) << "rotation " << rotate;
    EXPECT_EQ(t.fan_fallbacks, 0u);
  }
}

TEST(Triangulate, CombClockwiseAndCounterClockwise) {
  // A comb with 10 teeth: deeply non-convex, every gap a reflex pair.
  std::vector<Vec2> comb{{0, 0}, {20, 0}};
  for (int i = 10; i > 0; --i) {
    comb.emplace_back(2 * i, 5);
    comb.emplace_back(2 * i - 1, 5);
    comb.emplace_back(2 * i - 1, 1);
    comb.emplace_back(2 * i - 2, 1);
  }
  comb.pop_back();  // the last tooth's inner corner is the first vertex's column
  comb.emplace_back(0, 5);
  const double area = shoelace(comb);
  ASSERT_GT(area, 0);
  for (bool reversed : {false, true}) {
    std::vector<Vec2> c = comb;
    if (reversed) std::reverse(c.begin(), c.end());
    const PolygonMesh m = polygon(c, kTilted);
    const auto t = tools::triangulate(m);
    EXPECT_NEAR(checked_area(m, t), area, 1e-9) << (reversed ? "clockwise" : "counter-clockwise");
    EXPECT_EQ(t.fan_fallbacks, 0u);
  }
}

TEST(Triangulate, ZigZag) {
  std::vector<Vec2> z;
  for (int i = 0; i <= 12; ++i) z.emplace_back(i, i % 2 ? 3.0 : 1.0);
  z.emplace_back(12, -2);
  z.emplace_back(0, -2);
  const PolygonMesh m = polygon(z);
  const auto t = tools::triangulate(m);
  EXPECT_NEAR(checked_area(m, t), std::abs(shoelace(z)), 1e-9);
  EXPECT_EQ(t.fan_fallbacks, 0u);
}

TEST(Triangulate, CollinearCorners) {
  // An L with extra corners in the middle of straight edges.
  const std::vector<Vec2> l{{0, 0}, {1, 0}, {2, 0}, {2, 0.5}, {2, 1}, {1.5, 1}, {1, 1},
                            {1, 1.5}, {1, 2}, {0.5, 2}, {0, 2}, {0, 1}};
  const PolygonMesh m = polygon(l, kTilted);
  const auto t = tools::triangulate(m);
  EXPECT_NEAR(checked_area(m, t), 3.0, 1e-9);
  expect_corners_used(m, t);
  EXPECT_EQ(t.fan_fallbacks, 0u);
}

TEST(Triangulate, RepeatedCorners) {
  // The same position twice in a row (as two vertices) and a vertex index repeated.
  PolygonMesh m = polygon({{0, 0}, {2, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  const auto t = tools::triangulate(m);
  EXPECT_NEAR(checked_area(m, t), 3.0, 1e-9);

  PolygonMesh n;
  for (const Vec2& p : std::vector<Vec2>{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}) n.add_vertex(Vec3(p, 0));
  n.add_face({0, 1, 2, 3, 3, 4, 5});
  const auto tn = tools::triangulate(n);
  EXPECT_NEAR(checked_area(n, tn), 3.0, 1e-9);
}

TEST(Triangulate, DegeneratePolygonIsFannedAndCounted) {
  const PolygonMesh m = polygon({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}});
  const auto t = tools::triangulate(m);
  EXPECT_EQ(t.triangles.size(), 3u);
  EXPECT_EQ(t.degenerate_faces, 1u);
  EXPECT_NEAR(checked_area(m, t), 0.0, 1e-12);
}

TEST(Triangulate, SelfIntersectingPolygonStillGivesAllTriangles) {
  // A bow tie with extra corners and a pentagram: no valid triangulation
  // exists; the result must still be complete and use only face corners.
  for (const std::vector<Vec2>& outline :
       {std::vector<Vec2>{{0, 0}, {2, 2}, {2, 1}, {2, 0}, {0, 2}, {0, 1}},
        std::vector<Vec2>{{1, 0}, {-0.809, -0.588}, {0.309, 0.951}, {0.309, -0.951}, {-0.809, 0.588}}}) {
    const PolygonMesh m = polygon(outline);
    const auto t = tools::triangulate(m);
    (void)checked_area(m, t);
    EXPECT_LE(t.fan_fallbacks, 1u);
  }
}

TEST(Triangulate, EarlessTangleFallsBackToAFanAndCountsIt) {
  // A self-crossing octagon (found by random search) where, after some
  // clipping, no remaining corner is an ear at any strictness.
  const std::vector<Vec2> tangle{{6, 5}, {4, 2}, {0, 5}, {4, 1}, {2, 4}, {3, 0}, {6, 4}, {2, 3}};
  PolygonMesh m = polygon(tangle);
  m.append(polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 1.5}}));  // a clean face beside it
  const auto t = tools::triangulate(m);
  EXPECT_EQ(t.fan_fallbacks, 1u);
  EXPECT_EQ(t.triangles.size(), 6u + 3u);
  (void)checked_area(m, t);
}

TEST(Triangulate, RandomStarShapedPolygonsAreCoveredExactly) {
  // Star-shaped about their centre but not about any corner: ear clipping's job.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> radius(0.2, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 5 + trial % 60;
    std::vector<Vec2> p;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n, r = radius(rng);
      p.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    const PolygonMesh m = polygon(p, kTilted);
    const auto t = tools::triangulate(m);
    EXPECT_NEAR(checked_area(m, t), shoelace(p), 1e-9) << "trial " << trial;
    EXPECT_EQ(t.fan_fallbacks, 0u) << "trial " << trial;
  }
}

TEST(Triangulate, TriangleFaceMapsBackAcrossAMixedMesh) {
  PolygonMesh m;
  for (int i = 0; i < 8; ++i) m.add_vertex(Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  m.add_face({0, 1, 3});
  m.add_face({4, 5, 7, 6});
  m.add_face({0, 2, 6, 7, 5, 1});
  const auto t = tools::triangulate(m);
  ASSERT_EQ(t.triangles.size(), 1u + 2u + 4u);
  const std::vector<std::uint32_t> expected{0, 1, 1, 2, 2, 2, 2};
  EXPECT_EQ(t.triangle_face, expected);
}

TEST(Triangulate, RealNgonModelsCoverTheirFaces) {
  REQUIRE_MODELS();
  // The Pantheon has the polygon Assimp's own triangulation fails on.
  for (const char* rel : {"quaternius-pantheon/Pantheon.fbx", "quaternius-house1/House1.fbx",
                          "drummyfish-house2/house2_baked.obj", "quaternius-mayan-temple-ply/MayanTemple.ply"}) {
    SCOPED_TRACE(rel);
    const auto model = tools::import_mesh(testsupport::model_path(rel));
    const PolygonMesh& m = model.mesh;
    const auto t = tools::triangulate(m);
    ASSERT_EQ(t.triangles.size(), m.triangle_count());
    // Per face, the unsigned areas of the triangles projected on the face's
    // plane add up to the face's (Newell) area: they tile it, no overlap.
    // (Projected, because many of these faces are slightly non-planar.)
    std::vector<double> area(m.face_count(), 0.0);
    for (std::size_t i = 0; i < t.triangles.size(); ++i) {
      const auto& tri = t.triangles[i];
      const auto f = t.triangle_face[i];
      area[f] += 0.5 * std::abs(glm::dot(glm::cross(m.position(tri[1]) - m.position(tri[0]),
                                                    m.position(tri[2]) - m.position(tri[0])),
                                         m.face_normal(f)));
    }
    std::size_t mismatched = 0, crossing = 0;
    for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) {
      // 1e-7: float-sourced, nearly collinear corners leave ~1e-9 of noise;
      // an overlapping or outside triangle costs a visible fraction.
      if (std::abs(area[f] - m.face_area(f)) <= 1e-7 * (1.0 + m.face_area(f))) continue;
      ++mismatched;
      // Only a face whose outline crosses or touches itself may fail to be
      // tiled: checked here by brute force on the outline, not by what the
      // triangulation reports of itself.
      if (outline_crosses_itself(m, f)) ++crossing;
      else ADD_FAILURE() << "face " << f << " (" << m.valence(f) << " corners) is simple but not tiled";
    }
    std::cout << "[   INFO   ] " << rel << ": " << m.face_count() << " faces, " << mismatched
              << " not tiled, all with self-crossing outlines (" << crossing << ")\n";
  }
}
