// The plane cut with caps on generated meshes whose geometry is known.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <random>

#include <glm/geometric.hpp>

#include "mesh_corpus.hpp"
#include "tools/cut_by_plane.hpp"
#include "tools/mesh_measures.hpp"

namespace {

using tools::CutPlane;
using tools::CutRectangle;
using tools::CutResult;
using tools::PolygonMesh;
using tools::Vec3;
using testcorpus::check_edges;

CutPlane infinite(const Vec3& point, const Vec3& normal) { return CutPlane{point, normal, std::nullopt}; }

std::size_t count_caps(const std::vector<bool>& is_cap) { return static_cast<std::size_t>(std::count(is_cap.begin(), is_cap.end(), true)); }

// Both parts closed, manifold, consistently oriented, and their volumes add up.
void expect_clean_split(const PolygonMesh& input, const CutResult& r) {
  const auto front = check_edges(r.front), back = check_edges(r.back);
  EXPECT_TRUE(front.closed_manifold_oriented()) << "front: boundary " << front.boundary << " non-manifold "
                                                << front.non_manifold << " misoriented " << front.misoriented
                                                << " degenerate " << front.degenerate_faces;
  EXPECT_TRUE(back.closed_manifold_oriented()) << "back: boundary " << back.boundary << " non-manifold "
                                               << back.non_manifold << " misoriented " << back.misoriented
                                               << " degenerate " << back.degenerate_faces;
  const Vec3 ref = input.bounding_box().center();
  const double v = tools::mesh_volume(input, ref);
  const double vf = tools::mesh_volume(r.front, ref), vb = tools::mesh_volume(r.back, ref);
  EXPECT_GE(vf, -1e-12 * std::abs(v));
  EXPECT_GE(vb, -1e-12 * std::abs(v));
  EXPECT_NEAR((vf + vb - v) / v, 0.0, 1e-9) << "front " << vf << " back " << vb << " input " << v;
  EXPECT_TRUE(r.report.open_chains.empty());
  EXPECT_EQ(r.report.front_boundary_edges_after, 0u);
  EXPECT_EQ(r.report.back_boundary_edges_after, 0u);
  EXPECT_EQ(r.front_source_face.size(), r.front.face_count());
  EXPECT_EQ(r.back_is_cap.size(), r.back.face_count());
}

// Every cap face is flat in the plane and faces away from its part.
void expect_caps_face_outward(const CutResult& r, const CutPlane& plane, double tolerance) {
  const Vec3 n = glm::normalize(plane.normal);
  for (int side = 0; side < 2; ++side) {
    const PolygonMesh& m = side ? r.front : r.back;
    const auto& is_cap = side ? r.front_is_cap : r.back_is_cap;
    for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) {
      if (!is_cap[f]) continue;
      for (auto v : m.face(f)) EXPECT_NEAR(glm::dot(m.position(v) - plane.point, n), 0.0, tolerance);
      if (m.face_area(f) > 1e-12) {
        EXPECT_NEAR(glm::dot(m.face_normal(f), n), side ? -1.0 : 1.0, 1e-9);
      }
    }
  }
}

double cap_area(const PolygonMesh& m, const std::vector<bool>& is_cap) {
  double a = 0.0;
  for (PolygonMesh::Index f = 0; f < m.face_count(); ++f)
    if (is_cap[f]) a += m.face_area(f);
  return a;
}

TEST(CutByPlane, BoxHorizontalCutGivesTwoClosedBoxesWithQuadCaps) {
  const PolygonMesh box = testcorpus::box({0, 0, 0}, {2, 3, 4});
  const CutPlane plane = infinite({0, 1.25, 0}, {0, 1, 0});
  const CutResult r = tools::cut_by_plane(box, plane);
  expect_clean_split(box, r);
  expect_caps_face_outward(r, plane, 1e-12);
  EXPECT_NEAR(tools::mesh_volume(r.back), 2.0 * 1.25 * 4.0, 1e-12);
  EXPECT_NEAR(tools::mesh_volume(r.front), 2.0 * 1.75 * 4.0, 1e-12);
  EXPECT_EQ(r.report.loops_cut, 1u);
  EXPECT_EQ(r.report.loops_capped, 1u);
  EXPECT_EQ(r.report.split_faces, 4u);
  // A simple cap stays one polygon: the quad cross-section.
  ASSERT_EQ(count_caps(r.front_is_cap), 1u);
  EXPECT_EQ(r.front.valence(static_cast<PolygonMesh::Index>(r.front.face_count() - 1)), 4u);
  EXPECT_EQ(r.front.face_count(), 6u);
  EXPECT_EQ(r.back.face_count(), 6u);
  // One new vertex per cut edge, shared by walls and cap.
  EXPECT_EQ(r.front.vertex_count(), 8u);
}

TEST(CutByPlane, TowerWithHoleGivesRingCap) {
  const double cell = 0.5;
  const PolygonMesh tower = testcorpus::voxel_mesh(testcorpus::tower_with_hole(4, 6), cell);
  const CutPlane plane = infinite({0, 1.3, 0}, {0, 1, 0});
  const CutResult r = tools::cut_by_plane(tower, plane);
  expect_clean_split(tower, r);
  expect_caps_face_outward(r, plane, 1e-12);
  EXPECT_EQ(r.report.loops_cut, 2u);  // outer and inner wall
  EXPECT_EQ(r.report.caps_front, 1u);
  EXPECT_EQ(r.report.caps_back, 1u);
  const double ring = (4 * 4 - 2 * 2) * cell * cell;
  EXPECT_NEAR(cap_area(r.front, r.front_is_cap), ring, 1e-12);
  EXPECT_NEAR(cap_area(r.back, r.back_is_cap), ring, 1e-12);
  EXPECT_NEAR(tools::mesh_volume(r.front), (6 * cell - 1.3) * ring, 1e-12);
}

