#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "metadata_test_meshes.hpp"
#include "test_support.hpp"
#include "tools/bezier_patch.hpp"
#include "tools/mesh_io.hpp"

using tools::BezierDeformation;
using tools::DeformationError;
using tools::DeformResult;
using tools::PolygonMesh;
using tools::Vec3;
using namespace testmeshes;

namespace {

Index face_with_normal(const PolygonMesh& m, const Vec3& n) {
  for (Index f = 0; f < m.face_count(); ++f)
    if (glm::dot(m.face_normal(f), n) > 0.9999) return f;
  throw std::runtime_error("no face with that normal");
}

BezierDeformation lift_centre(const PolygonMesh& m, Index face, double h, int n = 10, int mres = 10) {
  BezierDeformation d = tools::make_bezier_deformation(m, face, n, mres);
  tools::offset_control_points(d, tools::kCentralControlPoints, h * m.face_normal(face));
  return d;
}

// Prism over a polygon given counter-clockwise in the z=0 plane: bottom,
// top at z=height (one face each) and one quad per side.
PolygonMesh prism(const std::vector<tools::Vec2>& outline, double height = 1.0) {
  PolygonMesh m;
  const Index n = static_cast<Index>(outline.size());
  for (const auto& p : outline) m.add_vertex(Vec3(p.x, p.y, 0.0));
  for (const auto& p : outline) m.add_vertex(Vec3(p.x, p.y, height));
  std::vector<Index> bottom, top;
  for (Index i = 0; i < n; ++i) {
    bottom.push_back(n - 1 - i);
    top.push_back(n + i);
    m.add_face({i, (i + 1) % n, n + (i + 1) % n, n + i});
  }
  m.add_face(bottom);
  m.add_face(top);
  return m;
}

std::vector<tools::Vec2> regular_polygon(int sides, double radius = 1.0) {
  std::vector<tools::Vec2> out;
  for (int i = 0; i < sides; ++i) {
    const double a = 2.0 * std::numbers::pi * i / sides;
    out.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return out;
}

double signed_patch_area(const DeformResult& r, const Vec3& n) {
  double area = 0.0;
  for (Index f = r.report.first_patch_face; f < r.mesh.face_count(); ++f)
    area += 0.5 * glm::dot(tools::newell_vector(r.mesh, f), n);
  return area;
}

// The cubic Bernstein polynomials and the bicubic patch by their
// definitions, as oracles independent of tools::cubic_bernstein and
// tools::BezierPatch.
std::array<double, 4> bernstein(double t) {
  const double s = 1.0 - t;
  return {s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t};
}
Vec3 bezier_point(const tools::ControlNet& net, double u, double v) {
  const auto bu = bernstein(u), bv = bernstein(v);
  Vec3 p(0.0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) p += bu[i] * bv[j] * net[i][j];
  return p;
}
tools::ControlNet moved_net(const tools::ControlNet& net, const tools::ControlNet& offsets) {
  tools::ControlNet out = net;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out[i][j] += offsets[i][j];
  return out;
}

// What must hold for every deformation of a closed mesh.
void expect_watertight_and_fixed_outline(const PolygonMesh& base, const DeformResult& r) {
  const auto before = tools::build_edge_topology(base);
  const auto after = tools::build_edge_topology(r.mesh);
  EXPECT_EQ(after.boundary_edge_count(), before.boundary_edge_count());
  EXPECT_EQ(after.non_manifold_edge_count(), before.non_manifold_edge_count());
  // Base vertices keep index and position: the outline never moves.
  for (Index v = 0; v < base.vertex_count(); ++v) ASSERT_EQ(r.mesh.position(v), base.position(v)) << "vertex " << v;
  for (const Vec3& p : r.mesh.positions()) ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
}

}  // namespace

TEST(BezierPatch, BernsteinBasisAndBilinearNet) {
  for (double t : {0.0, 0.25, 0.5, 0.9, 1.0}) {
    const auto b = tools::cubic_bernstein(t), expected = bernstein(t);
    EXPECT_NEAR(b[0] + b[1] + b[2] + b[3], 1.0, 1e-15);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(b[i], expected[i], 1e-15) << "B" << i << "(" << t << ")";
  }
  EXPECT_DOUBLE_EQ(tools::cubic_bernstein(0.5)[1], 0.375);
  // A net made by bilinear interpolation of four points is that bilinear map.
  const Vec3 p00(0, 0, 0), p10(3, 0, 1), p11(4, 2, 0), p01(-1, 2, 2);
  tools::BezierPatch patch;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double u = i / 3.0, v = j / 3.0;
      patch.control[i][j] = (1 - u) * (1 - v) * p00 + u * (1 - v) * p10 + u * v * p11 + (1 - u) * v * p01;
    }
  for (double u : {0.1, 0.5, 0.8})
    for (double v : {0.0, 0.3, 0.7}) {
      const Vec3 expected = (1 - u) * (1 - v) * p00 + u * (1 - v) * p10 + u * v * p11 + (1 - u) * v * p01;
      EXPECT_NEAR(glm::length(patch.evaluate(u, v) - expected), 0.0, 1e-12);
      EXPECT_NEAR(glm::length(bezier_point(patch.control, u, v) - expected), 0.0, 1e-12);
    }
}

