#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <numbers>
#include <random>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "snap_meshes.hpp"
#include "test_support.hpp"
#include "tools/cut_by_plane.hpp"
#include "tools/mesh_io.hpp"
#include "tools/snap_faces.hpp"

using tools::DirectionSource;
using tools::PolygonMesh;
using tools::SnapOptions;
using tools::SnapResult;
using tools::Transform;
using tools::Vec2;
using tools::Vec3;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

SnapOptions no_resize() {
  SnapOptions o;
  o.auto_resize = tools::AutoResize::off;
  return o;
}

// The invariants of any snap, checked against the slave's new transform
// applied to its own local face (independent of the result's world copies).
void expect_snapped(const SnapResult& r, const tools::SnapComponent& slave, double diag) {
  const auto& region = slave.regions[r.faces.slave.region];
  const Vec3 moved_centroid = r.slave_transform.apply_point(region.centroid);
  const Vec3 moved_normal = r.slave_transform.apply_normal(region.normal);
  EXPECT_NEAR(glm::dot(moved_normal, r.master_face.normal), -1.0, 1e-9);
  EXPECT_LT(glm::length(moved_centroid - r.master_face.centroid), 1e-9 * diag);
  // Every vertex of the slave face lies in the master face's plane.
  for (const auto& loop : region.boundary_loops)
    for (auto v : loop) {
      const Vec3 p = r.slave_transform.apply_point(slave.mesh->position(v));
      EXPECT_NEAR(glm::dot(p - r.master_face.centroid, r.master_face.normal), 0.0, 1e-9 * diag);
    }
}

// Brute force over the two faces' outlines in world space, not the result's
// own measures: every slave edge parallels some master edge, and (when
// `inside`) every slave corner lies within the convex master face.
void expect_edges_aligned(const SnapResult& r, const tools::SnapComponent& master, const tools::SnapComponent& slave,
                          bool inside, double diag) {
  auto world_loop = [](const tools::SnapComponent& c, std::size_t region, const Transform& t) {
    std::vector<Vec3> out;
    for (auto v : c.regions[region].boundary_loops[0]) out.push_back(t.apply_point(c.mesh->position(v)));
    return out;
  };
  const std::vector<Vec3> m = world_loop(master, r.faces.master.region, master.transform);
  const std::vector<Vec3> s = world_loop(slave, r.faces.slave.region, r.slave_transform);
  ASSERT_GE(m.size(), 3u);
  ASSERT_GE(s.size(), 3u);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec3 e = s[(i + 1) % s.size()] - s[i];
    if (glm::length(e) < 1e-9 * diag) continue;
    double best = 1.0;
    for (std::size_t j = 0; j < m.size(); ++j) {
      const Vec3 f = m[(j + 1) % m.size()] - m[j];
      if (glm::length(f) > 1e-9 * diag) best = std::min(best, glm::length(glm::cross(glm::normalize(e), glm::normalize(f))));
    }
    EXPECT_LT(best, 1e-9) << "slave edge " << i << " parallels no master edge";
  }
  if (!inside) return;
  const Vec3 n = r.master_face.normal;
  for (const Vec3& p : s)
    for (std::size_t j = 0; j < m.size(); ++j) {
      // Outward test against each master edge (loops run counter-clockwise about n).
      const Vec3 edge = m[(j + 1) % m.size()] - m[j];
      EXPECT_GE(glm::dot(glm::cross(edge, p - m[j]), n), -1e-9 * diag) << "slave corner outside the master face";
    }
}

// Master: a 2 x 2 x 1 box at the origin; slave above it turned by `yaw` about z.
struct StackedPair {
  PolygonMesh master_mesh = snaptest::grid_box(Vec3(2, 2, 1), 2);
  PolygonMesh slave_mesh;
  tools::SnapComponent master, slave;
  StackedPair(PolygonMesh slave_shape, double yaw, Vec3 offset = Vec3(0.1, -0.05, 2.0))
      : slave_mesh(std::move(slave_shape)) {
    master = tools::make_snap_component(master_mesh);
    Transform t = Transform::from_rotation(glm::angleAxis(yaw, Vec3(0, 0, 1)));
    t.translation = offset;
    slave = tools::make_snap_component(slave_mesh, t);
  }
};

}  // namespace