TEST(CutByPlane, TorusCutThroughItsHoleGivesRingCaps) {
  const PolygonMesh t = testcorpus::torus(2.0, 0.5, 48, 24);
  const CutPlane plane = infinite({0, 0.1, 0}, {0, 1, 0});
  const CutResult r = tools::cut_by_plane(t, plane);
  expect_clean_split(t, r);
  expect_caps_face_outward(r, plane, 1e-12);
  EXPECT_EQ(r.report.loops_cut, 2u);
  EXPECT_EQ(r.report.caps_front, 1u);
}

TEST(CutByPlane, TorusCutAcrossItsTubeGivesTwoCapsPerSide) {
  const PolygonMesh t = testcorpus::torus(2.0, 0.5, 48, 24);
  const CutPlane plane = infinite({0.05, 0, 0}, {1, 0, 0.2});
  const CutResult r = tools::cut_by_plane(t, plane);
  expect_clean_split(t, r);
  expect_caps_face_outward(r, plane, 1e-12);
  EXPECT_EQ(r.report.loops_cut, 2u);
  EXPECT_EQ(r.report.caps_front, 2u);
  EXPECT_EQ(r.report.caps_back, 2u);
  EXPECT_EQ(count_caps(r.front_is_cap), 2u);  // each a single n-gon
}

TEST(CutByPlane, NestedShellsGiveCapWithHole) {
  const PolygonMesh m = testcorpus::nested_shells({0, 0, 0}, {4, 4, 4}, {1, 1, 1}, {3, 3, 3});
  const CutPlane plane = infinite({0, 2.5, 0}, {0, 1, 0});
  const CutResult r = tools::cut_by_plane(m, plane);
  expect_clean_split(m, r);
  expect_caps_face_outward(r, plane, 1e-12);
  EXPECT_NEAR(cap_area(r.front, r.front_is_cap), 16.0 - 4.0, 1e-12);
  EXPECT_NEAR(tools::mesh_volume(r.front), 1.5 * 16.0 - 0.5 * 4.0, 1e-12);
}

TEST(CutByPlane, CapInsideHoleInsideCap) {
  // A solid block standing inside the cavity of a hollow box: three loops,
  // nested twice; the middle ring is not capped, the innermost square is.
  PolygonMesh m = testcorpus::nested_shells({0, 0, 0}, {6, 6, 6}, {1, 1, 1}, {5, 5, 5});
  m.append(testcorpus::box({2, 2, 2}, {4, 4, 4}));
  const CutPlane plane = infinite({0, 3, 0}, {0, 1, 0});
  const CutResult r = tools::cut_by_plane(m, plane);
  expect_clean_split(m, r);
  expect_caps_face_outward(r, plane, 1e-12);
  EXPECT_EQ(r.report.caps_front, 2u);
  EXPECT_NEAR(cap_area(r.front, r.front_is_cap), (36.0 - 16.0) + 4.0, 1e-12);
}

TEST(CutByPlane, PlaneThroughVerticesAndFacesInThePlane) {
  // Cut at a grid height: every cut point is an existing vertex and the
  // slab's top faces lie in the plane.
  const PolygonMesh m = testcorpus::voxel_mesh(testcorpus::two_towers(2, 3, 2, 2));
  const CutPlane plane = infinite({0, 1, 0}, {0, 1, 0});
  const CutResult r = tools::cut_by_plane(m, plane);
  expect_clean_split(m, r);
  expect_caps_face_outward(r, plane, 0.0);
  EXPECT_EQ(r.report.split_faces, 0u);
  EXPECT_GT(r.report.in_plane_faces, 0u);
  EXPECT_NEAR(tools::mesh_volume(r.back), 6.0 * 2.0, 1e-12);        // the slab
  EXPECT_NEAR(tools::mesh_volume(r.front), 4.0 * 3 + 4.0 * 2, 1e-12);  // the towers
  EXPECT_EQ(r.report.caps_front, 2u);
}

TEST(CutByPlane, PlaneOnAFaceLeavesTheMeshWholeOnOneSide) {
  const PolygonMesh box = testcorpus::box({0, 0, 0}, {1, 1, 1});
  const CutResult top = tools::cut_by_plane(box, infinite({0, 1, 0}, {0, 1, 0}));
  EXPECT_EQ(top.front.face_count(), 0u);
  EXPECT_EQ(top.back.face_count(), 6u);
  EXPECT_EQ(count_caps(top.back_is_cap), 0u);
  const CutResult bottom = tools::cut_by_plane(box, infinite({0, 0, 0}, {0, 1, 0}));
  EXPECT_EQ(bottom.front.face_count(), 6u);
  EXPECT_EQ(bottom.back.face_count(), 0u);
  EXPECT_TRUE(check_edges(top.back).closed_manifold_oriented());
}

