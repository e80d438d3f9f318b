#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "metadata_test_meshes.hpp"
#include "tools/normal_table.hpp"

using tools::NormalTable;
using tools::PolygonMesh;
using tools::Vec3;
using namespace testmeshes;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Triangle in the plane through `origin` with unit normal n (counter-clockwise around n).
void add_triangle_with_normal(PolygonMesh& m, const Vec3& n, const Vec3& origin = Vec3(0.0)) {
  const Vec3 helper = std::abs(n.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 u = glm::normalize(glm::cross(helper, n));
  const Vec3 v = glm::cross(n, u);
  const Index a = m.add_vertex(origin), b = m.add_vertex(origin + u), c = m.add_vertex(origin + v);
  m.add_face({a, b, c});
}

Vec3 random_unit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return glm::normalize(Vec3(g(rng), g(rng), g(rng)));
}

}  // namespace

TEST(NormalTable, CubeHasSixDistinctNormalsOneFaceEach) {
  const PolygonMesh cube = split_box(1, 1, 1);
  const NormalTable table(cube);
  ASSERT_EQ(table.distinct_count(), 6u);
  for (NormalTable::Index e = 0; e < table.distinct_count(); ++e) {
    ASSERT_EQ(table.faces(e).size(), 1u);
    const Vec3 n = table.normal(e);
    EXPECT_NEAR(glm::length(n), 1.0, 1e-12);
    // Axis-aligned: one component is +-1.
    EXPECT_NEAR(std::max({std::abs(n.x), std::abs(n.y), std::abs(n.z)}), 1.0, 1e-12);
  }
  for (Vec3 axis : {Vec3(1, 0, 0), Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(0, 0, -1)}) {
    const auto e = table.find(axis * 3.0);  // any length
    ASSERT_NE(e, NormalTable::kNone);
    EXPECT_GT(glm::dot(table.normal(e), axis), 0.9999);
  }
  EXPECT_EQ(table.find(glm::normalize(Vec3(1, 1, 0))), NormalTable::kNone);
  EXPECT_EQ(table.find(Vec3(0.0)), NormalTable::kNone);
  EXPECT_EQ(table.find(Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 1)), NormalTable::kNone);
}

TEST(NormalTable, ReferenceTableListsFacesAndTheirVertices) {
  const PolygonMesh box = split_box(2, 3, 1);
  const NormalTable table(box);
  ASSERT_EQ(table.distinct_count(), 6u);
  std::size_t total_faces = 0;
  for (NormalTable::Index e = 0; e < table.distinct_count(); ++e) {
    const auto rows = table.vertex_indices(e);
    const auto faces = table.faces(e);
    ASSERT_EQ(rows.size(), faces.size());
    total_faces += faces.size();
    for (std::size_t i = 0; i < faces.size(); ++i) {
      const auto verts = box.face(faces[i]);
      EXPECT_EQ(rows[i], std::vector<Index>(verts.begin(), verts.end()));
      EXPECT_EQ(table.entry_of_face(faces[i]), e);
    }
    // Every vertex of the entry lies on the same side plane.
    const auto verts = table.distinct_vertices(e);
    const Vec3 n = table.normal(e);
    const double d = glm::dot(box.position(verts[0]), n);
    for (Index v : verts) EXPECT_NEAR(glm::dot(box.position(v), n), d, 1e-12);
  }
  EXPECT_EQ(total_faces, box.face_count());
  const auto entries = table.entries();
  ASSERT_EQ(entries.size(), table.distinct_count());
  for (NormalTable::Index e = 0; e < entries.size(); ++e) {
    EXPECT_EQ(entries[e].normal, table.normal(e));
    EXPECT_TRUE(std::equal(entries[e].faces.begin(), entries[e].faces.end(), table.faces(e).begin(), table.faces(e).end()));
  }
  // Top (+z) of a 2x3 split box: 6 quads over 12 vertices.
  const auto top = table.find(Vec3(0, 0, 1));
  ASSERT_NE(top, NormalTable::kNone);
  EXPECT_EQ(table.faces(top).size(), 6u);
  EXPECT_EQ(table.distinct_vertices(top).size(), 12u);
}