TEST(SnapFaces, BoxesUnderRandomPlacementsEndCoplanarOpposedAndAligned) {
  std::mt19937 rng(12345);
  const PolygonMesh box = snaptest::grid_box(Vec3(2, 1.5, 1), 3);
  const PolygonMesh cube = snaptest::grid_box(Vec3(0.7, 0.7, 0.7), 2);
  const auto master_geometry = tools::make_snap_component(box);
  const auto slave_geometry = tools::make_snap_component(cube);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 40; ++trial) {
    auto master = master_geometry;
    auto slave = slave_geometry;
    master.transform = snaptest::random_rigid(rng, 20.0);
    slave.transform = snaptest::random_rigid(rng, 0.0);
    if (trial % 2) slave.transform.scale = Vec3(1.3, 0.6, 1.0);  // per-axis scale survives the snap
    const Vec3 dir = glm::normalize(Vec3(g(rng), g(rng), g(rng)));
    slave.transform.translation = master.transform.translation + 4.0 * dir;
    for (const auto resize : {tools::AutoResize::off, tools::AutoResize::fit_inside}) {
      SnapOptions options;
      options.auto_resize = resize;
      const SnapResult r = tools::snap_faces(master, slave, options);
      expect_snapped(r, slave, 3.0);
      // Dominant edges agree: every slave outline edge parallels a master edge.
      EXPECT_LT(r.fit.residual_angle, 1e-9) << "trial " << trial;
      {
        SCOPED_TRACE("trial " + std::to_string(trial));
        expect_edges_aligned(r, master, slave, resize == tools::AutoResize::fit_inside, 3.0);
      }
      if (resize == tools::AutoResize::off) {
        EXPECT_DOUBLE_EQ(r.scale, 1.0);
        EXPECT_NEAR(r.slave_face.area, r.faces.slave.area, 1e-12);
      } else {
        // Fitted inside: the master covers all of the slave face, and the two
        // touch along one axis (extent ratio 1 on that axis).
        EXPECT_NEAR(r.fit.slave_covered, 1.0, 1e-9) << "trial " << trial;
      }
      EXPECT_NEAR(r.slave_transform.scale.x / r.scale, slave.transform.scale.x, 1e-12);
    }
  }
}

TEST(SnapFaces, SecondPhaseTakesTheTurnNearestTheCurrentOrientation) {
  // A square face has 4-fold symmetry: a slave turned 30 deg turns back 30,
  // one turned 50 deg goes on by 40 to the next equivalent position.
  for (const auto& [yaw, expected] : {std::pair{30.0, -30.0}, {50.0, 40.0}, {-44.0, 44.0}, {-46.0, -44.0}}) {
    StackedPair pair(snaptest::grid_box(Vec3(1, 1, 0.5), 1), yaw * kDeg);
    const SnapResult r = tools::snap_faces(pair.master, pair.slave, no_resize());
    EXPECT_NEAR(r.phase2_angle, expected * kDeg, 1e-9) << "yaw " << yaw;
    EXPECT_EQ(r.slave_face.direction.order, 4);
    expect_snapped(r, pair.slave, 3.0);
  }
  // A 2:1 rectangle has only 2-fold symmetry: long side onto long side.
  PolygonMesh long_master = snaptest::grid_box(Vec3(4, 2, 1), 1);
  for (const auto& [yaw, expected] : {std::pair{100.0, 80.0}, {60.0, -60.0}, {-170.0, -10.0}}) {
    StackedPair pair(snaptest::grid_box(Vec3(2, 1, 0.5), 1), yaw * kDeg);
    pair.master = tools::make_snap_component(long_master);
    const SnapResult r = tools::snap_faces(pair.master, pair.slave, no_resize());
    EXPECT_NEAR(r.phase2_angle, expected * kDeg, 1e-9) << "yaw " << yaw;
    EXPECT_EQ(r.master_face.direction.order, 2);
    EXPECT_EQ(r.slave_face.direction.order, 2);
    // The slave's long side (its local x) ends along the master's (world x).
    const Vec3 long_side = r.slave_transform.apply_vector(Vec3(1, 0, 0));
    EXPECT_NEAR(std::abs(glm::normalize(long_side).x), 1.0, 1e-9);
  }
}