TEST(CutByPlane, NearPlaneVerticesAreSnappedNotSliced) {
  const PolygonMesh box = testcorpus::box({0, 0, 0}, {1, 1, 1});
  // 1e-13 above the bottom: within tolerance, so the bottom counts as on the plane.
  const CutResult r = tools::cut_by_plane(box, infinite({0, 1e-13, 0}, {0, 1, 0}));
  EXPECT_EQ(r.report.snapped_vertices, 4u);
  EXPECT_EQ(r.report.split_faces, 0u);
  EXPECT_EQ(r.back.face_count(), 0u);
  // 1e-7 above: a real, thin slice, still closed and exact.
  const CutResult thin = tools::cut_by_plane(box, infinite({0, 1e-7, 0}, {0, 1, 0}));
  expect_clean_split(box, thin);
  EXPECT_NEAR(tools::mesh_volume(thin.back), 1e-7, 1e-15);
}

TEST(CutByPlane, NonConvexFacesCrossedManyTimes) {
  const PolygonMesh comb = testcorpus::comb_prism(4, 1.0);
  const CutPlane plane = infinite({0, 0, 2.0}, {0, 0.1, 1});
  const CutResult r = tools::cut_by_plane(comb, plane);
  expect_clean_split(comb, r);
  expect_caps_face_outward(r, plane, 1e-12);
  EXPECT_EQ(r.report.caps_front, 4u);  // one cross-section per tooth
  EXPECT_EQ(r.report.caps_back, 4u);
}

// Cap texture coordinates continue the walls': around one corner where they
// equal a wall's, the plane coordinates at the walls' scale along the cut.
// Checks that every cap is such a similarity (|uv_i - uv_j| = scale |p_i - p_j|)
// and shares a corner's coordinates with a wall; returns the scale.
double expect_caps_continue_the_walls(const PolygonMesh& m, const std::vector<bool>& is_cap) {
  std::multimap<PolygonMesh::Index, tools::Vec2> wall_uv;  // vertex -> uvs of wall corners there
  for (PolygonMesh::Index f = 0; f < m.face_count(); ++f)
    if (!is_cap[f])
      for (std::size_t i = 0; i < m.valence(f); ++i) wall_uv.emplace(m.face(f)[i], m.corner_uvs()[m.first_corner(f) + i]);
  double scale = -1.0;
  for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) {
    if (!is_cap[f]) continue;
    const std::size_t base = m.first_corner(f), n = m.valence(f);
    bool anchored = false;
    for (std::size_t i = 0; i < n; ++i) {
      const tools::Vec2 uv = m.corner_uvs()[base + i];
      const auto [lo, hi] = wall_uv.equal_range(m.face(f)[i]);
      for (auto it = lo; it != hi; ++it) anchored |= glm::length(it->second - uv) < 1e-12;
      for (std::size_t j = 0; j < i; ++j) {
        const double d = glm::length(m.position(m.face(f)[i]) - m.position(m.face(f)[j]));
        const double duv = glm::length(uv - m.corner_uvs()[base + j]);
        if (d < 1e-9) continue;
        if (scale < 0.0) scale = duv / d;
        EXPECT_NEAR(duv, scale * d, 1e-12 * (1.0 + duv));
      }
    }
    EXPECT_TRUE(anchored) << "cap face " << f << " shares no corner's coordinates with a wall";
  }
  return scale;
}

TEST(CutByPlane, UvsAreInterpolatedAndCapsContinueTheWallsTexture) {
  PolygonMesh box = testcorpus::box({0, 0, 0}, {2, 2, 2});
  // uv = (x + y, z - y) at every corner: linear, so any split point keeps it.
  std::vector<tools::Vec2> uvs;
  for (PolygonMesh::Index f = 0; f < box.face_count(); ++f)
    for (auto v : box.face(f)) uvs.emplace_back(box.position(v).x + box.position(v).y, box.position(v).z - box.position(v).y);
  box.set_corner_uvs(uvs);
  const CutPlane plane = infinite({1, 1, 1}, {1, 2, 0.5});
  const CutResult r = tools::cut_by_plane(box, plane);
  for (int side = 0; side < 2; ++side) {
    const PolygonMesh& m = side ? r.front : r.back;
    const auto& is_cap = side ? r.front_is_cap : r.back_is_cap;
    ASSERT_TRUE(m.has_uvs());
    for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) {
      if (is_cap[f]) continue;
      const std::size_t base = m.first_corner(f);
      for (std::size_t i = 0; i < m.valence(f); ++i) {
        const Vec3 p = m.position(m.face(f)[i]);
        const tools::Vec2 uv = m.corner_uvs()[base + i];
        EXPECT_NEAR(uv.x, p.x + p.y, 1e-12);
        EXPECT_NEAR(uv.y, p.z - p.y, 1e-12);
      }
    }
    EXPECT_GT(expect_caps_continue_the_walls(m, is_cap), 0.5);  // the field stretches by 1 to 2 per unit
  }
}

TEST(CutByPlane, CapsOfTiledWallsTakeTheWallsScale) {
  // Every face tiled at 4 texture units per metre, as brick walls are.
  PolygonMesh box = testcorpus::box({0, 0, 0}, {2, 3, 1});
  std::vector<tools::Vec2> uvs;
  for (PolygonMesh::Index f = 0; f < box.face_count(); ++f) {
    const Vec3 n = box.face_normal(f);
    for (auto v : box.face(f)) {
      const Vec3 p = box.position(v);
      uvs.push_back(4.0 * (std::abs(n.x) > 0.5 ? tools::Vec2(p.y, p.z) : std::abs(n.y) > 0.5 ? tools::Vec2(p.x, p.z)
                                                                                            : tools::Vec2(p.x, p.y)));
    }
  }
  box.set_corner_uvs(uvs);
  const CutResult r = tools::cut_by_plane(box, infinite({0, 1.3, 0}, {0, 1, 0}));
  EXPECT_NEAR(expect_caps_continue_the_walls(r.front, r.front_is_cap), 4.0, 1e-12);
  EXPECT_NEAR(expect_caps_continue_the_walls(r.back, r.back_is_cap), 4.0, 1e-12);
}