TEST(BezierPatch, ZeroOffsetsReproduceTheFlatFace) {
  const PolygonMesh box = split_box(1, 1, 1);
  const Index top = face_with_normal(box, Vec3(0, 0, 1));
  const DeformResult r = tools::apply_bezier_deformation(box, tools::make_bezier_deformation(box, top));
  EXPECT_TRUE(r.report.four_sided);
  EXPECT_EQ(r.report.patch_faces, 100u);
  EXPECT_EQ(r.mesh.face_count(), 5u + 100u);
  for (Index f = r.report.first_patch_face; f < r.mesh.face_count(); ++f) {
    for (Index v : r.mesh.face(f)) EXPECT_NEAR(r.mesh.position(v).z, 1.0, 1e-12);
    EXPECT_GT(glm::dot(r.mesh.face_normal(f), Vec3(0, 0, 1)), 1.0 - 1e-12);
  }
  EXPECT_NEAR(signed_patch_area(r, Vec3(0, 0, 1)), 1.0, 1e-9);
  // The initial patch: corners at the corners, edge points at thirds.
  const auto& net = r.initial_patch.control;
  EXPECT_NEAR(glm::length(net[1][0] - (2.0 * net[0][0] + net[3][0]) / 3.0), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(net[0][2] - (net[0][0] + 2.0 * net[0][3]) / 3.0), 0.0, 1e-12);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(net[i][j].z, 1.0, 1e-12);
  expect_watertight_and_fixed_outline(box, r);
}

TEST(BezierPatch, LiftingTheCentralPointsLiftsTheCentreByNineSixteenths) {
  const PolygonMesh box = split_box(2, 3, 1);  // top is 2 x 3, made of six quads
  const Index top = face_with_normal(box, Vec3(0, 0, 1));
  const double h = 0.7;
  const DeformResult r = tools::apply_bezier_deformation(box, lift_centre(box, top, h));
  EXPECT_EQ(r.report.region_faces.size(), 6u);
  const Vec3 centre = r.mesh.position(r.grid_vertices[5 * 11 + 5]);
  EXPECT_NEAR(centre.z, 1.0 + 9.0 / 16.0 * h, 1e-12);
  EXPECT_NEAR(centre.x, 1.0, 1e-12);
  EXPECT_NEAR(centre.y, 1.5, 1e-12);
  EXPECT_NEAR(glm::length(bezier_point(r.patch.control, 0.5, 0.5) - centre), 0.0, 1e-12);
  // Every interior grid point rose, by the Bernstein weights' sum there.
  for (int j = 1; j < 10; ++j)
    for (int i = 1; i < 10; ++i) {
      const auto bu = bernstein(i / 10.0), bv = bernstein(j / 10.0);
      EXPECT_NEAR(r.mesh.position(r.grid_vertices[j * 11 + i]).z, 1.0 + h * (bu[1] + bu[2]) * (bv[1] + bv[2]), 1e-12);
    }
  expect_watertight_and_fixed_outline(box, r);
}

TEST(BezierPatch, TopOfASplitBoxStaysWatertight) {
  const PolygonMesh box = split_box(3, 2, 2);
  const Index top = face_with_normal(box, Vec3(0, 0, 1));
  BezierDeformation d = lift_centre(box, top, 0.5, 7, 5);
  d.offsets[1][2] += Vec3(0.2, -0.1, 0.3);  // uneven moves too
  const DeformResult r = tools::apply_bezier_deformation(box, d);
  EXPECT_EQ(r.report.region_faces.size(), 6u);
  EXPECT_EQ(r.report.patch_faces, 35u);
  // The sides of the top (3 + 2 + 3 + 2 quads) take the new outline points.
  EXPECT_EQ(r.report.neighbour_faces_split, 10u);
  expect_watertight_and_fixed_outline(box, r);
  // Each interior edge of the mesh joins exactly two faces.
  const auto topo = tools::build_edge_topology(r.mesh);
  for (Index e = 0; e < topo.edge_count(); ++e) ASSERT_EQ(topo.faces_of(e).size(), 2u);
}

