// The collage's building blocks against independent oracles: sampling,
// oriented box, patch frames and moment descriptors, the k-NN index, the
// distance transform and the inside vote.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "collage_meshes.hpp"
#include "tools/descriptor_index.hpp"
#include "tools/distance_field.hpp"
#include "tools/moment_descriptor.hpp"
#include "tools/oriented_box.hpp"
#include "tools/surface_sampling.hpp"

using namespace collagetest;
using tools::Descriptor;
using tools::FrameMode;
using tools::PatchFrame;

namespace {

tools::Quat random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return glm::normalize(tools::Quat(n(rng), n(rng), n(rng), n(rng)));
}

std::vector<Vec3> positions(const tools::SurfaceSampling& s) {
  std::vector<Vec3> p;
  for (const auto& x : s.samples) p.push_back(x.position);
  return p;
}

// A patch with no symmetry and no ambiguity in either frame mode: the
// samples of an L block in a sphere about one of a few fixed points.
std::vector<Vec3> asymmetric_patch() {
  const PolygonMesh m = l_block(6, 5, 3);
  const auto all = positions(tools::sample_surface(m, 4000, 3));
  for (const Vec3& c : {Vec3(2.4, 1.0, -2.4), Vec3(5.0, 2.0, -1.0), Vec3(1.0, 2.5, -4.0), Vec3(3.0, 0.5, -1.5)}) {
    std::vector<Vec3> patch;
    for (const Vec3& p : all)
      if (glm::length(p - c) < 2.5) patch.push_back(p);
    PatchFrame a, b;
    if (tools::canonical_frame(patch, FrameMode::free, a) && tools::canonical_frame(patch, FrameMode::upright, b) &&
        a.ambiguity == 0 && b.ambiguity == 0)
      return patch;
  }
  return {};
}

double relative_difference(const Descriptor& a, const Descriptor& b) {
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    num += (double(a[i]) - b[i]) * (double(a[i]) - b[i]);
    den += double(a[i]) * a[i];
  }
  return std::sqrt(num / den);
}

}  // namespace

TEST(CollageSampling, AreaWeightedAndDeterministic) {
  // A 1 x 1 x 3 box: the four long sides hold 12 of its 14 units of area.
  const PolygonMesh m = box(1, 3, 1);
  const auto a = tools::sample_surface(m, 20000, 42), b = tools::sample_surface(m, 20000, 42);
  ASSERT_EQ(a.samples.size(), 20000u);
  EXPECT_NEAR(a.total_area, 14.0, 1e-12);
  std::size_t sides = 0;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_EQ(a.samples[i].position, b.samples[i].position);  // bit for bit
    if (std::abs(a.samples[i].normal.y) < 0.5) ++sides;
  }
  // Binomial(20000, 6/7): standard deviation about 50.
  EXPECT_NEAR(double(sides), 20000.0 * 12.0 / 14.0, 250.0);
  EXPECT_NE(tools::sample_surface(m, 10, 43).samples[0].position, a.samples[0].position);
}

TEST(CollageSampling, RejectsNanAndEmpty) {
  PolygonMesh m = box(1, 1, 1);
  m.position(0).x = std::nan("");
  EXPECT_THROW((void)tools::sample_surface(m, 10, 1), std::invalid_argument);
  EXPECT_THROW((void)tools::sample_surface(PolygonMesh{}, 10, 1), std::invalid_argument);
}

TEST(CollageOrientedBox, RotatedBoxHasItsOwnDiagonal) {
  std::mt19937 rng(5);
  Transform t;
  t.rotation = random_rotation(rng);
  t.translation = Vec3(3, -1, 2);
  const PolygonMesh m = transformed(box(4, 1, 2), t);
  const tools::OrientedBox b = tools::oriented_bounding_box(m);
  EXPECT_NEAR(b.diagonal(), std::sqrt(16.0 + 1.0 + 4.0), 1e-3 * b.diagonal());
  // The axis-aligned box of the rotated box is larger.
  EXPECT_GT(m.bounding_box().diagonal(), b.diagonal() * 1.01);
}