TEST(CutByPlane, CapsOfPaletteTexturedWallsTakeAWallsColour) {
  // Kit models texture each face with one texel of a palette: constant
  // coordinates per face. A cap gets one wall's texel, not a sweep across
  // the palette.
  PolygonMesh box = testcorpus::box({0, 0, 0}, {1, 1, 1});
  std::vector<tools::Vec2> uvs;
  for (PolygonMesh::Index f = 0; f < box.face_count(); ++f)
    for (std::size_t i = 0; i < box.valence(f); ++i) uvs.emplace_back(0.1 * f + 0.05, 0.5);
  box.set_corner_uvs(uvs);
  const CutResult r = tools::cut_by_plane(box, infinite({0, 0.4, 0}, {0, 1, 0}));
  for (PolygonMesh::Index f = 0; f < r.front.face_count(); ++f) {
    if (!r.front_is_cap[f]) continue;
    const tools::Vec2 first = r.front.corner_uvs()[r.front.first_corner(f)];
    EXPECT_EQ(first.y, 0.5);
    // Some face's texel, not a point between two.
    const double cell = (first.x - 0.05) / 0.1;
    EXPECT_NEAR(cell, std::round(cell), 1e-9);
    for (std::size_t i = 0; i < r.front.valence(f); ++i) EXPECT_EQ(r.front.corner_uvs()[r.front.first_corner(f) + i], first);
  }
  EXPECT_DOUBLE_EQ(expect_caps_continue_the_walls(r.front, r.front_is_cap), 0.0);
}

TEST(CutByPlane, CapsTakeTheMaterialOfTheFacesTheyBorder) {
  PolygonMesh box = testcorpus::box({0, 0, 0}, {1, 1, 1});
  const auto brick = box.add_material({"brick", {0.7f, 0.2f, 0.1f, 1.0f}, ""});
  for (PolygonMesh::Index f = 0; f < box.face_count(); ++f) box.set_face_material(f, brick);
  const CutResult r = tools::cut_by_plane(box, infinite({0, 0.5, 0}, {0, 1, 0}));
  for (PolygonMesh::Index f = 0; f < r.front.face_count(); ++f) EXPECT_EQ(r.front.face_material(f), brick);
  EXPECT_EQ(r.front.materials()[brick].name, "brick");
}

TEST(CutByPlane, BoundedCutTakesOneTowerAndLeavesTheOtherWhole) {
  const PolygonMesh m = testcorpus::voxel_mesh(testcorpus::two_towers(2, 4, 4, 2));
  // Tower A spans x in [0, 2], tower B x in [4, 6]; z in [0, 2]. Cut at y = 3.5
  // with a vertical-facing rectangle covering tower A only.
  CutPlane plane{{1, 3.5, 1}, {0, 1, 0}, CutRectangle{{0, 0, 1}, 1.5, 1.5}};
  const CutResult r = tools::cut_by_plane(m, plane);
  expect_clean_split(m, r);
  EXPECT_EQ(r.report.loops_cut, 1u);
  EXPECT_EQ(r.report.loops_outside, 1u);
  const tools::Aabb fb = r.front.bounding_box();
  EXPECT_NEAR(fb.min.y, 3.5, 1e-12);
  EXPECT_NEAR(fb.max.x, 2.0, 1e-12);
  EXPECT_NEAR(tools::mesh_volume(r.front), 4.0 * 1.5, 1e-12);
  // Tower B still reaches its top in the back part, its faces not split.
  EXPECT_NEAR(r.back.bounding_box().max.y, 5.0, 1e-12);
  EXPECT_EQ(r.report.split_faces, 8u);  // tower A's walls only: two unit quads per wall
  std::size_t faces_in_b_above_cut = 0;
  for (PolygonMesh::Index f = 0; f < r.back.face_count(); ++f)
    if (r.back.face_centroid(f).x > 3.0 && r.back.face_centroid(f).y > 3.5) ++faces_in_b_above_cut;
  EXPECT_GT(faces_in_b_above_cut, 0u);
  EXPECT_EQ(count_caps(r.back_is_cap), 1u);
}

TEST(CutByPlane, LoopCrossingTheRectangleBorderIsReportedAndNotCut) {
  const PolygonMesh m = testcorpus::voxel_mesh(testcorpus::two_towers(2, 4, 4, 2));
  CutPlane plane{{1, 3.5, 1}, {0, 1, 0}, CutRectangle{{0, 0, 1}, 0.5, 3.0}};
  const CutResult r = tools::cut_by_plane(m, plane);
  EXPECT_EQ(r.report.loops_skipped, 1u);
  EXPECT_EQ(r.report.loops_cut, 0u);
  EXPECT_EQ(r.front.face_count() + r.back.face_count(), m.face_count());
  EXPECT_EQ(count_caps(r.front_is_cap) + count_caps(r.back_is_cap), 0u);
}

