#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <limits>
#include <random>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "snap_meshes.hpp"
#include "tools/ray_cast.hpp"

using tools::FaceBvh;
using tools::PolygonMesh;
using tools::RayHit;
using tools::Vec2;
using tools::Vec3;

namespace {

// Reference: the ray against every face, with an independent inside test
// (plane hit, then the crossing-number rule in the face's projected plane).
std::vector<RayHit> brute_force_hits(const PolygonMesh& m, const Vec3& o, const Vec3& d, double t_max) {
  std::vector<RayHit> hits;
  for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) {
    const Vec3 n = m.face_normal(f);
    const double denom = glm::dot(n, d);
    if (denom == 0.0) continue;
    const Vec3 p0 = m.position(m.face(f)[0]);
    const double t = glm::dot(n, p0 - o) / denom;
    if (t < 0.0 || t > t_max) continue;
    const Vec3 p = o + t * d;
    // Project by dropping the normal's dominant axis.
    const Vec3 an = glm::abs(n);
    const int drop = an.x > an.y && an.x > an.z ? 0 : (an.y > an.z ? 1 : 2);
    auto proj = [&](const Vec3& q) { return Vec2(q[(drop + 1) % 3], q[(drop + 2) % 3]); };
    const Vec2 pp = proj(p);
    bool inside = false;
    const auto verts = m.face(f);
    for (std::size_t i = 0, j = verts.size() - 1; i < verts.size(); j = i++) {
      const Vec2 a = proj(m.position(verts[i])), b = proj(m.position(verts[j]));
      if ((a.y > pp.y) != (b.y > pp.y) && pp.x < a.x + (pp.y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
    }
    if (inside) hits.push_back({f, t, p, denom < 0.0});
  }
  std::sort(hits.begin(), hits.end(), [](const RayHit& a, const RayHit& b) { return a.t < b.t; });
  return hits;
}

// A mesh mixing triangles, quads and non-convex polygons: prisms over an L and a star, plus a grid box.
PolygonMesh mixed_scene() {
  PolygonMesh m = snaptest::grid_box(Vec3(2, 1, 1.5), 6, Vec3(0, 0, 0));
  m.append(snaptest::prism({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, 0.7));  // L-shape
  std::vector<Vec2> star;
  for (int i = 0; i < 10; ++i) {
    const double r = i % 2 ? 0.4 : 1.0, a = std::numbers::pi * i / 5;
    star.emplace_back(-2.0 + r * std::cos(a), 1.0 + r * std::sin(a));
  }
  m.append(snaptest::prism(star, 1.2));
  return m;
}

}  // namespace

TEST(RayCast, MatchesBruteForceOnRandomRays) {
  const PolygonMesh m = mixed_scene();
  const FaceBvh bvh(m);
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::normal_distribution<double> g;
  int rays_with_hits = 0;
  for (int r = 0; r < 2000; ++r) {
    const Vec3 o(u(rng), u(rng), u(rng));
    // Half the rays aim at a random point of the scene, half go anywhere; not
    // unit length: t is in units of d.
    const Vec3 target(u(rng) * 0.7, u(rng) * 0.7, u(rng) * 0.3);
    const Vec3 d = r % 2 ? (target - o) * 0.5 : Vec3(g(rng), g(rng), g(rng)) * 2.5;
    const auto expected = brute_force_hits(m, o, d, 10.0);
    tools::RayCastOptions opt;
    opt.t_max = 10.0;
    const auto all = bvh.cast_all(o, d, opt);
    ASSERT_EQ(all.size(), expected.size()) << "ray " << r;
    for (std::size_t i = 0; i < all.size(); ++i) {
      EXPECT_NEAR(all[i].t, expected[i].t, 1e-9);
      EXPECT_EQ(all[i].front, expected[i].front);
    }
    const auto nearest = bvh.cast(o, d, opt);
    ASSERT_EQ(nearest.has_value(), !expected.empty());
    if (nearest) {
      ++rays_with_hits;
      EXPECT_NEAR(nearest->t, expected.front().t, 1e-9);
      EXPECT_NEAR(glm::length(nearest->point - (o + nearest->t * d)), 0.0, 1e-12);
    }
  }
  EXPECT_GT(rays_with_hits, 600);  // the test must exercise hits, not only misses
}

TEST(RayCast, NonConvexFaceIsHitOnlyInsideThePolygon) {
  // An L-shaped hexagon: its fan from vertex 0 covers the missing quarter twice, once negatively.
  PolygonMesh m;
  for (Vec3 p : {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(1, 1, 0), Vec3(1, 2, 0), Vec3(0, 2, 0)}) m.add_vertex(p);
  m.add_face({0, 1, 2, 3, 4, 5});
  // Make the fan start at a reflex-adjacent vertex so the fan overlaps: rotate the loop.
  PolygonMesh r;
  for (Vec3 p : {Vec3(1, 1, 0), Vec3(1, 2, 0), Vec3(0, 2, 0), Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0)}) r.add_vertex(p);
  r.add_face({0, 1, 2, 3, 4, 5});
  for (const PolygonMesh* mesh : {&m, &r}) {
    const FaceBvh bvh(*mesh);
    EXPECT_TRUE(bvh.cast(Vec3(0.5, 0.5, 1), Vec3(0, 0, -1)).has_value());
    EXPECT_TRUE(bvh.cast(Vec3(1.5, 0.5, 1), Vec3(0, 0, -1)).has_value());
    EXPECT_TRUE(bvh.cast(Vec3(0.5, 1.5, 1), Vec3(0, 0, -1)).has_value());
    EXPECT_FALSE(bvh.cast(Vec3(1.5, 1.5, 1), Vec3(0, 0, -1)).has_value());
  }
}

TEST(RayCast, OptionsLimitDistanceAndSide) {
  const PolygonMesh m = snaptest::grid_box(Vec3(2.0), 1);
  const FaceBvh bvh(m);
  // From inside, the +x wall is seen from behind.
  tools::RayCastOptions front_only;
  front_only.both_sided = false;
  EXPECT_FALSE(bvh.cast(Vec3(0.0), Vec3(1, 0, 0), front_only).has_value());
  const auto back = bvh.cast(Vec3(0.0), Vec3(1, 0, 0));
  ASSERT_TRUE(back.has_value());
  EXPECT_FALSE(back->front);
  EXPECT_DOUBLE_EQ(back->t, 1.0);
  tools::RayCastOptions short_ray;
  short_ray.t_max = 0.99;
  EXPECT_FALSE(bvh.cast(Vec3(0.0), Vec3(1, 0, 0), short_ray).has_value());
  // A segment through the whole box crosses two walls, in order.
  const auto seg = bvh.segment_hits(Vec3(-3, 0.1, 0.2), Vec3(3, 0.1, 0.2));
  ASSERT_EQ(seg.size(), 2u);
  EXPECT_NEAR(seg[0].point.x, -1.0, 1e-15);
  EXPECT_TRUE(seg[0].front);
  EXPECT_NEAR(seg[1].point.x, 1.0, 1e-15);
  EXPECT_FALSE(seg[1].front);
}

TEST(RayCast, RayThroughSharedEdgeIsNotLost) {
  // A 4x4 grid of quads: a ray down through a grid vertex touches 4 faces and must hit.
  const PolygonMesh m = snaptest::grid_box(Vec3(4.0), 4);
  const FaceBvh bvh(m);
  const auto hit = bvh.cast(Vec3(0, 0, 5), Vec3(0, 0, -1));
  ASSERT_TRUE(hit.has_value());
  EXPECT_DOUBLE_EQ(hit->t, 3.0);
}

TEST(RayCast, RejectsNonFiniteCoordinatesAndAcceptsEmptyMesh) {
  PolygonMesh m = snaptest::grid_box(Vec3(1.0), 1);
  m.position(3).y = std::numeric_limits<double>::quiet_NaN();
  try {
    const FaceBvh bvh(m);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 3"), std::string::npos) << e.what();
  }
  const PolygonMesh empty;
  const FaceBvh bvh(empty);
  EXPECT_TRUE(bvh.empty());
  EXPECT_FALSE(bvh.cast(Vec3(0.0), Vec3(1, 0, 0)).has_value());
}

TEST(RayCast, DepthStaysBoundedOnDegenerateDistributions) {
  // Faces whose centres crowd exponentially towards one point defeat SAH
  // binning; the median fallback must keep the tree shallow.
  PolygonMesh m;
  for (int i = 0; i < 2000; ++i) {
    const double x = std::ldexp(1.0, -(i % 900));
    const auto a = m.add_vertex(Vec3(x, 0, 0));
    const auto b = m.add_vertex(Vec3(x, 1e-3, 0));
    const auto c = m.add_vertex(Vec3(x, 0, 1e-3));
    m.add_face({a, b, c});
  }
  const FaceBvh bvh(m);
  EXPECT_LE(bvh.depth(), FaceBvh::kMaxDepth);
  EXPECT_TRUE(bvh.cast(Vec3(0.5, 2e-4, 2e-4), Vec3(-1, 0, 0)).has_value());
}