TEST(CollageDescriptor, InvariantUnderRigidMotionAndScale) {
  const std::vector<Vec3> patch = asymmetric_patch();
  ASSERT_GT(patch.size(), 200u);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> scale(0.2, 5.0), offset(-50.0, 50.0), yaw(0.0, 6.283);
  for (FrameMode mode : {FrameMode::free, FrameMode::upright}) {
    PatchFrame f0;
    ASSERT_TRUE(tools::canonical_frame(patch, mode, f0));
    const Descriptor d0 = tools::moment_descriptor(patch, f0);
    for (int trial = 0; trial < 10; ++trial) {
      Transform t;
      t.rotation = mode == FrameMode::free ? random_rotation(rng) : glm::angleAxis(yaw(rng), Vec3(0, 1, 0));
      t.scale = Vec3(scale(rng));
      t.translation = Vec3(offset(rng), offset(rng), offset(rng));
      std::vector<Vec3> moved;
      for (const Vec3& p : patch) moved.push_back(t.apply_point(p));
      PatchFrame f1;
      ASSERT_TRUE(tools::canonical_frame(moved, mode, f1));
      const Descriptor d1 = tools::moment_descriptor(moved, f1);
      // Float storage and the power sums' rounding: 1e-4 relative.
      EXPECT_LT(relative_difference(d0, d1), 1e-4) << "mode " << int(mode) << " trial " << trial;
      // The placement from the two frames carries each point onto its moved copy.
      const Transform placed = tools::placement_from_frames(f0, f1);
      double worst = 0.0;
      for (std::size_t i = 0; i < patch.size(); ++i) worst = std::max(worst, glm::length(placed.apply_point(patch[i]) - moved[i]));
      EXPECT_LT(worst, 1e-8 * t.scale.x * 10.0) << "mode " << int(mode);
      EXPECT_NEAR(placed.scale.x, t.scale.x, 1e-9 * t.scale.x);
      if (mode == FrameMode::upright) {  // only a turn about +Y
        EXPECT_NEAR(placed.rotation.x, 0.0, 1e-12);
        EXPECT_NEAR(placed.rotation.z, 0.0, 1e-12);
      }
    }
  }
}

TEST(CollageDescriptor, VariantMomentsEqualRecomputedOnes) {
  // A square patch (a box's face) is ambiguous in every way; each variant's
  // moments computed from the base moments equal the moments recomputed from the points.
  const auto pts = positions(tools::sample_surface(box(2, 0.2, 2), 3000, 1));
  for (FrameMode mode : {FrameMode::free, FrameMode::upright}) {
    PatchFrame f;
    ASSERT_TRUE(tools::canonical_frame(pts, mode, f));
    EXPECT_NE(f.ambiguity & tools::kAmbiguousSwap, 0);
    const Descriptor base = tools::moment_descriptor(pts, f);
    const auto variants = tools::frame_variants(f, mode);
    EXPECT_GE(variants.size(), 4u);
    for (const PatchFrame& v : variants) {
      EXPECT_NEAR(glm::determinant(v.axes), 1.0, 1e-12);  // proper
      const Descriptor direct = tools::moment_descriptor(pts, v), derived = tools::variant_moments(base, f, v);
      for (std::size_t i = 0; i < direct.size(); ++i) EXPECT_NEAR(direct[i], derived[i], 1e-5 * (1.0 + std::abs(direct[i])));
    }
  }
}

TEST(CollageDescriptor, MomentsMatchHandComputedValues) {
  // Two points at +-1 on x, frame = identity: M_200 = 1, M_100 = 0, M_400 = 1, all with y or z = 0.
  const std::vector<Vec3> pts{{-1, 0, 0}, {1, 0, 0}};
  PatchFrame f;
  const Descriptor d = tools::moment_descriptor(pts, f);
  EXPECT_FLOAT_EQ(d[0], 1.0f);   // M_000
  EXPECT_FLOAT_EQ(d[1], 0.0f);   // M_100
  EXPECT_FLOAT_EQ(d[4], 1.0f);   // M_200 (first of order 2)
  EXPECT_FLOAT_EQ(d[20], 1.0f);  // M_400 (first of order 4)
  EXPECT_EQ(tools::kDescriptorSize, 120u);
}