TEST(BezierPatch, CollinearOutlineVerticesAreMergedAndKept) {
  // A box whose sides are split into quads but whose top is one polygon with
  // every vertex of its outline (10, of which 6 collinear).
  PolygonMesh split = split_box(3, 2, 2);
  PolygonMesh box;
  for (const Vec3& p : split.positions()) box.add_vertex(p);
  std::vector<Index> outline;
  auto vertex_at = [&](double x, double y) {
    for (Index v = 0; v < split.vertex_count(); ++v)
      if (split.position(v) == Vec3(x, y, 2)) return v;
    throw std::runtime_error("missing vertex");
  };
  for (int x = 0; x < 3; ++x) outline.push_back(vertex_at(x, 0));
  for (int y = 0; y < 2; ++y) outline.push_back(vertex_at(3, y));
  for (int x = 3; x > 0; --x) outline.push_back(vertex_at(x, 2));
  for (int y = 2; y > 0; --y) outline.push_back(vertex_at(0, y));
  for (Index f = 0; f < split.face_count(); ++f)
    if (glm::dot(split.face_normal(f), Vec3(0, 0, 1)) < 0.5) box.add_face(split.face(f));
  const Index top = box.add_face(outline);
  ASSERT_EQ(tools::build_edge_topology(box).boundary_edge_count(), 0u);

  const DeformResult r = tools::apply_bezier_deformation(box, lift_centre(box, top, 1.0, 4, 4));
  EXPECT_TRUE(r.report.four_sided);
  EXPECT_EQ(r.report.outline_vertices, 10u);
  for (Index c : r.report.corners) {
    const Vec3 p = box.position(c);
    EXPECT_TRUE((p.x == 0 || p.x == 3) && (p.y == 0 || p.y == 2)) << "corner at " << p.x << ", " << p.y;
  }
  // Every outline vertex is still used by the patch.
  for (Index v : outline) {
    bool used = false;
    for (Index f = r.report.first_patch_face; f < r.mesh.face_count() && !used; ++f)
      for (Index w : r.mesh.face(f)) used = used || w == v;
    EXPECT_TRUE(used) << "outline vertex " << v;
  }
  expect_watertight_and_fixed_outline(box, r);
}

TEST(BezierPatch, FinOnAnOutlineEdgeGetsTheNewVerticesToo) {
  // A vertical fin standing on one edge of the top: that edge has three faces.
  PolygonMesh box = split_box(1, 1, 1);
  const Index a = 4, b = 5;  // (0,0,1) and (1,0,1) in the lattice order of split_box
  ASSERT_EQ(box.position(a), Vec3(0, 0, 1));
  ASSERT_EQ(box.position(b), Vec3(1, 0, 1));
  const Index tip = box.add_vertex(Vec3(0.5, 0, 2));
  box.add_face({a, b, tip});
  ASSERT_EQ(tools::build_edge_topology(box).non_manifold_edge_count(), 1u);
  const Index top = face_with_normal(box, Vec3(0, 0, 1));
  const DeformResult r = tools::apply_bezier_deformation(box, lift_centre(box, top, 0.3, 6, 6));
  EXPECT_EQ(r.report.neighbour_faces_split, 5u);  // four sides and the fin
  const auto after = tools::build_edge_topology(r.mesh);
  EXPECT_EQ(after.boundary_edge_count(), tools::build_edge_topology(box).boundary_edge_count());
  // The fin's edge is now six grid segments, each still shared by three faces.
  EXPECT_EQ(after.non_manifold_edge_count(), 6u);
  for (Index e = 0; e < after.edge_count(); ++e)
    if (after.is_non_manifold(e)) {
      EXPECT_EQ(after.faces_of(e).size(), 3u);
      EXPECT_EQ(r.mesh.position(after.edges[e].v0).y, 0.0);
      EXPECT_EQ(r.mesh.position(after.edges[e].v1).z, 1.0);
    }
}

