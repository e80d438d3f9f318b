#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "snap_meshes.hpp"
#include "test_support.hpp"
#include "tools/attachable_face.hpp"
#include "tools/mesh_io.hpp"

using tools::AttachableFace;
using tools::PolygonMesh;
using tools::Transform;
using tools::Vec2;
using tools::Vec3;

namespace {

double loop_area(const std::vector<Vec3>& loop, const Vec3& n) {
  Vec3 s(0.0);
  for (std::size_t i = 0; i < loop.size(); ++i) s += glm::cross(loop[i], loop[(i + 1) % loop.size()]);
  return 0.5 * glm::dot(s, n);
}

}  // namespace

TEST(AttachableFace, BoxesFacingAlongZPickTopAndBottomRegions) {
  const PolygonMesh box = snaptest::grid_box(Vec3(2, 2, 1), 4);
  const PolygonMesh cube = snaptest::grid_box(Vec3(1.0), 3);
  const auto master = tools::make_snap_component(box);
  const auto slave = tools::make_snap_component(cube, Transform::from_translation(Vec3(0.2, -0.1, 3)));
  const auto faces = tools::find_attachable_faces(master, slave);

  EXPECT_EQ(faces.master.source, AttachableFace::Source::exit_hit);
  EXPECT_EQ(master.regions[faces.master.region].faces.size(), 16u);  // the whole 4x4 top grid
  EXPECT_NEAR(glm::dot(faces.master.normal, Vec3(0, 0, 1)), 1.0, 1e-12);
  EXPECT_NEAR(faces.master.area, 4.0, 1e-12);
  EXPECT_NEAR(glm::length(faces.master.centroid - Vec3(0, 0, 0.5)), 0.0, 1e-12);
  // Collinear grid vertices are gone: the outline is the square's 4 corners.
  ASSERT_EQ(faces.master.boundary.size(), 1u);
  EXPECT_EQ(faces.master.boundary[0].size(), 4u);
  EXPECT_NEAR(loop_area(faces.master.boundary[0], faces.master.normal), 4.0, 1e-12);
  EXPECT_NEAR(faces.master.hit_point.z, 0.5, 1e-12);

  EXPECT_EQ(slave.regions[faces.slave.region].faces.size(), 9u);
  EXPECT_NEAR(glm::dot(faces.slave.normal, Vec3(0, 0, -1)), 1.0, 1e-12);
  EXPECT_NEAR(faces.slave.area, 1.0, 1e-12);
  EXPECT_NEAR(glm::length(faces.slave.centroid - Vec3(0.2, -0.1, 2.5)), 0.0, 1e-12);
  EXPECT_NEAR(faces.slave.diameter, std::sqrt(2.0), 1e-12);
}

TEST(AttachableFace, FollowsRandomPlacementsIncludingPerAxisScale) {
  std::mt19937 rng(99);
  const PolygonMesh box = snaptest::grid_box(Vec3(1, 2, 3), 2);
  const auto master_geometry = tools::make_snap_component(box);
  const Vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int trial = 0; trial < 60; ++trial) {
    Transform mt = snaptest::random_rigid(rng, 10.0);
    mt.scale = Vec3(1.0 + 0.1 * (trial % 3), 0.8, 1.3);  // per-axis
    const Vec3 axis = axes[trial % 6];
    // The slave sits beyond the master face with local normal `axis`.
    Transform st = snaptest::random_rigid(rng, 0.0);
    st.translation = mt.apply_point(axis * 6.0);
    const auto faces = tools::find_attachable_faces(master_geometry, mt, master_geometry, st);
    const Vec3 expected_normal = mt.apply_normal(axis);
    EXPECT_NEAR(glm::dot(faces.master.normal, expected_normal), 1.0, 1e-12) << trial;
    // World area: the local face area times the transform's area factor.
    const Vec3 size(1, 2, 3);
    const double local_area = (size.x * size.y * size.z) / glm::dot(glm::abs(axis), size);
    EXPECT_NEAR(faces.master.area, local_area * mt.area_factor(axis), 1e-9) << trial;
    EXPECT_NEAR(glm::length(faces.master.centroid - mt.apply_point(axis * glm::dot(glm::abs(axis), size) * 0.5)), 0.0,
                1e-9);
    // The slave's face points back at the master.
    EXPECT_GT(glm::dot(faces.slave.normal, faces.master_centroid - faces.slave_centroid), 0.0);
  }
}