TEST(SnapFaces, AntiparallelNormalsAreFlippedExactly) {
  // The slave's face towards the master initially points the same way as the
  // master's (the slave is upside down in a way the arc must undo by a half-turn).
  const PolygonMesh master_mesh = snaptest::grid_box(Vec3(2, 2, 1), 1);
  const PolygonMesh wedge = snaptest::prism(snaptest::rectangle(1, 1), 0.5);
  auto master = tools::make_snap_component(master_mesh);
  // Slave below the master: its top face (+z) faces the master's bottom (-z): parallel case.
  auto slave = tools::make_snap_component(wedge, Transform::from_translation(Vec3(0, 0, -3)));
  SnapResult r = tools::snap_faces(master, slave, no_resize());
  EXPECT_NEAR(r.phase1_angle, 0.0, 1e-12);
  expect_snapped(r, slave, 3.0);
  // Now give the slave's face the same normal as the master's: a 180 degree arc.
  tools::AttachableFaces faces = tools::find_attachable_faces(master, slave);
  faces.slave.normal = faces.master.normal;
  r = tools::snap_attachable_faces(faces, slave.transform, no_resize());
  EXPECT_NEAR(r.phase1_angle, std::numbers::pi, 1e-12);
  EXPECT_NEAR(glm::dot(r.rotation * faces.slave.normal, -faces.master.normal), 1.0, 1e-12);
}

TEST(SnapFaces, RegularPrismsMatchTheirSymmetryOrder) {
  for (const int n : {6, 5, 32}) {
    const PolygonMesh master_mesh = snaptest::prism(snaptest::regular_polygon(n, 1.0), 1.0);
    const PolygonMesh slave_mesh = snaptest::prism(snaptest::regular_polygon(n, 1.0), 0.5);
    auto master = tools::make_snap_component(master_mesh);
    // Edge lines alone cannot tell an odd n-gon from the same n-gon turned by
    // 180/n degrees (a triangle pointing up or down), so the nearest turn
    // lands on the congruent position only from within 90/n degrees of it.
    const int expected_order = n % 2 ? 2 * n : n;  // edge lines of an odd n-gon repeat every 180/n degrees
    const double yaw = 0.3 * (2.0 * std::numbers::pi / expected_order);
    Transform t = Transform::from_rotation(glm::angleAxis(yaw, Vec3(0, 0, 1)));
    t.translation = Vec3(0.05, 0, 3);
    auto slave = tools::make_snap_component(slave_mesh, t);
    const SnapResult r = tools::snap_faces(master, slave, no_resize());
    EXPECT_EQ(r.master_face.direction.order, expected_order) << n;
    EXPECT_EQ(r.master_face.direction.source, DirectionSource::edge_histogram);
    // Nearest equivalent turn: back by yaw, or on to the next line direction.
    const double period = 2.0 * std::numbers::pi / expected_order;
    const double want = std::remainder(-yaw, period);
    EXPECT_NEAR(r.phase2_angle, want, 1e-9) << n;
    expect_snapped(r, slave, 3.0);
    EXPECT_NEAR(r.fit.master_covered, 1.0, 1e-9) << n;  // the n-gons coincide
    EXPECT_NEAR(r.fit.slave_covered, 1.0, 1e-9) << n;
    EXPECT_NEAR(r.fit.residual_offset, 0.0, 1e-9) << n;
  }
}

