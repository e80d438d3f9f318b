// Where an added part goes (place_added_part): onto the master's top face,
// under its bottom face, beside it, or at the origin when alone.
#include <gtest/gtest.h>

#include <array>

#include <glm/geometric.hpp>

#include "composition.hpp"
#include "add_placement.hpp"
#include "composition_geometry.hpp"
#include "undo_stack.hpp"

using namespace app;
using tools::Vec3;

namespace {

// Adds a quad, wound so that its normal points along `outward`.
void add_quad(tools::PolygonMesh& m, std::array<tools::PolygonMesh::Index, 4> q, const Vec3& outward) {
  const Vec3 n = glm::cross(m.position(q[1]) - m.position(q[0]), m.position(q[2]) - m.position(q[0]));
  if (glm::dot(n, outward) < 0) std::swap(q[1], q[3]);
  m.add_face(q);
}

void add_box(tools::PolygonMesh& m, const Vec3& lo, const Vec3& hi) {
  const auto base = static_cast<tools::PolygonMesh::Index>(m.vertex_count());
  for (int i = 0; i < 8; ++i) m.add_vertex({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  auto v = [&](int i) { return base + static_cast<tools::PolygonMesh::Index>(i); };
  add_quad(m, {v(0), v(1), v(3), v(2)}, {0, 0, -1});
  add_quad(m, {v(4), v(5), v(7), v(6)}, {0, 0, 1});
  add_quad(m, {v(0), v(2), v(6), v(4)}, {-1, 0, 0});
  add_quad(m, {v(1), v(3), v(7), v(5)}, {1, 0, 0});
  add_quad(m, {v(0), v(1), v(5), v(4)}, {0, -1, 0});
  add_quad(m, {v(2), v(3), v(7), v(6)}, {0, 1, 0});
}

// A block 30 x 10 x 30 round a 10 x 10 courtyard: its roof is one flat ring
// (four trapezoids), whose centroid lies over the courtyard.
tools::PolygonMesh courtyard_block() {
  tools::PolygonMesh m;
  const std::array<std::array<double, 2>, 4> outer{{{0, 0}, {30, 0}, {30, 30}, {0, 30}}};
  const std::array<std::array<double, 2>, 4> inner{{{10, 10}, {20, 10}, {20, 20}, {10, 20}}};
  // Vertices: outer bottom 0-3, outer top 4-7, inner bottom 8-11, inner top 12-15.
  for (const auto& ring : {outer, inner})
    for (double y : {0.0, 10.0})
      for (const auto& p : ring) m.add_vertex({p[0], y, p[1]});
  for (tools::PolygonMesh::Index i = 0; i < 4; ++i) {
    const tools::PolygonMesh::Index j = (i + 1) % 4;
    const Vec3 out_dir = glm::normalize(m.position(j) + m.position(i) - Vec3(30, 0, 30));
    add_quad(m, {i, j, j + 4, i + 4}, out_dir);                 // outer wall
    add_quad(m, {i + 8, j + 8, j + 12, i + 12}, -out_dir);      // courtyard wall
    add_quad(m, {i + 4, j + 4, j + 12, i + 12}, {0, 1, 0});     // roof ring
    add_quad(m, {i, j, j + 8, i + 8}, {0, -1, 0});              // floor ring
  }
  return m;
}

// A tower 4 x 30 x 4 beside a hall 36 x 8 x 20: the middle of the pair's
// bounding box is over the hall, in the air, far from the tower's top.
tools::PolygonMesh tower_and_hall() {
  tools::PolygonMesh m;
  add_box(m, {0, 0, 0}, {4, 30, 4});
  add_box(m, {4, 0, 0}, {40, 8, 20});
  return m;
}

struct Scene {
  Composition doc;
  UndoStack undo{doc};
  std::string add(const tools::PolygonMesh& mesh, const std::string& name) {
    ComponentAsset a;
    a.name = name;
    a.label = "central";
    a.mesh = std::make_shared<const tools::PolygonMesh>(mesh);
    return doc.add_asset(std::move(a));
  }
};

// Where the part's bottom (or top) centre goes.
Vec3 anchor_after(const AddedPartPlacement& p, const tools::PolygonMesh& part, bool top) {
  const tools::Aabb b = part.bounding_box();
  return p.transform.apply_point({b.center().x, top ? b.max.y : b.min.y, b.center().z});
}

}  // namespace

TEST(AddPlacement, APartAloneStandsAtTheOrigin) {
  Scene s;
  tools::PolygonMesh part;
  add_box(part, {5, 5, 5}, {7, 9, 7});
  const AddedPartPlacement p = place_added_part(s.doc, nullptr, std::nullopt, "top", part, 0.0);
  EXPECT_LT(glm::length(anchor_after(p, part, false)), 1e-12);
  EXPECT_FALSE(p.beside_in_source);
}

TEST(AddPlacement, ATopLandsOnTheRingRoofNotOverTheCourtyard) {
  Scene s;
  s.undo.apply(add_instance(s.add(courtyard_block(), "block"), "block", tools::Transform::from_translation({100, 0, 0})));
  tools::PolygonMesh part;
  add_box(part, {0, 0, 0}, {2, 3, 2});
  const Vec3 at = anchor_after(place_added_part(s.doc, nullptr, std::nullopt, "top", part, 0.0), part, false);
  EXPECT_NEAR(at.y, 10.0, 1e-9);
  // On the roof: inside the outer square, outside the courtyard.
  const double x = at.x - 100, z = at.z;
  EXPECT_TRUE(x > 0 && x < 30 && z > 0 && z < 30) << x << " " << z;
  EXPECT_FALSE(x > 10 && x < 20 && z > 10 && z < 20) << "over the courtyard at " << x << " " << z;
}

TEST(AddPlacement, TopsStandOnTheHighestFaceAndBottomsHangUnderTheLargestLowest) {
  Scene s;
  const tools::PolygonMesh master = tower_and_hall();
  s.undo.apply(add_instance(s.add(master, "pair"), "pair", {}));
  tools::PolygonMesh part;
  add_box(part, {0, 0, 0}, {2, 3, 2});
  // The tower's top, not the middle of the bounding box (over the hall, at 30 m).
  Vec3 at = anchor_after(place_added_part(s.doc, nullptr, std::nullopt, "central", part, 0.0), part, false);
  EXPECT_LT(glm::length(at - Vec3(2, 30, 2)), 1e-9) << at.x << " " << at.y << " " << at.z;
  // A bottom part: its top under the hall's floor (larger than the tower's).
  at = anchor_after(place_added_part(s.doc, nullptr, std::nullopt, "bottom", part, 0.0), part, true);
  EXPECT_LT(glm::length(at - Vec3(22, 0, 10)), 1e-9) << at.x << " " << at.y << " " << at.z;
  // A gap lifts it off the face by that fraction of the larger diagonal.
  const double diag = master.bounding_box().diagonal();
  at = anchor_after(place_added_part(s.doc, nullptr, std::nullopt, "top", part, 0.05), part, false);
  EXPECT_NEAR(at.y, 30 + 0.05 * diag, 1e-9);
}

TEST(AddPlacement, ASidePartIsHeldByItsLargestSideFaceAgainstTheWallFacingIt) {
  Scene s;
  s.undo.apply(add_instance(s.add(tower_and_hall(), "pair"), "pair", {}));
  // A wedge 3 high whose face at x = 0 (6 wide) is its largest looking sideways.
  tools::PolygonMesh wing;
  for (double y : {0.0, 3.0})
    for (const Vec3& p : {Vec3(0, y, 0), Vec3(0, y, 6), Vec3(2, y, 4), Vec3(2, y, 2)}) wing.add_vertex(p);
  add_quad(wing, {0, 1, 5, 4}, {-1, 0, 0});
  add_quad(wing, {2, 3, 7, 6}, {1, 0, 0});
  add_quad(wing, {1, 2, 6, 5}, {1, 0, 1});
  add_quad(wing, {3, 0, 4, 7}, {1, 0, -1});
  add_quad(wing, {0, 1, 2, 3}, {0, -1, 0});
  add_quad(wing, {4, 5, 6, 7}, {0, 1, 0});
  const AddedPartPlacement p = place_added_part(s.doc, nullptr, std::nullopt, "side", wing, 0.0);
  // Its x = 0 face's centre on the centre of the hall's wall at x = 40.
  const Vec3 at = p.transform.apply_point({0, 1.5, 3});
  EXPECT_LT(glm::length(at - Vec3(40, 4, 10)), 1e-9) << at.x << " " << at.y << " " << at.z;
  EXPECT_NEAR(transformed(wing, p.transform).bounding_box().min.x, 40.0, 1e-9);

  // A wall standing back behind a buttress (2 of the 42 m of depth) still takes it.
  Scene buttressed;
  tools::PolygonMesh master = tower_and_hall();
  add_box(master, {40, 0, 0}, {42, 8, 2});
  buttressed.undo.apply(add_instance(buttressed.add(master, "pair"), "pair", {}));
  const Vec3 behind = place_added_part(buttressed.doc, nullptr, std::nullopt, "side", wing, 0.0).transform.apply_point({0, 1.5, 3});
  EXPECT_NEAR(behind.x, 40.0, 1e-9);
  EXPECT_NEAR(behind.y, 4.0, 1e-9);
}

TEST(AddPlacement, AMasterWithoutAFlatTopTakesTheMiddleOfItsBox) {
  Scene s;
  // A pyramid: four sloping faces over a square base.
  tools::PolygonMesh roof;
  for (const Vec3& p : {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(10, 0, 10), Vec3(0, 0, 10), Vec3(5, 6, 5)}) roof.add_vertex(p);
  for (tools::PolygonMesh::Index i = 0; i < 4; ++i) {
    std::array<tools::PolygonMesh::Index, 3> tri{i, (i + 1) % 4, 4};
    const Vec3 n = glm::cross(roof.position(tri[1]) - roof.position(tri[0]), roof.position(tri[2]) - roof.position(tri[0]));
    if (n.y < 0) std::swap(tri[0], tri[1]);
    roof.add_face(tri);
  }
  roof.add_face(std::array<tools::PolygonMesh::Index, 4>{0, 1, 2, 3});
  s.undo.apply(add_instance(s.add(roof, "roof"), "roof", {}));
  tools::PolygonMesh part;
  add_box(part, {0, 0, 0}, {2, 3, 2});
  const Vec3 at = anchor_after(place_added_part(s.doc, nullptr, std::nullopt, "top", part, 0.0), part, false);
  EXPECT_LT(glm::length(at - Vec3(5, 6, 5)), 1e-9);
}

TEST(AddPlacement, APartOfSeveralPiecesIsSetDownByItsLargestBottomFace) {
  Scene s;
  tools::PolygonMesh base;
  add_box(base, {-5, 0, -5}, {5, 4, 5});
  s.undo.apply(add_instance(s.add(base, "base"), "base", {}));
  // The hall's floor (36 x 20, centre 22, 10) meets the base's top (centre 0, 4, 0),
  // not the middle of the pair's bounding box (20, 0, 10).
  const tools::PolygonMesh part = tower_and_hall();
  const AddedPartPlacement p = place_added_part(s.doc, nullptr, std::nullopt, "central", part, 0.0);
  const Vec3 hall_floor = p.transform.apply_point({22, 0, 10});
  EXPECT_LT(glm::length(hall_floor - Vec3(0, 4, 0)), 1e-9) << hall_floor.x << " " << hall_floor.y << " " << hall_floor.z;
  // A bottom part hangs by its largest top face: the tower's roof, the only one at its top.
  const AddedPartPlacement under = place_added_part(s.doc, nullptr, std::nullopt, "bottom", part, 0.0);
  const Vec3 tower_roof = under.transform.apply_point({2, 30, 2});
  EXPECT_LT(glm::length(tower_roof - Vec3(0, 0, 0)), 1e-9);
}