TEST(CutByPlane, BoundedCutThroughOneArmOfARingSeparatesNothing) {
  const PolygonMesh t = testcorpus::torus(2.0, 0.5, 32, 16);
  // Only the tube crossing at x = +2 lies in the rectangle.
  CutPlane plane{{2, 0, 0.05}, {0, 0, 1}, CutRectangle{{0, 1, 0}, 1.0, 1.0}};
  const CutResult r = tools::cut_by_plane(t, plane);
  EXPECT_EQ(r.report.loops_not_separating, 1u);
  EXPECT_EQ(r.report.loops_cut, 0u);
  EXPECT_EQ(r.front.face_count() + r.back.face_count(), t.face_count());
}

TEST(CutByPlane, RepeatedCutsKeepCapsAndClosure) {
  const PolygonMesh t = testcorpus::torus(2.0, 0.7, 40, 20);
  const CutResult first = tools::cut_by_plane(t, infinite({0, 0.2, 0}, {0, 1, 0}));
  expect_clean_split(t, first);
  tools::CutOptions again;
  again.input_is_cap = &first.back_is_cap;
  const CutPlane second_plane = infinite({0.3, 0, 0}, {1, 0.3, 0});
  const CutResult second = tools::cut_by_plane(first.back, second_plane, again);
  expect_clean_split(first.back, second);
  // The first cut's cap is cut too: its pieces on both sides stay caps, and the new caps join them.
  EXPECT_GT(count_caps(second.front_is_cap), second.report.cap_faces_front);
  EXPECT_GT(count_caps(second.back_is_cap), second.report.cap_faces_back);
  double old_cap_area = 0.0;
  for (int side = 0; side < 2; ++side) {
    const PolygonMesh& m = side ? second.front : second.back;
    const auto& is_cap = side ? second.front_is_cap : second.back_is_cap;
    const auto& src = side ? second.front_source_face : second.back_source_face;
    for (PolygonMesh::Index f = 0; f < m.face_count(); ++f)
      if (is_cap[f] && src[f] != CutResult::kCapFace) old_cap_area += m.face_area(f);
  }
  EXPECT_NEAR(old_cap_area, cap_area(first.back, first.back_is_cap), 1e-9);
  const CutResult third = tools::cut_by_plane(second.front, infinite({1.5, 0, 1}, {0.2, -0.4, 1}));
  expect_clean_split(second.front, third);
}

Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Vec3 v;
  do v = {g(rng), g(rng), g(rng)};
  while (glm::length(v) < 1e-3);
  return glm::normalize(v);
}

void random_plane_property(const PolygonMesh& m, std::uint64_t seed, int planes) {
  std::mt19937_64 rng(seed);
  const tools::Aabb box = m.bounding_box();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < planes; ++i) {
    const Vec3 p = box.min + Vec3(u(rng), u(rng), u(rng)) * box.size();
    const CutPlane plane = infinite(p, random_unit(rng));
    SCOPED_TRACE("plane " + std::to_string(i));
    const CutResult r = tools::cut_by_plane(m, plane);
    expect_clean_split(m, r);
    expect_caps_face_outward(r, plane, 1e-9 * box.diagonal());
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(CutByPlaneProperty, RandomPlanesThroughATorus) { random_plane_property(testcorpus::torus(2.0, 0.6, 36, 18), 7, 200); }
TEST(CutByPlaneProperty, RandomPlanesThroughABox) { random_plane_property(testcorpus::box({-1, 0, 2}, {3, 1, 2.5}), 11, 200); }
TEST(CutByPlaneProperty, RandomPlanesThroughATriangulatedSphere) {
  random_plane_property(testcorpus::triangulated(testcorpus::uv_sphere(1.0, 16, 24)), 13, 200);
}
TEST(CutByPlaneProperty, RandomPlanesThroughATowerWithHole) {
  random_plane_property(testcorpus::voxel_mesh(testcorpus::tower_with_hole(5, 7), 0.3, {10, 0, -4}), 17, 200);
}

TEST(CutByPlane, OpenBoxIsCutAndItsClosedLoopCapped) {
  const PolygonMesh m = testcorpus::open_box({0, 0, 0}, {1, 1, 1});
  const CutResult r = tools::cut_by_plane(m, infinite({0, 0.5, 0}, {0, 1, 0}));
  EXPECT_EQ(r.report.loops_capped, 1u);
  EXPECT_TRUE(r.report.open_chains.empty());
  EXPECT_EQ(r.report.boundary_edges_before, 4u);
  EXPECT_EQ(r.report.back_boundary_edges_after, 0u);   // floor, walls and cap: closed
  EXPECT_EQ(r.report.front_boundary_edges_after, 4u);  // the rim it had
}

TEST(CutByPlane, OpenChainsAreReportedNotCapped) {
  const PolygonMesh m = testcorpus::open_box({0, 0, 0}, {1, 1, 1});
  // Vertical cut: the section is a U, open at the top.
  const CutResult r = tools::cut_by_plane(m, infinite({0.4, 0, 0}, {1, 0, 0}));
  ASSERT_EQ(r.report.open_chains.size(), 1u);
  for (const auto& chain : r.report.open_chains) {
    EXPECT_NEAR(chain.length, 3.0, 1e-12);
    EXPECT_NEAR(chain.gap, 1.0, 1e-12);
    EXPECT_EQ(chain.points.size(), 4u);
  }
  EXPECT_EQ(r.report.loops_capped, 0u);
  EXPECT_EQ(count_caps(r.front_is_cap), 0u);
  EXPECT_EQ(r.report.loops_cut, 1u);
}

TEST(CutByPlane, GapsFromUnweldedVerticesAreBridgedAndCapped) {
  // A box whose -z face does not share the vertical edge at x = z = 0 with the
  // -x face: that edge is stored twice, as unwelded files do.
  PolygonMesh m = testcorpus::box({0, 0, 0}, {1, 1, 1});
  PolygonMesh unwelded;
  for (const Vec3& p : m.positions()) unwelded.add_vertex(p);
  const auto v0 = unwelded.add_vertex(m.position(0)), v2 = unwelded.add_vertex(m.position(2));
  for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) {
    std::vector<PolygonMesh::Index> face(m.face(f).begin(), m.face(f).end());
    if (f == 4)  // -z
      for (auto& v : face) v = v == 0 ? v0 : v == 2 ? v2 : v;
    unwelded.add_face(face);
  }
  const CutPlane plane = infinite({0, 0.5, 0}, {0, 1, 0});
  tools::CutOptions no_bridging;
  no_bridging.gap_tolerance = 0.0;
  const CutResult open = tools::cut_by_plane(unwelded, plane, no_bridging);
  EXPECT_EQ(open.report.open_chains.size(), 1u);
  EXPECT_EQ(open.report.caps_front, 0u);
  const CutResult bridged = tools::cut_by_plane(unwelded, plane);
  EXPECT_EQ(bridged.report.gaps_bridged, 1u);
  EXPECT_TRUE(bridged.report.open_chains.empty());
  EXPECT_EQ(bridged.report.caps_front, 1u);
  EXPECT_NEAR(cap_area(bridged.front, bridged.front_is_cap), 1.0, 1e-12);
  EXPECT_NEAR(tools::mesh_volume(bridged.front) + tools::mesh_volume(bridged.back), 1.0, 1e-12);
}