TEST(SnapFaces, EllipticFacesWithoutAnEdgePeakAlignByPrincipalAxes) {
  // A 2:1 ellipse sampled at 40 uneven angles: no edge direction dominates,
  // but the area's second moments have a clear major axis.
  std::vector<Vec2> ellipse;
  for (int i = 0; i < 40; ++i) {
    const double a = 2.0 * std::numbers::pi * (i + 0.35 * std::sin(3.0 * i)) / 40.0;
    ellipse.emplace_back(2.0 * std::cos(a), std::sin(a));
  }
  const PolygonMesh master_mesh = snaptest::prism(ellipse, 1.0);
  const PolygonMesh slave_mesh = snaptest::prism(ellipse, 0.3);
  auto master = tools::make_snap_component(master_mesh);
  for (const double yaw : {70.0, -20.0, 135.0}) {
    Transform t = Transform::from_rotation(glm::angleAxis(yaw * kDeg, Vec3(0, 0, 1)));
    t.translation = Vec3(0, 0.1, 3);
    auto slave = tools::make_snap_component(slave_mesh, t);
    const SnapResult r = tools::snap_faces(master, slave, no_resize());
    EXPECT_EQ(r.master_face.direction.source, DirectionSource::pca);
    EXPECT_EQ(r.slave_face.direction.source, DirectionSource::pca);
    EXPECT_NEAR(r.phase2_angle, std::remainder(-yaw * kDeg, std::numbers::pi), 1e-9) << yaw;
    expect_snapped(r, slave, 5.0);
    // The sampled ellipse is not centrally symmetric: only the turn back
    // (not the half-turn beyond it) makes the outlines coincide.
    if (std::abs(yaw) < 90.0)
      EXPECT_NEAR(r.fit.master_covered, 1.0, 1e-9);
    else
      EXPECT_GT(r.fit.master_covered, 0.95);
  }
}

TEST(SnapFaces, FramesWithHolesCoverEachOtherExactly) {
  const PolygonMesh frame = snaptest::square_frame(3.0, 1.0);
  auto master = tools::make_snap_component(frame);
  Transform t = Transform::from_rotation(glm::angleAxis(10.0 * kDeg, Vec3(0, 0, 1)));
  t.translation = Vec3(2.5, 0.5, 3.0);
  auto slave = tools::make_snap_component(frame, t);
  const SnapResult r = tools::snap_faces(master, slave);
  ASSERT_EQ(r.master_face.boundary.size(), 2u);
  ASSERT_EQ(r.slave_face.boundary.size(), 2u);
  EXPECT_NEAR(r.phase2_angle, -10.0 * kDeg, 1e-9);
  EXPECT_NEAR(r.scale, 1.0, 1e-12);
  EXPECT_NEAR(r.fit.master_covered, 1.0, 1e-9);
  EXPECT_NEAR(r.fit.slave_covered, 1.0, 1e-9);
  expect_snapped(r, slave, 5.0);
  // Turned by 45 degrees instead, the holes' overlap is known: the frames
  // (area 8) share the octagon-shaped intersection of two squares of side 3
  // minus the union of the holes.
  Transform turned = Transform::from_rotation(glm::angleAxis(45.0 * kDeg, Vec3(0, 0, 1)));
  turned.translation = Vec3(3.0, 0.0, 2.0);  // the line crosses both frames, not their holes
  auto slave45 = tools::make_snap_component(frame, turned);
  SnapOptions keep;
  keep.align_edges = false;
  keep.auto_resize = tools::AutoResize::off;
  const SnapResult r45 = tools::snap_faces(master, slave45, keep);
  // Two squares of side a turned 45 degrees about one centre meet in a
  // regular octagon of inradius a / 2, area 2 a^2 tan(22.5 deg).
  auto square_overlap = [](double a) { return 2.0 * a * a * std::tan(std::numbers::pi / 8.0); };
  const double outer = square_overlap(3.0);
  const double holes_union = 2.0 * 1.0 - square_overlap(1.0);
  const double expected = outer - holes_union;
  EXPECT_NEAR(r45.fit.master_covered, expected / 8.0, 1e-9);
  EXPECT_NEAR(r45.fit.slave_covered, expected / 8.0, 1e-9);
}