TEST(CollageIndex, ExactModesEqualBruteForceAndHnswReachesRecall) {
  std::mt19937 rng(3);
  std::normal_distribution<float> n(0.0f, 1.0f);
  // Clustered data, like descriptors of similar patches: 4000 points about 200 centres.
  std::vector<Descriptor> centres(200), data, queries;
  for (auto& c : centres)
    for (float& v : c) v = n(rng);
  for (int i = 0; i < 4000; ++i) {
    Descriptor d = centres[std::size_t(i) % centres.size()];
    for (float& v : d) v += 0.2f * n(rng);
    data.push_back(d);
  }
  for (int i = 0; i < 200; ++i) {
    Descriptor d = centres[std::size_t(i * 7) % centres.size()];
    for (float& v : d) v += 0.2f * n(rng);
    queries.push_back(d);
  }
  const std::size_t k = 8;
  std::vector<tools::Neighbour> truth;
  tools::brute_force_knn(data, queries, k, truth);
  for (auto kind : {tools::IndexKind::kd_tree, tools::IndexKind::faiss_flat, tools::IndexKind::brute_force}) {
    tools::IndexOptions o;
    o.kind = kind;
    const tools::DescriptorIndex index(data, o);
    std::vector<tools::Neighbour> got;
    index.search(queries, k, got);
    ASSERT_EQ(got.size(), truth.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      // Same neighbours; distances equal to float rounding (FAISS expands |a-b|^2).
      EXPECT_NEAR(got[i].distance2, truth[i].distance2, 1e-3f * (1.0f + truth[i].distance2)) << int(kind);
      if (kind != tools::IndexKind::faiss_flat) {
        EXPECT_EQ(got[i].id, truth[i].id) << int(kind);
      }
    }
  }
  tools::IndexOptions o;
  o.kind = tools::IndexKind::faiss_hnsw;
  const tools::DescriptorIndex hnsw(data, o);
  std::vector<tools::Neighbour> got;
  hnsw.search(queries, k, got);
  std::size_t hits = 0;
  for (std::size_t q = 0; q < queries.size(); ++q)
    for (std::size_t i = 0; i < k; ++i)
      for (std::size_t j = 0; j < k; ++j) hits += got[q * k + i].id == truth[q * k + j].id ? 1 : 0;
  EXPECT_GE(double(hits) / double(queries.size() * k), 0.95);  // recall@8 with ef_search 64
}

TEST(CollageDistanceField, TransformEqualsBruteForce) {
  const glm::ivec3 dims(13, 9, 7);
  std::vector<std::uint8_t> marked(std::size_t(dims.x * dims.y * dims.z), 0);
  std::mt19937 rng(2);
  std::vector<glm::ivec3> sites;
  for (int s = 0; s < 6; ++s) {
    const glm::ivec3 p(int(rng() % 13), int(rng() % 9), int(rng() % 7));
    sites.push_back(p);
    marked[std::size_t((p.z * dims.y + p.y) * dims.x + p.x)] = 1;
  }
  const auto d = tools::squared_distance_transform(marked, dims);
  for (int k = 0; k < dims.z; ++k)
    for (int j = 0; j < dims.y; ++j)
      for (int i = 0; i < dims.x; ++i) {
        int best = 1 << 30;
        for (const auto& s : sites) best = std::min(best, (s.x - i) * (s.x - i) + (s.y - j) * (s.y - j) + (s.z - k) * (s.z - k));
        EXPECT_EQ(d[std::size_t((k * dims.y + j) * dims.x + i)], float(best));
      }
}

TEST(CollageDistanceField, InsideVoteClosedAndFloorless) {
  const PolygonMesh closed = box(2, 2, 2);
  tools::Aabb b = closed.bounding_box();
  const tools::VoxelGrid g = tools::VoxelGrid::around(b, 20, 0.5);
  const auto inside = tools::inside_voxels(closed, g);
  // A floorless copy (bottom face removed) must still be solid.
  PolygonMesh open;
  for (const Vec3& p : closed.positions()) open.add_vertex(p);
  for (PolygonMesh::Index f = 0; f < closed.face_count(); ++f)
    if (closed.face_normal(f).y > -0.5) open.add_face(closed.face(f));
  ASSERT_EQ(open.face_count(), 5u);
  const auto inside_open = tools::inside_voxels(open, g);
  for (int k = 0; k < g.dims.z; ++k)
    for (int j = 0; j < g.dims.y; ++j)
      for (int i = 0; i < g.dims.x; ++i) {
        const Vec3 c = g.centre(i, j, k);
        const bool truth = std::abs(c.x) < 1 && c.y > 0 && c.y < 2 && std::abs(c.z) < 1;
        EXPECT_EQ(inside[g.index(i, j, k)] != 0, truth) << c.x << " " << c.y << " " << c.z;
        EXPECT_EQ(inside_open[g.index(i, j, k)] != 0, truth) << "open " << c.x << " " << c.y << " " << c.z;
      }
}