TEST(BezierPatch, ChangingTheResolutionKeepsTheSurface) {
  const PolygonMesh box = split_box(2, 1, 1);
  const Index top = face_with_normal(box, Vec3(0, 0, 1));
  BezierDeformation d = lift_centre(box, top, 0.4);
  d.offsets[2][1] += Vec3(0.1, 0.2, 0.0);
  d.resolution_u = d.resolution_v = 10;
  const DeformResult coarse = tools::apply_bezier_deformation(box, d);
  d.resolution_u = d.resolution_v = 20;
  const DeformResult fine = tools::apply_bezier_deformation(box, d);
  d.resolution_u = d.resolution_v = 64;
  const DeformResult finest = tools::apply_bezier_deformation(box, d);
  EXPECT_EQ(finest.report.patch_faces, 64u * 64u);
  const tools::PreparedBezierDeformation prepared(box, d);
  for (int j = 0; j <= 10; ++j)
    for (int i = 0; i <= 10; ++i) {
      const Vec3 a = coarse.mesh.position(coarse.grid_vertices[j * 11 + i]);
      const Vec3 b = fine.mesh.position(fine.grid_vertices[2 * j * 21 + 2 * i]);
      EXPECT_NEAR(glm::length(a - b), 0.0, 1e-12) << i << ", " << j;
      // The four-sided patch is the Bezier patch of the moved net, by its definition.
      const Vec3 expected = bezier_point(moved_net(coarse.initial_patch.control, d.offsets), i / 10.0, j / 10.0);
      EXPECT_NEAR(glm::length(a - expected), 0.0, 1e-12);
      EXPECT_NEAR(glm::length(prepared.evaluate(i / 10.0, j / 10.0, d.offsets) - expected), 0.0, 1e-12);
    }
  expect_watertight_and_fixed_outline(box, finest);
}

