// The plane cut on every real model in the shared folder, by several planes.
// Downloaded buildings are open, non-manifold and self-intersecting; the cut
// must still give valid meshes, cap what closes, and say what did not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <set>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "mesh_corpus.hpp"
#include "test_support.hpp"
#include "tools/cut_by_plane.hpp"
#include "tools/mesh_io.hpp"
#include "tools/mesh_measures.hpp"

namespace {

using tools::CutPlane;
using tools::CutResult;
using tools::PolygonMesh;
using tools::Vec3;

void expect_valid_faces(const PolygonMesh& m) {
  for (const Vec3& p : m.positions()) {
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
  }
  for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) {
    ASSERT_GE(m.valence(f), 3u);
    for (auto v : m.face(f)) {
      ASSERT_LT(v, m.vertex_count());
    }
    ASSERT_LT(m.face_material(f), m.materials().size());
  }
  if (m.has_uvs()) {
    ASSERT_EQ(m.corner_uvs().size(), m.corner_count());
  }
}

// Cap edges with no face using them the other way: a cap that leaves a gap.
std::size_t unmatched_cap_edges(const PolygonMesh& m, const std::vector<bool>& is_cap, const std::vector<PolygonMesh::Index>& source) {
  std::unordered_map<std::uint64_t, int> directed;
  auto key = [](PolygonMesh::Index a, PolygonMesh::Index b) { return (std::uint64_t(a) << 32) | b; };
  for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) {
    const auto v = m.face(f);
    for (std::size_t i = 0; i < v.size(); ++i) ++directed[key(v[i], v[(i + 1) % v.size()])];
  }
  std::size_t unmatched = 0;
  for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) {
    if (!is_cap[f] || source[f] != CutResult::kCapFace) continue;
    const auto v = m.face(f);
    for (std::size_t i = 0; i < v.size(); ++i) unmatched += !directed.count(key(v[(i + 1) % v.size()], v[i]));
  }
  return unmatched;
}

class CutRealModel : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(CutRealModel, SeveralPlanesGiveValidPartsAndAClearReport) {
  REQUIRE_MODELS();
  const auto model = tools::import_mesh(GetParam());
  const PolygonMesh& mesh = model.mesh;
  ASSERT_GT(mesh.face_count(), 0u);
  const tools::Aabb box = mesh.bounding_box();
  const Vec3 c = box.center(), s = box.size();
  const Vec3 ref = c;
  const PolygonMesh triangles = testcorpus::triangulated(mesh);
  double area = 0.0;
  for (PolygonMesh::Index f = 0; f < mesh.face_count(); ++f) area += mesh.face_area(f);

  const std::vector<std::pair<const char*, CutPlane>> planes = {
      {"horizontal", {c, {0, 1, 0}, std::nullopt}},
      {"vertical x", {c + Vec3(0.13 * s.x, 0, 0), {1, 0, 0}, std::nullopt}},
      {"vertical z", {c - Vec3(0, 0, 0.21 * s.z), {0, 0, 1}, std::nullopt}},
      {"oblique", {c + 0.05 * s, glm::normalize(Vec3(0.3, 1.0, -0.45)), std::nullopt}},
      {"bounded", {c + Vec3(0, 0.2 * s.y, 0), {0, 1, 0}, tools::CutRectangle{{0, 0, 1}, 0.3 * s.x + 1e-9, 0.3 * s.z + 1e-9}}},
  };
  for (const auto& [name, plane] : planes) {
    SCOPED_TRACE(name);
    CutResult r;
    ASSERT_NO_THROW(r = tools::cut_by_plane(mesh, plane));
    expect_valid_faces(r.front);
    expect_valid_faces(r.back);
    const auto& rep = r.report;
    // The cut only splits faces and adds caps in mirrored pairs, so about any
    // one point the signed volumes add up, closed input or not. Checked on
    // triangles: splitting a non-planar n-gon changes its fan, hence its volume.
    const CutResult tr = tools::cut_by_plane(triangles, plane);
    const double v = tools::mesh_volume(triangles, ref);
    const double sum = tools::mesh_volume(tr.front, ref) + tools::mesh_volume(tr.back, ref);
    EXPECT_LE(std::abs(sum - v), 1e-9 * area * box.diagonal()) << "volume " << v << " parts " << sum;
    // Closed loops are capped without gaps, unless loops crossed each other.
    if (rep.cap_crossings == 0 && rep.cap_touching_points == 0) {
      // Only the bridges across gaps in unwelded input are cap edges no wall shares.
      EXPECT_LE(unmatched_cap_edges(r.front, r.front_is_cap, r.front_source_face), rep.gaps_bridged);
      EXPECT_LE(unmatched_cap_edges(r.back, r.back_is_cap, r.back_source_face), rep.gaps_bridged);
    }
    EXPECT_EQ(r.front.face_count() + r.back.face_count(),
              mesh.face_count() - rep.split_faces + rep.split_pieces + rep.cap_faces_front + rep.cap_faces_back);
    std::cout << "  " << GetParam().filename().string() << " " << name << ": loops cut " << rep.loops_cut
              << ", skipped " << rep.loops_skipped << ", outside " << rep.loops_outside << ", not separating "
              << rep.loops_not_separating << ", capped " << rep.loops_capped << ", caps " << rep.caps_front << "/"
              << rep.caps_back << ", open chains " << rep.open_chains.size() << ", gaps bridged " << rep.gaps_bridged << ", crossings " << rep.cap_crossings << ", touching " << rep.cap_touching_points
              << ", boundary edges " << rep.boundary_edges_before << " -> " << rep.front_boundary_edges_after << " + "
              << rep.back_boundary_edges_after << ", " << rep.total_ms << " ms\n";
  }
}

INSTANTIATE_TEST_SUITE_P(SharedModels, CutRealModel, ::testing::ValuesIn(testsupport::model_files()),
                         [](const ::testing::TestParamInfo<std::filesystem::path>& info) {
                           std::string name = info.param.stem().string() + "_" + info.param.extension().string().substr(1);
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CutRealModel);

// The suite above has no instance without the models: this says so (and
// fails under CI) instead of the suite vanishing silently.
TEST(CutRealModels, TheSharedModelsAreThere) {
  REQUIRE_MODELS();
  EXPECT_GE(testsupport::model_files().size(), 10u) << "fewer models than ../shared/models/README lists";
}

}  // namespace