TEST(CutByPlane, NonManifoldFinDoesNotStopTheBoxBeingCapped) {
  const PolygonMesh m = testcorpus::box_with_fin({0, 0, 0}, {1, 1, 1}, 0.5);
  const CutResult r = tools::cut_by_plane(m, infinite({0, 0.5, 0}, {0, 1, 0}));
  EXPECT_EQ(r.report.caps_front, 1u);
  EXPECT_EQ(r.report.caps_back, 1u);
  EXPECT_NEAR(cap_area(r.front, r.front_is_cap), 1.0, 1e-12);
  EXPECT_EQ(r.report.open_chains.size(), 1u);  // the fin's section
  // Open (the fin), so volumes are taken about one common point: the fin's pieces add up to the fin.
  const Vec3 ref = m.bounding_box().center();
  EXPECT_NEAR(tools::mesh_volume(r.front, ref) + tools::mesh_volume(r.back, ref), tools::mesh_volume(m, ref), 1e-12);
  EXPECT_EQ(check_edges(r.front).non_manifold, 1u);
}

TEST(CutByPlane, BadInputsThrowClearErrors) {
  const PolygonMesh box = testcorpus::box({0, 0, 0}, {1, 1, 1});
  EXPECT_THROW((void)tools::cut_by_plane(box, infinite({0, 0, 0}, {0, 0, 0})), std::invalid_argument);
  EXPECT_THROW((void)tools::cut_by_plane(box, CutPlane{{0, 0, 0}, {0, 1, 0}, CutRectangle{{0, 2, 0}, 1, 1}}),
               std::invalid_argument);
  EXPECT_THROW((void)tools::cut_by_plane(box, CutPlane{{0, 0, 0}, {0, 1, 0}, CutRectangle{{1, 0, 0}, -1, 1}}),
               std::invalid_argument);
  PolygonMesh nan_mesh = box;
  nan_mesh.position(3).y = std::nan("");
  EXPECT_THROW((void)tools::cut_by_plane(nan_mesh, infinite({0, 0.5, 0}, {0, 1, 0})), std::invalid_argument);
  // An infinite coordinate puts the vertex on a side, not on the plane; it
  // must still be refused, and the message must name the vertex.
  PolygonMesh inf_mesh = box;
  inf_mesh.position(5).x = std::numeric_limits<double>::infinity();
  try {
    (void)tools::cut_by_plane(inf_mesh, infinite({0.5, 0, 0}, {1, 0, 0}));
    ADD_FAILURE() << "infinite coordinate accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 5"), std::string::npos) << e.what();
  }
  std::vector<bool> wrong_size(2, false);
  tools::CutOptions options;
  options.input_is_cap = &wrong_size;
  EXPECT_THROW((void)tools::cut_by_plane(box, infinite({0, 0.5, 0}, {0, 1, 0}), options), std::invalid_argument);
  const CutResult empty = tools::cut_by_plane(PolygonMesh{}, infinite({0, 0, 0}, {0, 1, 0}));
  EXPECT_EQ(empty.front.face_count() + empty.back.face_count(), 0u);
}

}  // namespace

