#include <gtest/gtest.h>

#include <iostream>
#include <stdexcept>
#include <string>

#include "tools/polygon_mesh.hpp"

using tools::PolygonMesh;
using tools::Vec3;

namespace {

// Unit cube as six quads, outward-facing (counter-clockwise seen from outside).
PolygonMesh unit_cube() {
  PolygonMesh m;
  for (int i = 0; i < 8; ++i) m.add_vertex(Vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  m.add_face({0, 2, 3, 1});  // z = 0, normal -z
  m.add_face({4, 5, 7, 6});  // z = 1, normal +z
  m.add_face({0, 1, 5, 4});  // y = 0, normal -y
  m.add_face({2, 6, 7, 3});  // y = 1, normal +y
  m.add_face({0, 4, 6, 2});  // x = 0, normal -x
  m.add_face({1, 3, 7, 5});  // x = 1, normal +x
  return m;
}

}  // namespace

TEST(PolygonMesh, KeepsQuadsAsQuads) {
  const PolygonMesh m = unit_cube();
  EXPECT_EQ(m.vertex_count(), 8u);
  EXPECT_EQ(m.face_count(), 6u);
  EXPECT_EQ(m.corner_count(), 24u);
  EXPECT_EQ(m.triangle_count(), 12u);
  for (PolygonMesh::Index f = 0; f < 6; ++f) EXPECT_EQ(m.valence(f), 4u);
}

TEST(PolygonMesh, NewellNormalsPointOutward) {
  const PolygonMesh m = unit_cube();
  const Vec3 expected[6] = {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {0, 1, 0}, {-1, 0, 0}, {1, 0, 0}};
  for (PolygonMesh::Index f = 0; f < 6; ++f) {
    const Vec3 n = m.face_normal(f);
    EXPECT_NEAR(n.x, expected[f].x, 1e-15);
    EXPECT_NEAR(n.y, expected[f].y, 1e-15);
    EXPECT_NEAR(n.z, expected[f].z, 1e-15);
    EXPECT_DOUBLE_EQ(m.face_area(f), 1.0);
  }
}

TEST(PolygonMesh, NonConvexFaceAreaAndCentroid) {
  // An L-shaped hexagon in the xy plane: 2x2 square minus its upper-right 1x1 quarter.
  PolygonMesh m;
  for (Vec3 p : {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(1, 1, 0), Vec3(1, 2, 0), Vec3(0, 2, 0)})
    m.add_vertex(p);
  m.add_face({0, 1, 2, 3, 4, 5});
  EXPECT_DOUBLE_EQ(m.face_area(0), 3.0);
  // Centroid of the L: (3 unit squares at (0.5,0.5), (1.5,0.5), (0.5,1.5)) -> (5/6, 5/6).
  const Vec3 c = m.face_centroid(0);
  EXPECT_NEAR(c.x, 5.0 / 6.0, 1e-15);
  EXPECT_NEAR(c.y, 5.0 / 6.0, 1e-15);
  EXPECT_EQ(m.triangle_count(), 4u);
}

TEST(PolygonMesh, BoundingBoxAndCentroid) {
  const PolygonMesh m = unit_cube();
  const tools::Aabb box = m.bounding_box();
  EXPECT_EQ(box.min, Vec3(0.0));
  EXPECT_EQ(box.max, Vec3(1.0));
  EXPECT_EQ(m.vertex_centroid(), Vec3(0.5));
  EXPECT_TRUE(PolygonMesh().bounding_box().empty());
}

TEST(PolygonMesh, RejectsBadFaces) {
  PolygonMesh m;
  m.add_vertex(Vec3(0));
  m.add_vertex(Vec3(1, 0, 0));
  EXPECT_THROW(m.add_face({0, 1}), std::invalid_argument);
  EXPECT_THROW(m.add_face({0, 1, 2}), std::invalid_argument);
  EXPECT_EQ(m.face_count(), 0u);
}

TEST(PolygonMesh, AppendRemapsVerticesAndMaterials) {
  PolygonMesh a = unit_cube();
  PolygonMesh b = unit_cube();
  tools::Material brick;
  brick.name = "brick";
  const auto brick_index = b.add_material(brick);
  b.set_face_material(0, brick_index);
  a.append(b);
  EXPECT_EQ(a.vertex_count(), 16u);
  EXPECT_EQ(a.face_count(), 12u);
  EXPECT_EQ(a.face(6)[0], 8u);
  EXPECT_EQ(a.materials()[a.face_material(6)].name, "brick");
  EXPECT_EQ(a.materials()[a.face_material(7)].name, "default");
}

TEST(PolygonMesh, DegenerateFaceHasZeroNormal) {
  PolygonMesh m;
  m.add_vertex(Vec3(0));
  m.add_vertex(Vec3(1, 0, 0));
  m.add_vertex(Vec3(2, 0, 0));
  m.add_face({0, 1, 2});
  EXPECT_EQ(m.face_normal(0), Vec3(0.0));
  EXPECT_EQ(m.face_area(0), 0.0);
}

// A square and a triangle written in bulk: the same mesh add_face would make.
PolygonMesh::BulkRows write_square_and_triangle(PolygonMesh& m, bool uvs) {
  auto rows = m.begin_bulk_write(5, 2, 7, uvs);
  const Vec3 p[5] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}};
  std::copy(p, p + 5, rows.positions);
  const PolygonMesh::Index corners[7] = {0, 1, 2, 3, 1, 4, 2};
  std::copy(corners, corners + 7, rows.corners);
  rows.face_end[0] = 4;
  rows.face_end[1] = 7;
  rows.face_material[0] = rows.face_material[1] = 0;
  if (uvs)
    for (int i = 0; i < 7; ++i) rows.uvs[i] = tools::Vec2(i, 0);
  return rows;
}