TEST(NormalTable, TableOutlivesItsMesh) {
  NormalTable::Index face_count = 0;
  auto table = [&] {
    const PolygonMesh box = split_box(1, 1, 1);
    face_count = static_cast<NormalTable::Index>(box.face_count());
    return NormalTable(box);
  }();
  EXPECT_EQ(table.face_count(), face_count);
  for (NormalTable::Index e = 0; e < table.distinct_count(); ++e) EXPECT_EQ(table.vertex_indices(e)[0].size(), 4u);
}

TEST(NormalTable, CylinderWithNFacetsHasNPlusTwoNormals) {
  for (int n : {3, 8, 24, 100}) {
    const NormalTable table(cylinder(n));
    EXPECT_EQ(table.distinct_count(), std::size_t(n + 2)) << n << " facets";
  }
}

TEST(NormalTable, NormalsWithinTheToleranceMergeAndBeyondItDoNot) {
  PolygonMesh close, apart;
  add_triangle_with_normal(close, tilted_z(0.0));
  add_triangle_with_normal(close, tilted_z(0.2));
  add_triangle_with_normal(apart, tilted_z(0.0));
  add_triangle_with_normal(apart, tilted_z(2.0));
  EXPECT_EQ(NormalTable(close).distinct_count(), 1u);
  EXPECT_EQ(NormalTable(apart).distinct_count(), 2u);
  // A wider tolerance merges the 2 degree pair.
  EXPECT_EQ(NormalTable(apart, 3.0 * kDeg).distinct_count(), 1u);
  // Lookups honour the same tolerance.
  const NormalTable table(apart);
  EXPECT_EQ(table.find(tilted_z(0.3)), table.entry_of_face(0));
  EXPECT_EQ(table.find(tilted_z(1.8)), table.entry_of_face(1));
  EXPECT_EQ(table.find(tilted_z(1.0)), NormalTable::kNone);
}

TEST(NormalTable, RepresentativesDoNotDrift) {
  // A fan of faces 0.3 degrees apart each: chaining would merge all of them,
  // greedy grouping against fixed representatives must not.
  PolygonMesh m;
  for (int i = 0; i < 20; ++i) add_triangle_with_normal(m, tilted_z(0.3 * i));
  const NormalTable table(m);
  EXPECT_GT(table.distinct_count(), 5u);
  for (NormalTable::Index e = 0; e < table.distinct_count(); ++e)
    for (Index f : table.faces(e)) EXPECT_GE(glm::dot(table.face_normal(f), table.normal(e)), std::cos(table.tolerance()));
}

TEST(NormalTable, HashGridMatchesBruteForceGreedyGrouping) {
  // Clustered random normals around a few directions, so that many faces fall
  // near cell borders and several entries compete for one face.
  std::mt19937 rng(7);
  // 0.01 degrees is below the grid's floor on the cell size (cells wider than
  // needed), 45 degrees the largest tolerance allowed.
  for (double tolerance : {0.01 * kDeg, 0.5 * kDeg, 5.0 * kDeg, 45.0 * kDeg}) {
    PolygonMesh m;
    std::vector<Vec3> centres;
    for (int c = 0; c < 12; ++c) centres.push_back(random_unit(rng));
    std::normal_distribution<double> jitter(0.0, tolerance);
    for (int i = 0; i < 3000; ++i) {
      const Vec3 n = glm::normalize(centres[i % centres.size()] + jitter(rng) * random_unit(rng));
      add_triangle_with_normal(m, n, Vec3(i, 0, 0));
    }
    const NormalTable table(m, tolerance);

    std::vector<Vec3> reps;
    const double cos_tol = std::cos(tolerance);
    for (Index f = 0; f < m.face_count(); ++f) {
      const Vec3 n = table.face_normal(f);
      Index expected = NormalTable::kNone;
      for (Index e = 0; e < reps.size() && expected == NormalTable::kNone; ++e)
        if (glm::dot(reps[e], n) >= cos_tol) expected = e;
      if (expected == NormalTable::kNone) {
        expected = static_cast<Index>(reps.size());
        reps.push_back(n);
      }
      ASSERT_EQ(table.entry_of_face(f), expected) << "face " << f << " tolerance " << tolerance;
    }
    ASSERT_EQ(table.distinct_count(), reps.size());

    for (int q = 0; q < 2000; ++q) {
      const Vec3 n = glm::normalize(centres[q % centres.size()] + jitter(rng) * random_unit(rng));
      Index expected = NormalTable::kNone;
      for (Index e = 0; e < reps.size() && expected == NormalTable::kNone; ++e)
        if (glm::dot(reps[e], n) >= cos_tol) expected = e;
      ASSERT_EQ(table.find(n), expected) << "query " << q;
    }
  }
}