namespace {

TEST(CutByPlane, DegenerateFacesDoNotBreakTheCut) {
  PolygonMesh m = testcorpus::box({0, 0, 0}, {1, 1, 1});
  // A zero-area sliver across the plane, a face repeating a vertex, a duplicate face,
  // and a non-convex zero-area polygon that the plane crosses many times.
  const auto a = m.add_vertex({2, 0, 0}), b = m.add_vertex({2, 1, 0}), c = m.add_vertex({2, 0.5, 0});
  m.add_face({a, b, c});
  m.add_face({a, a, b});
  m.add_face(m.face(0));
  std::vector<PolygonMesh::Index> zigzag;
  for (int i = 0; i < 8; ++i) zigzag.push_back(m.add_vertex({3.0 + i, i % 2 ? 1.0 : 0.0, 0}));
  m.add_face(zigzag);
  const CutResult r = tools::cut_by_plane(m, infinite({0, 0.5, 0}, {0, 1, 0}));
  for (const PolygonMesh* part : {&r.front, &r.back})
    for (PolygonMesh::Index f = 0; f < part->face_count(); ++f) {
      EXPECT_GE(part->valence(f), 3u);
      for (auto v : part->face(f)) EXPECT_TRUE(std::isfinite(part->position(v).y));
    }
  EXPECT_EQ(r.report.caps_front, 1u);  // the box still gets its cap
}

}  // namespace

// --- caps of loops alone in their part of the plane ---------------------------
// Such a loop is capped as it stands when it is simple; the simplicity test
// must never let a crossing loop through, at either size it handles (all
// pairs for short loops, a grid for long ones).

std::vector<tools::Vec2> comb_outline(int teeth) {
  std::vector<tools::Vec2> outline = {{0, 0}, {2.0 * teeth - 1.0, 0}};
  for (int t = teeth - 1; t >= 0; --t) {
    outline.push_back({2.0 * t + 1, 3});
    outline.push_back({2.0 * t, 3});
    if (t > 0) outline.push_back({2.0 * t, 1}), outline.push_back({2.0 * t - 1, 1});
  }
  return outline;
}

double outline_area(const std::vector<tools::Vec2>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) a += p[i].x * p[(i + 1) % p.size()].y - p[(i + 1) % p.size()].x * p[i].y;
  return 0.5 * a;
}

TEST(CutByPlaneCaps, LongNonConvexLoopIsCappedAsOneFace) {
  const auto outline = comb_outline(30);  // 118 corners, narrow gaps between teeth
  ASSERT_GT(outline.size(), 100u);
  const PolygonMesh prism = testcorpus::prism(outline, 2.0);
  const CutPlane plane = infinite({0, 0.7, 0}, {0, 1, 0});
  const CutResult r = tools::cut_by_plane(prism, plane);
  expect_clean_split(prism, r);
  expect_caps_face_outward(r, plane, 1e-12);
  EXPECT_EQ(r.report.caps_front, 1u);
  EXPECT_EQ(r.report.cap_faces_front, 1u);  // the loop itself, not its triangles
  EXPECT_EQ(r.report.cap_crossings, 0u);
  EXPECT_NEAR(cap_area(r.front, r.front_is_cap), outline_area(outline), 1e-9);
}

TEST(CutByPlaneCaps, LongStarLoopWithLongEdgesIsCappedExactly) {
  // Spikes across the whole loop: its edges cross many grid cells each.
  std::vector<tools::Vec2> star;
  const int spikes = 40;
  for (int k = 0; k < 2 * spikes; ++k) {
    const double a = M_PI * k / spikes, radius = k % 2 ? 0.05 : 10.0;
    star.push_back({radius * std::cos(a), radius * std::sin(a)});
  }
  const PolygonMesh prism = testcorpus::prism(star, 1.0);
  const CutResult r = tools::cut_by_plane(prism, infinite({0, 0.5, 0}, {0, 1, 0}));
  expect_clean_split(prism, r);
  EXPECT_EQ(r.report.caps_front, 1u);
  EXPECT_EQ(r.report.cap_crossings, 0u);
  EXPECT_NEAR(cap_area(r.back, r.back_is_cap), outline_area(star), 1e-9);
}

// A bow tie: the outline crosses itself once, so its prism intersects itself.
// The cap must cover both lobes (one winds +1, the other -1) with a vertex
// added at the crossing, never the crossing quad as one face.
void expect_figure_eight_caps(const std::vector<tools::Vec2>& outline, double lobes_area) {
  const PolygonMesh prism = testcorpus::prism(outline, 1.0);
  const CutResult r = tools::cut_by_plane(prism, infinite({0, 0.5, 0}, {0, 1, 0}));
  EXPECT_EQ(r.report.loops_capped, 1u);
  EXPECT_EQ(r.report.cap_crossings, 1u);
  EXPECT_EQ(r.report.caps_front, 2u);
  EXPECT_GT(r.report.cap_faces_front, 1u);
  EXPECT_NEAR(cap_area(r.front, r.front_is_cap), lobes_area, 1e-9 * lobes_area);
  EXPECT_NEAR(cap_area(r.back, r.back_is_cap), lobes_area, 1e-9 * lobes_area);
}

TEST(CutByPlaneCaps, ShortSelfCrossingLoopIsCappedAsItsLobes) {
  expect_figure_eight_caps({{0, 0}, {2, 2}, {2, 0}, {0, 2}}, 2.0);  // two triangles of area 1
}

TEST(CutByPlaneCaps, LongSelfCrossingLoopIsCappedAsItsLobes) {
  // The same bow tie with every edge divided into 21 (so no corner lands on
  // the crossing): 84 corners, the grid path.
  const std::vector<tools::Vec2> corners = {{0, 0}, {2, 2}, {2, 0}, {0, 2}};
  std::vector<tools::Vec2> outline;
  for (std::size_t i = 0; i < corners.size(); ++i)
    for (int k = 0; k < 21; ++k) outline.push_back(corners[i] + (corners[(i + 1) % 4] - corners[i]) * (k / 21.0));
  expect_figure_eight_caps(outline, 2.0);
}

