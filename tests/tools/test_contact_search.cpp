// The search for faces held against each other (attachable_face.hpp, the
// region trees of make_snap_component) against the rule it implements,
// applied here to every pair of regions: on generated "villages" of many
// small buildings, some curved, at random placements with even and uneven
// scales, it must pick exactly the pair the rule picks.
#include <gtest/gtest.h>

#include <limits>
#include <numbers>
#include <optional>
#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "snap_meshes.hpp"
#include "test_support.hpp"
#include "tools/attachable_face.hpp"
#include "tools/cut_by_plane.hpp"
#include "tools/mesh_io.hpp"
#include "tools/polygon2d.hpp"

using tools::AttachableFace;
using tools::PolygonMesh;
using tools::SnapComponent;
using tools::Transform;
using tools::Vec2;
using tools::Vec3;

namespace {

// Houses on a grid: boxes and octagonal or hexagonal towers of random sizes,
// standing on z = `floor`, or hanging from it (mirrored in z, faces turned
// back out) when `hanging`.
PolygonMesh village(std::mt19937& rng, int rows, double floor, bool hanging) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PolygonMesh m;
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < rows; ++j) {
      const double height = 1.0 + 3.0 * u(rng);
      PolygonMesh house =
          (i + j) % 3 == 0
              ? snaptest::prism(snaptest::regular_polygon((i + j) % 2 ? 8 : 6, 0.8 + 0.6 * u(rng), u(rng)), height)
              : snaptest::grid_box(Vec3(1.0 + u(rng), 1.0 + u(rng), height), 1 + (i * j) % 3, Vec3(0, 0, 0.5 * height));
      const Vec3 at(4.0 * i + 0.3 * u(rng), 4.0 * j + 0.3 * u(rng), floor);
      for (Vec3& p : house.positions()) p = at + Vec3(p.x, p.y, hanging ? -p.z : p.z);
      m.append(house);
    }
  if (!hanging) return m;
  PolygonMesh turned;
  for (const Vec3& p : m.positions()) turned.add_vertex(p);
  for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) {
    const auto face = m.face(f);
    turned.add_face(std::vector<PolygonMesh::Index>(face.rbegin(), face.rend()));
  }
  return turned;
}

struct RulePair {
  PolygonMesh::Index master, slave;
};

// The rule of attachable_face.hpp over every pair of regions.
std::optional<RulePair> contact_by_every_pair(const SnapComponent& master, const Transform& tm,
                                              const SnapComponent& slave, const Transform& ts) {
  struct Placed {
    PolygonMesh::Index region;
    Vec3 normal, centroid;
    double radius;
    const std::vector<Vec3>* outline;
  };
  auto place = [](const SnapComponent& c, const Transform& t) {
    std::vector<Placed> out;
    for (PolygonMesh::Index r = 0; r < c.regions.size(); ++r) {
      if (c.region_outlines[r].empty()) continue;
      Placed p{r, t.apply_normal(c.regions[r].normal), t.apply_point(c.regions[r].centroid), 0.0, &c.region_outlines[r][0]};
      for (const Vec3& q : *p.outline) p.radius = std::max(p.radius, glm::length(t.apply_point(q) - p.centroid));
      out.push_back(p);
    }
    return out;
  };
  auto rectangle = [](const Placed& p, const Transform& t, const tools::PlaneFrame& frame, Vec2& lo, Vec2& hi) {
    lo = Vec2(std::numeric_limits<double>::infinity());
    hi = -lo;
    for (const Vec3& q : *p.outline) {
      const Vec2 f = frame.flat(t.apply_point(q));
      lo = glm::min(lo, f);
      hi = glm::max(hi, f);
    }
  };
  struct Found {
    RulePair pair;
    double gap, band, overlap, offset;
  };
  std::vector<Found> found;
  for (const Placed& m : place(master, tm))
    for (const Placed& s : place(slave, ts)) {
      if (glm::dot(m.normal, s.normal) > -std::cos(tools::kContactMaxAngleRadians)) continue;
      const double gap = glm::dot(s.centroid - m.centroid, m.normal);
      if (std::abs(gap) > tools::kContactMaxGap * 2.0 * std::min(m.radius, s.radius)) continue;
      const Vec3 along = s.centroid - m.centroid - gap * m.normal;
      if (glm::length(along) >= m.radius + s.radius) continue;
      const tools::PlaneFrame frame = tools::plane_frame(m.normal);
      Vec2 mlo, mhi, slo, shi;
      rectangle(m, tm, frame, mlo, mhi);
      rectangle(s, ts, frame, slo, shi);
      const Vec2 common = glm::min(mhi, shi) - glm::max(mlo, slo);
      if (!(common.x > 0.0) || !(common.y > 0.0)) continue;
      const double ma = (mhi - mlo).x * (mhi - mlo).y, sa = (shi - slo).x * (shi - slo).y;
      const double c = common.x * common.y;
      if (!(std::min(ma, sa) > 0.0) || c / std::min(ma, sa) < tools::kContactMinOverlap) continue;
      found.push_back({{m.region, s.region}, std::abs(gap), 1e-9 * (m.radius + s.radius), c / (ma + sa - c),
                       glm::length(along)});
    }
  if (found.empty()) return std::nullopt;
  double nearest = std::numeric_limits<double>::infinity(), most = -1.0;
  for (const Found& f : found) nearest = std::min(nearest, f.gap);
  for (const Found& f : found)
    if (f.gap - nearest <= f.band) most = std::max(most, f.overlap);
  const Found* best = nullptr;
  for (const Found& f : found) {
    if (f.gap - nearest > f.band || f.overlap < most - 1e-9) continue;
    if (!best || f.offset < best->offset ||
        (f.offset == best->offset &&
         std::pair(f.pair.master, f.pair.slave) < std::pair(best->pair.master, best->pair.slave)))
      best = &f;
  }
  return best->pair;
}