TEST(SnapFaces, IncompatibleFacesAreAlignedAndScored) {
  // A unit square centred on a 2 x 2 square, no resize.
  {
    StackedPair pair(snaptest::grid_box(Vec3(1, 1, 1), 2), 0.2);
    const SnapResult r = tools::snap_faces(pair.master, pair.slave, no_resize());
    EXPECT_NEAR(r.fit.slave_covered, 1.0, 1e-12);
    EXPECT_NEAR(r.fit.master_covered, 0.25, 1e-12);
    EXPECT_NEAR(r.fit.residual_angle, 0.0, 1e-12);
    EXPECT_NEAR(r.fit.residual_offset, 0.5, 1e-12);  // each corner 0.5 from the master outline
  }
  // An equilateral triangle (side 1) on the same square: its edges at 0, 60
  // and 120 degrees against the square's 0 and 90: mean residual 20 degrees.
  {
    StackedPair pair(snaptest::prism(snaptest::regular_polygon(3, 1.0 / std::sqrt(3.0), 0.4), 0.5), 0.0);
    const SnapResult r = tools::snap_faces(pair.master, pair.slave, no_resize());
    expect_snapped(r, pair.slave, 3.0);
    EXPECT_EQ(r.slave_face.direction.order, 6);
    EXPECT_NEAR(r.fit.slave_covered, 1.0, 1e-12);
    EXPECT_NEAR(r.fit.master_covered, std::sqrt(3.0) / 4.0 / 4.0, 1e-12);
    EXPECT_NEAR(r.fit.residual_angle, 20.0 * kDeg, 1e-9);
  }
}