TEST(AttachableFace, LineThroughAHoleFallsBackToTheNearestFacingRegionWithItsHole) {
  const PolygonMesh frame = snaptest::square_frame(3.0, 1.0);
  const PolygonMesh cube = snaptest::grid_box(Vec3(1.0), 1);
  const auto master = tools::make_snap_component(frame);
  // Straight above the hole: the line runs up the hole and crosses no face.
  const auto slave = tools::make_snap_component(cube, Transform::from_translation(Vec3(0, 0, 4)));
  const auto faces = tools::find_attachable_faces(master, slave);
  EXPECT_EQ(faces.master.source, AttachableFace::Source::nearest_facing);
  EXPECT_EQ(master.regions[faces.master.region].faces.size(), 8u);
  EXPECT_NEAR(glm::dot(faces.master.normal, Vec3(0, 0, 1)), 1.0, 1e-12);
  EXPECT_NEAR(faces.master.area, 9.0 - 1.0, 1e-12);
  ASSERT_EQ(faces.master.boundary.size(), 2u);  // outer square and the hole
  EXPECT_EQ(faces.master.boundary[0].size(), 4u);
  EXPECT_EQ(faces.master.boundary[1].size(), 4u);
  EXPECT_NEAR(std::abs(loop_area(faces.master.boundary[0], faces.master.normal)), 9.0, 1e-12);
  EXPECT_NEAR(std::abs(loop_area(faces.master.boundary[1], faces.master.normal)), 1.0, 1e-12);
  EXPECT_EQ(faces.slave.source, AttachableFace::Source::exit_hit);

  // Off the hole, the line crosses the frame's top and finds the same region directly.
  const auto beside = tools::make_snap_component(cube, Transform::from_translation(Vec3(3.0, 0.3, 2.0)));
  const auto direct = tools::find_attachable_faces(master, beside);
  EXPECT_EQ(direct.master.source, AttachableFace::Source::exit_hit);
  EXPECT_EQ(direct.master.region, faces.master.region);
}

TEST(AttachableFace, UShapeWithCentroidInTheNotchTakesTheNotchBottom) {
  // U in the xy plane: its vertex centroid (1.5, 1.75) lies in the notch x in (1,2), y in (1,3).
  const PolygonMesh u = snaptest::prism({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}, 1.0);
  const PolygonMesh cube = snaptest::grid_box(Vec3(0.8), 1);
  const auto master = tools::make_snap_component(u);
  ASSERT_GT(master.local_centroid.y, 1.0);
  const auto slave = tools::make_snap_component(cube, Transform::from_translation(Vec3(1.5, 6.0, 0.5)));
  const auto faces = tools::find_attachable_faces(master, slave);
  EXPECT_EQ(faces.master.source, AttachableFace::Source::entry_hit);
  EXPECT_NEAR(glm::dot(faces.master.normal, Vec3(0, 1, 0)), 1.0, 1e-12);
  EXPECT_NEAR(faces.master.centroid.y, 1.0, 1e-12);  // the notch bottom, not the arm tops at y = 3
  EXPECT_NEAR(faces.master.area, 1.0, 1e-12);
}

TEST(AttachableFace, RefusesCoincidentCentroidsAndUnbuiltComponents) {
  const PolygonMesh cube = snaptest::grid_box(Vec3(1.0), 1);
  const auto a = tools::make_snap_component(cube);
  EXPECT_THROW((void)tools::find_attachable_faces(a, a), std::invalid_argument);
  const tools::SnapComponent unbuilt;
  EXPECT_THROW((void)tools::find_attachable_faces(a, unbuilt), std::invalid_argument);
  const PolygonMesh empty;
  EXPECT_THROW((void)tools::make_snap_component(empty), std::invalid_argument);
}

TEST(AttachableFace, RealModelFacesAreGrownFromTheCentroidLine) {
  REQUIRE_MODELS();
  const auto model = tools::import_mesh(testsupport::model_path("kenney-castle-kit/wall.fbx"));
  const auto wall = tools::make_snap_component(model.mesh);
  const tools::Aabb box = model.mesh.bounding_box();
  const PolygonMesh cube = snaptest::grid_box(Vec3(0.1 * box.diagonal()), 1);
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 offset(0.0);
    offset[axis] = box.diagonal();
    const auto slave = tools::make_snap_component(cube, Transform::from_translation(wall.local_centroid + offset));
    const auto faces = tools::find_attachable_faces(wall, slave);
    // The face must lie on the wall, face the cube, and be a proper planar region.
    EXPECT_GT(faces.master.area, 0.0);
    EXPECT_GT(faces.master.normal[axis], 0.0) << "axis " << axis;
    EXPECT_FALSE(faces.master.boundary.empty());
    EXPECT_FALSE(wall.regions[faces.master.region].faces.empty());
    for (const auto& loop : faces.master.boundary)
      for (const Vec3& p : loop) {
        EXPECT_NEAR(glm::dot(p - faces.master.centroid, faces.master.normal), 0.0, 1e-6 * box.diagonal());
      }
  }
}

namespace {

// One component of two pieces, as a cut through a building and its tower
// makes: a wide low block, and a tower of 2 x 2 x 4 (top at z = 3) at x = 12.
// Its vertex centroid lies near the block, far from the tower.
PolygonMesh block_and_tower() {
  PolygonMesh m = snaptest::grid_box(Vec3(10, 10, 2), 4);
  m.append(snaptest::grid_box(Vec3(2, 2, 4), 1, Vec3(12, 0, 1)));
  return m;
}

}  // namespace