TEST(PolygonMesh, BulkWriteMakesTheSameMeshAsAddFace) {
  PolygonMesh bulk;
  write_square_and_triangle(bulk, true);
  bulk.finish_bulk_write();
  ASSERT_EQ(bulk.face_count(), 2u);
  EXPECT_EQ(bulk.vertex_count(), 5u);
  EXPECT_EQ(bulk.valence(0), 4u);
  EXPECT_EQ(bulk.face(1)[1], 4u);
  EXPECT_EQ(bulk.triangle_count(), 3u);
  EXPECT_EQ(bulk.corner_uvs()[5].x, 5.0);
  EXPECT_NEAR(bulk.face_area(0) + bulk.face_area(1), 1.5, 1e-15);
}

TEST(PolygonMesh, BulkWriteRejectsBadRowsAndClears) {
  {
    PolygonMesh m;
    auto rows = write_square_and_triangle(m, false);
    rows.corners[5] = 9;  // no such vertex
    EXPECT_THROW(m.finish_bulk_write(), std::invalid_argument);
    EXPECT_EQ(m.face_count(), 0u);
  }
  {
    PolygonMesh m;
    auto rows = write_square_and_triangle(m, false);
    rows.face_end[0] = 2;  // a face of two corners
    EXPECT_THROW(m.finish_bulk_write(), std::invalid_argument);
  }
  {
    PolygonMesh m;
    auto rows = write_square_and_triangle(m, false);
    rows.face_material[1] = 3;  // one material only
    try {
      m.finish_bulk_write();
      FAIL() << "bad material accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("face 1"), std::string::npos) << e.what();
    }
  }
}

// Trusted rows (the cut's) are checked in debug builds only (CI's sanitizer
// run is one); in every build they must give the mesh add_face would make.
TEST(PolygonMesh, TrustedBulkWriteGivesTheAddFaceMeshAndIsCheckedInDebugBuilds) {
  PolygonMesh m;
  write_square_and_triangle(m, false);
  m.finish_bulk_write(PolygonMesh::BulkCheck::trusted);
  PolygonMesh reference;
  for (Vec3 p : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0), Vec3(2, 0, 0)}) reference.add_vertex(p);
  reference.add_face({0, 1, 2, 3});
  reference.add_face({1, 4, 2});
  EXPECT_EQ(m.positions(), reference.positions());
  EXPECT_EQ(m.corner_vertices(), reference.corner_vertices());
  ASSERT_EQ(m.face_count(), reference.face_count());
  for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) EXPECT_EQ(m.valence(f), reference.valence(f));
  EXPECT_NEAR(m.face_area(0) + m.face_area(1), 1.5, 1e-15);

  // The same bad rows (a corner naming no vertex), written afresh for each
  // check: a failed check clears the mesh.
  auto bad_rows = [](PolygonMesh& bad) { write_square_and_triangle(bad, false).corners[5] = 9; };
#ifdef NDEBUG
  std::cout << "[   NOTE   ] release build: trusted rows are not validated (the debug/sanitize run checks that)\n";
#else
  PolygonMesh trusted;
  bad_rows(trusted);
  EXPECT_THROW(trusted.finish_bulk_write(PolygonMesh::BulkCheck::trusted), std::invalid_argument);
#endif
  PolygonMesh checked;
  bad_rows(checked);
  EXPECT_THROW(checked.finish_bulk_write(PolygonMesh::BulkCheck::checked), std::invalid_argument);
}

// 32-bit indices: the room check every growth path asks (a mesh of 2^32
// vertices or corners is 100 GB, past any test machine, so the arithmetic is
// tested at its edges directly).
TEST(PolygonMesh, IndexRoomStopsAtTheLargest32BitIndex) {
  constexpr std::size_t max = PolygonMesh::kMaxIndex;
  EXPECT_NO_THROW(PolygonMesh::check_index_room(0, max, "vertices"));
  EXPECT_NO_THROW(PolygonMesh::check_index_room(max - 10, 10, "vertices"));
  EXPECT_THROW(PolygonMesh::check_index_room(max - 10, 11, "vertices"), std::length_error);
  EXPECT_THROW(PolygonMesh::check_index_room(max, 1, "corners"), std::length_error);
  EXPECT_THROW(PolygonMesh::check_index_room(1, std::size_t(-1), "corners"), std::length_error);  // no wrap in the sum
  try {
    PolygonMesh::check_index_room(std::size_t(3) << 31, std::size_t(1) << 31, "corners");
    ADD_FAILURE() << "expected std::length_error";
  } catch (const std::length_error& e) {
    EXPECT_NE(std::string(e.what()).find("corners"), std::string::npos) << e.what();
  }
}