TEST(SnapFaces, AutoResizeModes) {
  // 2 x 1 slave face on the 2 x 2 master face.
  const PolygonMesh slab = snaptest::grid_box(Vec3(2, 1, 0.5), 1);
  {
    StackedPair pair(slab, 0.1);
    const SnapResult r = tools::snap_faces(pair.master, pair.slave, no_resize());
    EXPECT_DOUBLE_EQ(r.scale, 1.0);
    EXPECT_NEAR(r.fit.master_covered, 0.5, 1e-12);
  }
  {
    StackedPair pair(slab, 0.1);
    SnapOptions o;  // fit_inside is the default
    const SnapResult r = tools::snap_faces(pair.master, pair.slave, o);
    EXPECT_NEAR(r.scale, 1.0, 1e-12);  // the long side already spans the master
    EXPECT_NEAR(r.fit.slave_covered, 1.0, 1e-12);
  }
  {
    StackedPair pair(snaptest::grid_box(Vec3(0.5, 0.5, 0.5), 1), 0.1);
    const SnapResult r = tools::snap_faces(pair.master, pair.slave);
    EXPECT_NEAR(r.scale, 4.0, 1e-12);  // Figure 7: the small part grows to the master face
    EXPECT_NEAR(r.fit.master_covered, 1.0, 1e-12);
    EXPECT_NEAR(r.fit.slave_covered, 1.0, 1e-12);
    expect_snapped(r, pair.slave, 3.0);
    EXPECT_NEAR(r.slave_transform.scale.x, 4.0, 1e-12);
  }
  {
    StackedPair pair(slab, 0.1);
    SnapOptions o;
    o.auto_resize = tools::AutoResize::match_area;
    const SnapResult r = tools::snap_faces(pair.master, pair.slave, o);
    EXPECT_NEAR(r.scale, std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(r.slave_face.area, 4.0, 1e-12);
  }
}

TEST(SnapFaces, DragSnapsOnlyWhenHeldCloseAndFacing) {
  const PolygonMesh master_mesh = snaptest::grid_box(Vec3(2, 2, 2), 2);
  const PolygonMesh cube = snaptest::grid_box(Vec3(1.0), 2);
  const auto master = tools::make_snap_component(master_mesh);
  const auto slave = tools::make_snap_component(cube);
  auto at = [](double gap, double tilt_deg) {
    Transform t = Transform::from_rotation(glm::angleAxis(tilt_deg * kDeg, Vec3(1, 0, 0)));
    t.translation = Vec3(0.05, 0.02, 1.0 + 0.5 + gap);
    return t;
  };
  // Threshold 0.25 * min diameter = 0.25 * sqrt(2) = 0.354 for the cube's face.
  const auto near = tools::snap_while_dragging(master, slave, at(0.2, 3.0));
  ASSERT_TRUE(near.has_value());
  expect_snapped(near->snap, slave, 3.0);
  ASSERT_EQ(near->master_outline.size(), 1u);
  EXPECT_EQ(near->master_outline[0].size(), 4u);
  ASSERT_EQ(near->slave_outline.size(), 1u);
  for (const Vec3& p : near->slave_outline[0]) EXPECT_NEAR(p.z, 1.0, 1e-9);
  EXPECT_TRUE(std::isnan(near->snap.fit.master_covered));  // not on every mouse move unless asked
  SnapOptions with_fit;
  with_fit.fit_while_dragging = true;
  const auto scored = tools::snap_while_dragging(master, slave, at(0.2, 0.0), with_fit);
  ASSERT_TRUE(scored.has_value());
  EXPECT_NEAR(scored->snap.fit.slave_covered, 1.0, 1e-9);  // fit_inside: the cube face grows to 2 x 2
  EXPECT_NEAR(scored->snap.fit.master_covered, 1.0, 1e-9);
  EXPECT_FALSE(tools::snap_while_dragging(master, slave, at(0.5, 3.0)).has_value());
  EXPECT_FALSE(tools::snap_while_dragging(master, slave, at(2.0, 0.0)).has_value());
  // Normals: within a 10 degree cone only.
  SnapOptions strict;
  strict.drag_max_normal_angle_radians = 10.0 * kDeg;
  EXPECT_TRUE(tools::snap_while_dragging(master, slave, at(0.1, 5.0), strict).has_value());
  EXPECT_FALSE(tools::snap_while_dragging(master, slave, at(0.1, 30.0), strict).has_value());
  // A pose with no centroid line gives nothing rather than an exception.
  Transform inside;
  EXPECT_FALSE(tools::snap_while_dragging(master, slave, inside).has_value());
}

TEST(SnapFaces, DominantDirectionOfBasicShapes) {
  const SnapOptions o;
  auto square = [](double a, double turn) {
    std::vector<Vec2> p;
    for (const Vec2& q : snaptest::rectangle(a, a)) {
      p.emplace_back(std::cos(turn) * q.x - std::sin(turn) * q.y, std::sin(turn) * q.x + std::cos(turn) * q.y);
    }
    return p;
  };
  const auto d = tools::dominant_direction({square(1.0, 0.3)}, o);
  EXPECT_EQ(d.order, 4);
  EXPECT_NEAR(std::remainder(d.angle - 0.3, std::numbers::pi / 2), 0.0, 1e-12);
  // Subdividing edges (collinear vertices) changes nothing.
  std::vector<Vec2> fine;
  const auto s = square(1.0, 0.3);
  for (std::size_t i = 0; i < 4; ++i)
    for (int k = 0; k < 7; ++k) fine.push_back(s[i] + (s[(i + 1) % 4] - s[i]) * (k / 7.0));
  const auto df = tools::dominant_direction({fine}, o);
  EXPECT_EQ(df.order, 4);
  EXPECT_NEAR(df.angle, d.angle, 1e-12);
  // No edges, no direction.
  EXPECT_EQ(tools::dominant_direction({}, o).source, DirectionSource::none);
}

TEST(SnapFaces, RealModelSnapsOntoABox) {
  REQUIRE_MODELS();
  const auto model = tools::import_mesh(testsupport::model_path("kenney-castle-kit/towerSquareBase.fbx"));
  const double diag = model.mesh.bounding_box().diagonal();
  const PolygonMesh base = snaptest::grid_box(Vec3(diag, diag, 0.2 * diag), 8);
  const auto master = tools::make_snap_component(base);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 5; ++trial) {
    Transform t = snaptest::random_rigid(rng, 0.0);
    t.translation = Vec3(0.05 * diag, 0.0, 2.0 * diag);
    auto slave = tools::make_snap_component(model.mesh, t);
    const SnapResult r = tools::snap_faces(master, slave);
    expect_snapped(r, slave, diag);
    EXPECT_GT(r.fit.slave_covered, 0.0);
    EXPECT_LE(r.fit.master_covered, 1.0);
  }
}