// Unwelded input: two vertices at one place, or one a hair past its
// neighbour along the same wall, so the loop runs out and straight back.
// Such a loop is still its own cap, one polygon keeping every corner, so the
// cap shares each wall edge and both parts stay closed.
void expect_one_polygon_cap(const std::vector<tools::Vec2>& outline, double area) {
  const PolygonMesh prism = testcorpus::prism(outline, 1.0);
  const CutResult r = tools::cut_by_plane(prism, infinite({0, 0.5, 0}, {0, 1, 0}));
  expect_clean_split(prism, r);
  EXPECT_EQ(r.report.caps_front, 1u);
  EXPECT_EQ(r.report.cap_faces_front, 1u);
  EXPECT_EQ(r.report.cap_faces_back, 1u);
  EXPECT_EQ(r.report.cap_touching_points, 0u);
  for (PolygonMesh::Index f = 0; f < r.front.face_count(); ++f)
    if (r.front_is_cap[f]) {
      EXPECT_EQ(r.front.face(f).size(), outline.size());
    }
  EXPECT_NEAR(cap_area(r.front, r.front_is_cap), area, 1e-12);
  EXPECT_NEAR(cap_area(r.back, r.back_is_cap), area, 1e-12);
}

TEST(CutByPlaneCaps, LoopWithTwoVerticesAtOnePlaceIsOnePolygon) {
  expect_one_polygon_cap({{0, 0}, {2, 0}, {2, 0}, {2, 2}, {0, 2}}, 4.0);
  // Also where the repeat closes the loop, and on the grid path (30 corners).
  std::vector<tools::Vec2> long_outline;
  for (int k = 0; k < 29; ++k) long_outline.push_back({std::cos(k * 2 * M_PI / 29), std::sin(k * 2 * M_PI / 29)});
  long_outline.push_back(long_outline.front());
  expect_one_polygon_cap(long_outline, outline_area(long_outline));
}

TEST(CutByPlaneCaps, LoopRunningOutAndStraightBackIsOnePolygon) {
  // The top wall runs from (1, 2) past the corner (0, 2) to x = -1e-7 and back.
  expect_one_polygon_cap({{0, 0}, {2, 0}, {2, 2}, {1, 2}, {-1e-7, 2}, {0, 2}}, 4.0);
}

TEST(CutByPlaneCaps, SpikeTouchingTheLoopElsewhereTakesTheGeneralPath) {
  // A U whose inner floor runs back from (1, 1) as far as the outer wall x = 0:
  // the spike's tip lies on another edge, so the loop is not weakly simple.
  const std::vector<tools::Vec2> u = {{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {0, 1}, {1, 1}, {1, 2}, {0, 2}};
  const PolygonMesh prism = testcorpus::prism(u, 1.0);
  const CutResult r = tools::cut_by_plane(prism, infinite({0, 0.5, 0}, {0, 1, 0}));
  EXPECT_EQ(r.report.loops_capped, 1u);
  EXPECT_GT(r.report.cap_touching_points, 0u);
  EXPECT_GT(r.report.cap_faces_front, 1u);  // triangles from the general path
  EXPECT_NEAR(cap_area(r.front, r.front_is_cap), 5.0, 1e-12);
}

TEST(CutByPlaneCaps, LoopsTouchingAtABoxCornerAreCappedTogether) {
  // Two prisms side by side sharing an edge line: their loops touch, so they
  // are capped in one triangulation, which reports the shared points.
  PolygonMesh two = testcorpus::box({0, 0, 0}, {1, 1, 1});
  two.append(testcorpus::box({1, 0, 0}, {2, 1, 1}));
  const CutResult r = tools::cut_by_plane(two, infinite({0, 0.5, 0}, {0, 1, 0}));
  EXPECT_EQ(r.report.loops_capped, 2u);
  EXPECT_EQ(r.report.caps_front, 2u);
  EXPECT_GT(r.report.cap_touching_points, 0u);
  EXPECT_NEAR(cap_area(r.front, r.front_is_cap), 2.0, 1e-12);
}

TEST(CutReport, SumsCountsChainsAndTimes) {
  const PolygonMesh open = testcorpus::open_box({0, 0, 0}, {1, 1, 1});
  const CutResult a = tools::cut_by_plane(open, infinite({0, 0.5, 0}, {0, 1, 0}));
  const CutResult b = tools::cut_by_plane(open, infinite({0.5, 0, 0}, {1, 0, 0}));
  tools::CutReport sum = a.report;
  sum += b.report;
  EXPECT_EQ(sum.split_faces, a.report.split_faces + b.report.split_faces);
  EXPECT_EQ(sum.split_pieces, a.report.split_pieces + b.report.split_pieces);
  EXPECT_EQ(sum.loops_capped, a.report.loops_capped + b.report.loops_capped);
  EXPECT_EQ(sum.open_chains.size(), a.report.open_chains.size() + b.report.open_chains.size());
  EXPECT_GT(sum.open_chains.size(), 0u);
  EXPECT_DOUBLE_EQ(sum.total_ms, a.report.total_ms + b.report.total_ms);
}