TEST(AttachableFace, APartHeldAgainstAFaceSnapsThereWhereTheCentroidLineMisses) {
  const PolygonMesh two_pieces = block_and_tower();
  const PolygonMesh spire = snaptest::grid_box(Vec3(1, 1, 6), 1);  // bottom at z = -3 in its frame
  const auto master = tools::make_snap_component(two_pieces);
  auto on_tower = [](double gap) { return Transform::from_translation(Vec3(12.2, 0.1, 6.0 + gap)); };

  // The paper's rule alone: the line from the spire's centroid towards the
  // far centroid of the master leaves the spire through its side.
  const auto touching = tools::make_snap_component(spire, on_tower(0.0));
  const AttachableFace by_line = tools::find_attachable_face(touching, touching.transform,
                                                             master.transform.apply_point(master.local_centroid));
  ASSERT_LT(std::abs(by_line.normal.z), 0.5) << "the configuration must defeat the centroid line";

  // Touching, or held just above (within a quarter of the spire's face
  // diameter, 0.35): the spire's bottom onto the tower's top.
  for (double gap : {0.0, 0.2}) {
    const auto slave = tools::make_snap_component(spire, on_tower(gap));
    const auto faces = tools::find_attachable_faces(master, slave);
    EXPECT_EQ(faces.master.source, AttachableFace::Source::contact) << gap;
    EXPECT_EQ(faces.slave.source, AttachableFace::Source::contact) << gap;
    EXPECT_NEAR(glm::dot(faces.master.normal, Vec3(0, 0, 1)), 1.0, 1e-12) << gap;
    EXPECT_NEAR(faces.master.centroid.x, 12.0, 1e-12) << gap;  // the tower's top, not the block's
    EXPECT_NEAR(faces.master.area, 4.0, 1e-12) << gap;
    EXPECT_NEAR(glm::dot(faces.slave.normal, Vec3(0, 0, -1)), 1.0, 1e-12) << gap;
    EXPECT_NEAR(faces.slave.centroid.z, 3.0 + gap, 1e-12) << gap;
  }
  // Held higher: no contact, the paper's rule.
  const auto far_above = tools::make_snap_component(spire, on_tower(1.0));
  EXPECT_NE(tools::find_attachable_faces(master, far_above).slave.source, AttachableFace::Source::contact);
}

TEST(AttachableFace, OfTwoFacesInContactTheOneOverlappedMoreWins) {
  // Two blocks with 1 x 1 tops at z = 1, x in [-1, 0] and [0.1, 1.1]; the
  // slave's 1.6 x 1 bottom held 0.05 above, over both.
  PolygonMesh master_mesh = snaptest::grid_box(Vec3(1, 1, 2), 1, Vec3(-0.5, 0, 0));
  master_mesh.append(snaptest::grid_box(Vec3(1, 1, 2), 1, Vec3(0.6, 0, 0)));
  const auto master = tools::make_snap_component(master_mesh);
  const PolygonMesh slab = snaptest::grid_box(Vec3(1.6, 1, 1), 1);
  // At x = 0.15 it spans [-0.65, 0.95]: more of the right block's top; at -0.05, more of the left's.
  for (auto [x, expected_centroid_x] : {std::pair{0.15, 0.6}, std::pair{-0.05, -0.5}}) {
    const auto slave = tools::make_snap_component(slab, Transform::from_translation(Vec3(x, 0.0, 1.55)));
    const auto faces = tools::find_attachable_faces(master, slave);
    EXPECT_EQ(faces.master.source, AttachableFace::Source::contact);
    EXPECT_NEAR(faces.master.centroid.x, expected_centroid_x, 1e-12) << x;
  }
}

TEST(AttachableFace, AThinEdgeHeldAgainstALargeWallIsInContact) {
  // A wall 30 wide and 60 tall (x = 15 face), its centroid far below; a slab
  // 20 long, 0.3 thick and 4 deep held by its thin end against the wall,
  // high up. The end (0.3 x 4) covers a thousandth of the wall's rectangle,
  // yet lies wholly on it.
  const PolygonMesh wall = snaptest::grid_box(Vec3(30, 60, 30), 1, Vec3(0, -20, 0));
  const PolygonMesh slab = snaptest::grid_box(Vec3(20, 0.3, 4), 1);
  const auto master = tools::make_snap_component(wall);
  const auto slave = tools::make_snap_component(slab, Transform::from_translation(Vec3(25, 8, 0)));
  // The paper's line from the slab's centroid towards the wall's leaves the
  // slab through its underside.
  const AttachableFace by_line =
      tools::find_attachable_face(slave, slave.transform, master.transform.apply_point(master.local_centroid));
  ASSERT_GT(std::abs(by_line.normal.y), 0.5) << "the configuration must defeat the centroid line";
  const auto faces = tools::find_attachable_faces(master, slave);
  EXPECT_EQ(faces.slave.source, AttachableFace::Source::contact);
  EXPECT_NEAR(glm::dot(faces.master.normal, Vec3(1, 0, 0)), 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(faces.slave.normal, Vec3(-1, 0, 0)), 1.0, 1e-12);
  EXPECT_NEAR(faces.slave.area, 1.2, 1e-9);
}