// Compares the search with the rule at `placements` random placements of the
// slave near `base` (and some moves of the master); returns how many were in contact.
int compare_at_random_placements(const SnapComponent& master, const SnapComponent& slave, const Vec3& up,
                                 int placements, double size, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int in_contact = 0;
  for (int i = 0; i < placements; ++i) {
    Transform ts, tm;
    if (i > 0) {
      const double reach = i % 3 == 0 ? 0.001 : (i % 3 == 1 ? 0.01 : 0.1);
      const Vec3 jitter(u(rng), u(rng), u(rng));
      ts.translation = (jitter - 0.8 * glm::dot(jitter, up) * up) * (reach * size);  // mostly sideways
      // Turned by quarter turns about the up axis (houses land on houses),
      // and a little more about a slightly tilted one.
      const double angle = (i % 4) * 0.5 * std::numbers::pi + (i % 5 == 0 ? 0.0 : 0.03 * u(rng));
      ts.rotation = glm::angleAxis(angle, glm::normalize(up + 0.02 * Vec3(u(rng), u(rng), u(rng))));
      if (i % 7 == 1) ts.scale = Vec3(1.0 + 0.1 * u(rng));
      if (i % 11 == 2) ts.scale = Vec3(1.1, 0.95, 1.0);   // uneven
      if (i % 13 == 3) tm.scale = Vec3(1.0, 1.05, 0.9);  // uneven master
      if (i % 17 == 4) tm = Transform::from_translation(Vec3(5, -3, 2));
    }
    const auto expected = contact_by_every_pair(master, tm, slave, ts);
    const tools::AttachableFaces faces = tools::find_attachable_faces(master, tm, slave, ts);
    if (expected) {
      ++in_contact;
      EXPECT_EQ(faces.master.source, AttachableFace::Source::contact) << "placement " << i;
      EXPECT_EQ(faces.master.region, expected->master) << "placement " << i;
      EXPECT_EQ(faces.slave.region, expected->slave) << "placement " << i;
    } else {
      EXPECT_NE(faces.master.source, AttachableFace::Source::contact) << "placement " << i;
    }
  }
  return in_contact;
}

}  // namespace

TEST(ContactSearch, PicksWhatComparingEveryPairPicksOnGeneratedVillages) {
  std::mt19937 rng(11);
  // The lower village, and one hanging over it whose roofs touch its roofs
  // (their tops at z = 4.05, facing down, over houses up to 4 tall).
  const PolygonMesh below = village(rng, 7, 0.0, false);
  const PolygonMesh above = village(rng, 7, 4.05, true);
  const SnapComponent master = tools::make_snap_component(below);
  const SnapComponent slave = tools::make_snap_component(above);
  ASSERT_GT(master.regions.size(), 200u);
  const double size = below.bounding_box().diagonal();
  const int touching = compare_at_random_placements(master, slave, Vec3(0, 0, 1), 120, size, 5);
  EXPECT_GT(touching, 30) << "too few placements in contact to test the search";
  EXPECT_LT(touching, 120) << "every placement in contact: the far ones test nothing";
}

TEST(ContactSearch, PicksWhatComparingEveryPairPicksOnRealCutPieces) {
  REQUIRE_MODELS();
  // The town hall cut at two thirds of its height, the top put back and moved about.
  const PolygonMesh mesh = tools::import_mesh(testsupport::model_path("rauma-town-hall/rauma_town_hall.glb")).mesh;
  const tools::Aabb box = mesh.bounding_box();
  const tools::CutResult cut =
      tools::cut_by_plane(mesh, {box.min + (2.0 / 3.0) * (box.max - box.min), Vec3(0, 1, 0), std::nullopt});
  const SnapComponent master = tools::make_snap_component(cut.back);
  const SnapComponent slave = tools::make_snap_component(cut.front);
  const int touching = compare_at_random_placements(master, slave, Vec3(0, 1, 0), 80, box.diagonal(), 9);
  EXPECT_GT(touching, 10);
}