TEST(SnapFaces, BadInputsGiveClearErrors) {
  const PolygonMesh box = snaptest::grid_box(Vec3(1.0), 1);
  auto master = tools::make_snap_component(box);
  auto slave = tools::make_snap_component(box, Transform::from_translation(Vec3(0, 0, 3)));
  auto bad = slave;
  bad.transform.translation.x = std::numeric_limits<double>::quiet_NaN();
  try {
    (void)tools::snap_faces(master, bad);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("slave's transform"), std::string::npos) << e.what();
  }
  bad = slave;
  bad.transform.scale = Vec3(1, 0, 1);
  EXPECT_THROW((void)tools::snap_faces(master, bad), std::invalid_argument);
  EXPECT_FALSE(tools::snap_while_dragging(master, slave, bad.transform).has_value());
  // Faces without area cannot be aligned.
  tools::AttachableFaces faces = tools::find_attachable_faces(master, slave);
  faces.slave.area = 0.0;
  EXPECT_THROW((void)tools::snap_attachable_faces(faces, slave.transform), std::invalid_argument);
  // Turning the fit off leaves NaNs, not stale numbers.
  SnapOptions fast;
  fast.compute_fit = false;
  EXPECT_TRUE(std::isnan(tools::snap_faces(master, slave, fast).fit.master_covered));
}

// Cut pieces put back where they were cut from are in place: snapping the
// top onto the central section must not move it, whatever the model (the
// centroid line alone moved, turned and scaled the spire of the town hall,
// whose central section is the hall's roofs and its tower).
TEST(SnapFaces, CutPiecesPutBackSnapInPlaceOnRealModels) {
  REQUIRE_MODELS();
  int checked = 0;
  for (const auto& file : testsupport::model_files()) {
    SCOPED_TRACE(file.filename().string());
    const PolygonMesh mesh = tools::import_mesh(file).mesh;
    const tools::Aabb box = mesh.bounding_box();
    const double diag = box.diagonal();
    auto at_height = [&](double share) {
      return tools::CutPlane{box.min + share * (box.max - box.min), Vec3(0, 1, 0), std::nullopt};
    };
    const tools::CutResult upper = tools::cut_by_plane(mesh, at_height(2.0 / 3.0));
    const tools::CutResult lower = tools::cut_by_plane(upper.back, at_height(1.0 / 3.0));
    if (upper.report.loops_capped == 0 || upper.front.face_count() == 0 || lower.front.face_count() == 0) continue;
    const auto central = tools::make_snap_component(lower.front);
    const auto top = tools::make_snap_component(upper.front);
    const SnapResult r = tools::snap_faces(central, top);
    EXPECT_EQ(r.faces.master.source, tools::AttachableFace::Source::contact);
    EXPECT_LT(glm::length(r.delta.translation), 1e-9 * diag);
    EXPECT_LT(glm::length(Vec3(r.delta.rotation.x, r.delta.rotation.y, r.delta.rotation.z)), 1e-9);  // sin(angle / 2)
    EXPECT_NEAR(r.scale, 1.0, 1e-9);
    // (NaN where a cap is simple only but for an unwelded spike, which the
    // exact booleans refuse: building-garage.glb.)
    if (!std::isnan(r.fit.master_covered)) {
      EXPECT_NEAR(r.fit.master_covered, 1.0, 1e-6);
    }
    ++checked;
  }
  EXPECT_GE(checked, 10);
}