TEST(NormalTable, DegenerateFacesGoInNoEntry) {
  PolygonMesh m = split_box(1, 1, 1);
  const Index a = m.add_vertex(Vec3(0, 0, 0)), b = m.add_vertex(Vec3(1, 1, 1)), c = m.add_vertex(Vec3(2, 2, 2));
  const Index collinear = m.add_face({a, b, c});
  const Index repeated = m.add_face({a, a, b});
  const Index nan_vertex = m.add_vertex(Vec3(std::numeric_limits<double>::quiet_NaN(), 0, 0));
  const Index with_nan = m.add_face({a, b, nan_vertex});
  const NormalTable table(m);
  EXPECT_EQ(table.distinct_count(), 6u);
  EXPECT_EQ(table.degenerate_face_count(), 3u);
  for (Index f : {collinear, repeated, with_nan}) {
    EXPECT_EQ(table.entry_of_face(f), NormalTable::kNone);
    EXPECT_EQ(table.face_normal(f), Vec3(0.0));
  }
}

TEST(NormalTable, StoredNormalsAreUsedAndMissingOnesComputed) {
  PolygonMesh m = split_box(1, 1, 1);
  std::vector<Vec3> stored = m.face_normals();
  stored[0] = Vec3(0.0);  // "missing" in the file
  stored[1] = glm::normalize(Vec3(0.3, 0.0, 1.0));  // the file's own (odd) normal wins
  m.set_face_normals(stored);
  const NormalTable table(m);
  EXPECT_GT(glm::dot(table.face_normal(0), Vec3(0, 0, -1)), 1.0 - 1e-12);
  EXPECT_EQ(table.face_normal(1), stored[1]);
  // The top face now carries the file's tilted normal, so +z is gone.
  EXPECT_EQ(table.distinct_count(), 6u);
  EXPECT_EQ(table.find(Vec3(0, 0, 1)), NormalTable::kNone);
  EXPECT_EQ(table.find(stored[1]), table.entry_of_face(1));
}

TEST(NormalTable, RejectsToleranceOutOfRange) {
  const PolygonMesh m = split_box(1, 1, 1);
  EXPECT_THROW(NormalTable(m, 0.0), std::invalid_argument);
  EXPECT_THROW(NormalTable(m, -1.0), std::invalid_argument);
  EXPECT_THROW(NormalTable(m, 1.0), std::invalid_argument);
  EXPECT_THROW(NormalTable(m, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_NO_THROW(NormalTable(m, 1e-9));  // tiny tolerances still work (cells are floored)
  EXPECT_EQ(NormalTable(m, 1e-9).distinct_count(), 6u);
}

TEST(NormalTable, EmptyMesh) {
  const NormalTable table{PolygonMesh{}};
  EXPECT_EQ(table.distinct_count(), 0u);
  EXPECT_EQ(table.find(Vec3(0, 0, 1)), NormalTable::kNone);
}