TEST(BezierPatch, NonFourSidedFacesDeformWatertight) {
  const std::vector<tools::Vec2> l_shape{{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
  struct Case {
    const char* name;
    PolygonMesh mesh;
    bool adds_corner;
  };
  std::vector<Case> cases;
  cases.push_back({"pentagon", prism(regular_polygon(5)), false});
  cases.push_back({"hexagon", prism(regular_polygon(6)), false});
  cases.push_back({"L-shape", prism(l_shape), false});
  cases.push_back({"T-shape", prism({{0, 0}, {1, 0}, {1, 2}, {2, 2}, {2, 3}, {-1, 3}, {-1, 2}, {0, 2}}), false});
  cases.push_back({"U-shape", prism({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}), false});
  cases.push_back({"triangle", prism({{0, 0}, {2, 0}, {0.5, 1.5}}), true});
  cases.push_back({"24-gon", cylinder(24), false});
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const PolygonMesh& base = c.mesh;
    const Index top = face_with_normal(base, Vec3(0, 0, 1));
    const double area = base.face_area(top);
    const double height = base.position(base.face(top)[0]).z;

    const DeformResult flat = tools::apply_bezier_deformation(base, tools::make_bezier_deformation(base, top, 12, 12));
    EXPECT_FALSE(flat.report.four_sided);
    EXPECT_EQ(flat.report.added_corner, c.adds_corner);
    EXPECT_NEAR(signed_patch_area(flat, Vec3(0, 0, 1)), area, 1e-9 * area);
    EXPECT_EQ(flat.report.folded_cells, 0u);
    for (Index f = flat.report.first_patch_face; f < flat.mesh.face_count(); ++f) {
      for (Index v : flat.mesh.face(f)) ASSERT_NEAR(flat.mesh.position(v).z, height, 1e-12);
      // No cell folds over: each keeps the face's orientation.
      EXPECT_GT(glm::dot(tools::newell_vector(flat.mesh, f), Vec3(0, 0, 1)), 0.0) << "cell " << f;
    }
    expect_watertight_and_fixed_outline(base, flat);

    const DeformResult lifted = tools::apply_bezier_deformation(base, lift_centre(base, top, 0.5, 12, 12));
    expect_watertight_and_fixed_outline(base, lifted);
    double highest = 0.0;
    for (Index v : lifted.grid_vertices) highest = std::max(highest, lifted.mesh.position(v).z - height);
    EXPECT_NEAR(highest, 9.0 / 16.0 * 0.5, 1e-9);  // the displacement peaks at the patch centre
  }
}

TEST(BezierPatch, TriangleCornerIsInsertedIntoTheNeighbour) {
  const PolygonMesh base = prism({{0, 0}, {3, 0}, {1, 1}});
  const Index top = face_with_normal(base, Vec3(0, 0, 1));
  const DeformResult r = tools::apply_bezier_deformation(base, lift_centre(base, top, 0.3, 1, 1));
  ASSERT_TRUE(r.report.added_corner);
  // One cell; the new corner sits in the middle of the longest side (the base, length 3).
  EXPECT_EQ(r.report.patch_faces, 1u);
  const Index added = r.report.corners[0] >= base.vertex_count()   ? r.report.corners[0]
                      : r.report.corners[1] >= base.vertex_count() ? r.report.corners[1]
                      : r.report.corners[2] >= base.vertex_count() ? r.report.corners[2]
                                                                   : r.report.corners[3];
  ASSERT_GE(added, base.vertex_count());
  EXPECT_NEAR(glm::length(r.mesh.position(added) - Vec3(1.5, 0, 1)), 0.0, 1e-12);
  EXPECT_EQ(r.report.neighbour_faces_split, 1u);
  expect_watertight_and_fixed_outline(base, r);
}

TEST(BezierPatch, ReapplyingAfterMovingTheComponentMovesTheResult) {
  const PolygonMesh box = split_box(2, 2, 1);
  const Index top = face_with_normal(box, Vec3(0, 0, 1));
  const BezierDeformation d = lift_centre(box, top, 0.25);
  const DeformResult here = tools::apply_bezier_deformation(box, d);
  PolygonMesh moved = box;
  const Vec3 shift(10.0, -3.0, 2.5);
  for (Vec3& p : moved.positions()) p += shift;
  const DeformResult there = tools::apply_bezier_deformation(moved, d);
  ASSERT_EQ(here.mesh.vertex_count(), there.mesh.vertex_count());
  for (Index v = 0; v < here.mesh.vertex_count(); ++v)
    EXPECT_NEAR(glm::length(there.mesh.position(v) - (here.mesh.position(v) + shift)), 0.0, 1e-12);
}

TEST(BezierPatch, KeepsTexturesOfAffinelyMappedFaces) {
  PolygonMesh box = split_box(1, 1, 1);
  std::vector<tools::Vec2> uvs;
  for (Index f = 0; f < box.face_count(); ++f)
    for (Index v : box.face(f)) uvs.emplace_back(box.position(v).x * 2.0, box.position(v).y + 0.5);
  box.set_corner_uvs(uvs);
  const Index top = face_with_normal(box, Vec3(0, 0, 1));
  const DeformResult r = tools::apply_bezier_deformation(box, lift_centre(box, top, 0.5, 4, 4));
  ASSERT_TRUE(r.mesh.has_uvs());
  for (Index f = r.report.first_patch_face; f < r.mesh.face_count(); ++f) {
    const auto verts = r.mesh.face(f);
    for (std::size_t i = 0; i < verts.size(); ++i) {
      const tools::Vec2 uv = r.mesh.corner_uvs()[r.mesh.first_corner(f) + i];
      const Vec3 p = r.mesh.position(verts[i]);
      EXPECT_NEAR(uv.x, p.x * 2.0, 1e-9);
      EXPECT_NEAR(uv.y, p.y + 0.5, 1e-9);
    }
  }
}

TEST(BezierPatch, RefusesWhatItCannotDeform) {
  auto expect_refusal = [](const PolygonMesh& m, const BezierDeformation& d, const std::string& words) {
    try {
      (void)tools::apply_bezier_deformation(m, d);
      ADD_FAILURE() << "no refusal, expected one mentioning '" << words << "'";
    } catch (const DeformationError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  BezierDeformation d;

  // A ring of quads: its region has a hole.
  const PolygonMesh ring = flat_cells({{0, 0}, {1, 0}, {2, 0}, {0, 1}, {2, 1}, {0, 2}, {1, 2}, {2, 2}});
  d.seed_face = 0;
  expect_refusal(ring, d, "hole");

  // A keyhole polygon: a hole within a single face.
  PolygonMesh keyhole;
  for (Vec3 p : {Vec3(0, 0, 0), Vec3(3, 0, 0), Vec3(3, 3, 0), Vec3(0, 3, 0), Vec3(1, 1, 0), Vec3(1, 2, 0),
                 Vec3(2, 2, 0), Vec3(2, 1, 0)})
    keyhole.add_vertex(p);
  keyhole.add_face({0, 1, 2, 3, 0, 4, 5, 6, 7, 4});
  expect_refusal(keyhole, d, "hole");

  // Degenerate: a collinear triangle.
  PolygonMesh sliver;
  for (Vec3 p : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0)}) sliver.add_vertex(p);
  sliver.add_face({0, 1, 2});
  expect_refusal(sliver, d, "degenerate");

  // Not flat: a warped quad.
  PolygonMesh warped;
  for (Vec3 p : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0.3), Vec3(0, 1, 0)}) warped.add_vertex(p);
  warped.add_face({0, 1, 2, 3});
  expect_refusal(warped, d, "not flat");

  const PolygonMesh box = split_box(1, 1, 1);
  d.seed_face = 99;
  expect_refusal(box, d, "no such face");
  d = tools::make_bezier_deformation(box, 0);
  d.offsets[0][1] = Vec3(0, 0, 1);
  expect_refusal(box, d, "boundary");
  d.offsets[0][1] = Vec3(0.0);
  d.offsets[1][1] = Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  expect_refusal(box, d, "not finite");
  d.offsets[1][1] = Vec3(0.0);
  d.resolution_u = 0;
  expect_refusal(box, d, "resolution");
  d.resolution_u = tools::kMaxBezierResolution + 1;
  expect_refusal(box, d, "resolution");
  d.resolution_u = 10;
  d.corners = {d.corners[1], d.corners[0], d.corners[2], d.corners[3]};
  expect_refusal(box, d, "counter-clockwise");
  d.corners = {0, 1, 2, 7};
  expect_refusal(box, d, "not on the outline");

  // The recorded region no longer matches: the top was split since.
  const PolygonMesh one_quad_top = split_box(1, 1, 1);
  const BezierDeformation recorded =
      tools::make_bezier_deformation(one_quad_top, face_with_normal(one_quad_top, Vec3(0, 0, 1)));
  PolygonMesh changed = split_box(2, 1, 1);
  BezierDeformation stale = recorded;
  stale.seed_face = face_with_normal(changed, Vec3(0, 0, 1));
  stale.corners = {BezierDeformation::kNone, BezierDeformation::kNone, BezierDeformation::kNone,
                   BezierDeformation::kNone};
  expect_refusal(changed, stale, "changed");
}

TEST(BezierPatch, OffsetHelperRejectsIndicesOutsideTheNet) {
  BezierDeformation d;
  const std::array<tools::ControlIndex, 1> bad{{{4, 0}}};
  EXPECT_THROW(tools::offset_control_points(d, bad, Vec3(1.0)), std::out_of_range);
  tools::offset_control_points(d, tools::kCentralControlPoints, Vec3(0, 0, 2));
  EXPECT_EQ(d.offsets[1][1], Vec3(0, 0, 2));
  EXPECT_EQ(d.offsets[2][2], Vec3(0, 0, 2));
  EXPECT_EQ(d.offsets[0][0], Vec3(0.0));
}

TEST(BezierPatch, DeformsFacesOfARealModelWatertight) {
  REQUIRE_MODELS();
  const PolygonMesh house = tools::import_mesh(testsupport::model_path("quaternius-house1/House1.fbx")).mesh;
  const auto topo = tools::build_edge_topology(house);
  const auto regions = tools::find_planar_regions(house, topo);
  std::vector<std::size_t> by_area(regions.size());
  for (std::size_t r = 0; r < by_area.size(); ++r) by_area[r] = r;
  std::sort(by_area.begin(), by_area.end(), [&](std::size_t a, std::size_t b) { return regions[a].area > regions[b].area; });
  const double size = house.bounding_box().diagonal();
  std::size_t deformed = 0, refused = 0;
  for (const std::size_t r : by_area) {
    const auto region = regions[r];
    if (deformed == 5) break;
    const Index seed = region.faces.front();
    try {
      BezierDeformation d = tools::make_bezier_deformation(house, seed, 16, 16);
      tools::offset_control_points(d, tools::kCentralControlPoints, 0.05 * size * region.normal);
      const DeformResult r = tools::apply_bezier_deformation(house, d);
      expect_watertight_and_fixed_outline(house, r);
      ++deformed;
    } catch (const DeformationError& e) {
      ++refused;  // holes, touching outlines: refused with a reason
      EXPECT_NE(std::string(e.what()).find("face " + std::to_string(seed)), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(deformed, 5u) << refused << " refused";
}
