#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <set>

#include "metadata_test_meshes.hpp"
#include "test_support.hpp"
#include "tools/mesh_io.hpp"
#include "tools/planar_regions.hpp"

using tools::PlanarRegion;
using tools::PlanarRegionOptions;
using tools::PolygonMesh;
using tools::Vec3;
using namespace testmeshes;

namespace {

tools::PlanarRegionSet regions_of(const PolygonMesh& m, const PlanarRegionOptions& options = {}) {
  return tools::find_planar_regions(m, tools::build_edge_topology(m), options);
}

// Index of the region with this normal (the test meshes have one per normal).
tools::PlanarRegionSet::View region_with_normal(const tools::PlanarRegionSet& regions, const Vec3& n) {
  for (const auto r : regions)
    if (glm::dot(r.normal, n) > 0.9999) return r;
  throw std::runtime_error("no region with that normal");
}

// Invariants every region must satisfy: loops use region-boundary edges, the
// outer loop is counter-clockwise, holes clockwise, and the signed loop areas
// add up to the region's area (for regions without overlapping faces).
// Takes a PlanarRegion or a PlanarRegionSet::View.
template <class Region>
void expect_consistent_loops(const PolygonMesh& m, const Region& r) {
  ASSERT_FALSE(r.boundary_loops.empty());
  EXPECT_EQ(r.dropped_boundary_chains, 0u);
  double sum = 0.0;
  for (std::size_t i = 0; i < r.boundary_loops.size(); ++i) {
    const auto& loop = r.boundary_loops[i];
    ASSERT_GE(loop.size(), 3u);
    const double a = signed_area(m, loop, r.normal);
    if (i == 0)
      EXPECT_GT(a, 0.0) << "outer loop must run counter-clockwise";
    else
      EXPECT_LT(a, 0.0) << "hole " << i << " must run clockwise";
    sum += a;
  }
  EXPECT_NEAR(sum, r.area, 1e-9 * std::max(1.0, r.area));
}

}  // namespace

TEST(PlanarRegions, CubeHasSixSquareRegions) {
  const PolygonMesh cube = split_box(1, 1, 1);
  const auto regions = regions_of(cube);
  ASSERT_EQ(regions.size(), 6u);
  for (const auto& r : regions) {
    EXPECT_EQ(r.faces.size(), 1u);
    EXPECT_NEAR(r.area, 1.0, 1e-12);
    ASSERT_EQ(r.boundary_loops.size(), 1u);
    EXPECT_EQ(r.boundary_loops[0].size(), 4u);
    const auto face = cube.face(r.faces[0]);
    EXPECT_TRUE(std::is_permutation(face.begin(), face.end(), r.boundary_loops[0].begin()));
    // Face centre of a unit cube side: 0.5 on two axes, 0 or 1 on the normal's axis.
    const Vec3 expected = Vec3(0.5) + 0.5 * r.normal;
    EXPECT_NEAR(glm::length(r.centroid - expected), 0.0, 1e-12);
    expect_consistent_loops(cube, r);
  }
}

TEST(PlanarRegions, SplitBoxSidesMergeIntoOneRegionEach) {
  const PolygonMesh box = split_box(3, 2, 4);
  const auto regions = regions_of(box);
  ASSERT_EQ(regions.size(), 6u);
  std::size_t faces = 0;
  for (const auto& r : regions) {
    faces += r.faces.size();
    ASSERT_EQ(r.boundary_loops.size(), 1u);
    // A w x h side has w*h quads, area w*h and 2(w+h) boundary vertices.
    EXPECT_NEAR(r.area, double(r.faces.size()), 1e-9);
    const auto& loop = r.boundary_loops[0];
    const double perimeter_vertices = double(loop.size());
    const double w_plus_h = perimeter_vertices / 2.0;
    EXPECT_TRUE((w_plus_h == 5.0 && r.faces.size() == 6u) || (w_plus_h == 7.0 && r.faces.size() == 12u) ||
                (w_plus_h == 6.0 && r.faces.size() == 8u))
        << loop.size() << " loop vertices for " << r.faces.size() << " faces";
    expect_consistent_loops(box, r);
    EXPECT_TRUE(std::is_sorted(r.faces.begin(), r.faces.end()));
  }
  EXPECT_EQ(faces, box.face_count());
  const auto top = region_with_normal(regions, Vec3(0, 0, 1));
  EXPECT_NEAR(glm::length(top.centroid - Vec3(1.5, 1.0, 4.0)), 0.0, 1e-12);
}

TEST(PlanarRegions, GrowFromAnyFaceGivesTheSameRegion) {
  const PolygonMesh box = split_box(3, 2, 4);
  const auto topo = tools::build_edge_topology(box);
  const auto all = tools::find_planar_regions(box, topo);
  const auto region_of = all.region_of_faces();
  for (Index f = 0; f < box.face_count(); ++f) {
    const PlanarRegion r = tools::grow_planar_region(box, topo, f);
    EXPECT_TRUE(std::ranges::equal(r.faces, all[region_of[f]].faces)) << "seed " << f;
  }
}

// The set's views, its owning copies and grow_planar_region agree, on a mesh
// with a holed region, single-face regions and many-face regions.
TEST(PlanarRegions, SetViewsMatchOwningCopiesAndGrownRegions) {
  PolygonMesh m = flat_cells({{0, 0}, {1, 0}, {2, 0}, {0, 1}, {2, 1}, {0, 2}, {1, 2}, {2, 2}});
  m.append(cylinder(12));
  m.append(split_box(3, 2, 2));
  const auto topo = tools::build_edge_topology(m);
  const tools::PlanarRegionSet regions = tools::find_planar_regions(m, topo);
  ASSERT_EQ(regions.size(), 1u + 14u + 6u);
  std::size_t visited = 0, faces = 0;
  for (const auto view : regions) {
    const std::size_t r = visited++;
    const PlanarRegion copy = regions.region(r);
    EXPECT_TRUE(std::ranges::equal(view.faces, copy.faces));
    ASSERT_EQ(view.boundary_loops.size(), copy.boundary_loops.size());
    for (std::size_t i = 0; i < copy.boundary_loops.size(); ++i)
      EXPECT_TRUE(std::ranges::equal(view.boundary_loops[i], copy.boundary_loops[i]));
    EXPECT_EQ(view.normal, copy.normal);
    EXPECT_EQ(view.area, copy.area);
    for (Index f : view.faces) EXPECT_EQ(regions.region_of_face(f), r);
    faces += view.faces.size();

    const PlanarRegion grown = tools::grow_planar_region(m, topo, view.faces.back());
    EXPECT_EQ(grown.faces, copy.faces) << "region " << r;
    EXPECT_EQ(grown.boundary_loops, copy.boundary_loops) << "region " << r;
    EXPECT_NEAR(grown.area, copy.area, 1e-12 * std::max(1.0, copy.area));
  }
  EXPECT_EQ(visited, regions.size());
  EXPECT_EQ(faces, m.face_count());
  EXPECT_EQ(regions.region_of_faces().size(), m.face_count());
  EXPECT_EQ(regions[0].boundary_loops.size(), 2u);  // the ring and its hole
}

TEST(PlanarRegions, LShapedRegion) {
  const PolygonMesh m = flat_cells({{0, 0}, {1, 0}, {2, 0}, {0, 1}, {0, 2}});
  const auto regions = regions_of(m);
  ASSERT_EQ(regions.size(), 1u);
  const auto& r = regions[0];
  EXPECT_NEAR(r.area, 5.0, 1e-12);
  EXPECT_NEAR(glm::length(r.centroid - Vec3(1.1, 1.1, 0.0)), 0.0, 1e-12);
  EXPECT_NEAR(glm::length(r.normal - Vec3(0, 0, 1)), 0.0, 1e-12);
  ASSERT_EQ(r.boundary_loops.size(), 1u);
  EXPECT_EQ(r.boundary_loops[0].size(), 12u);  // 12 unit edges around the L
  expect_consistent_loops(m, r);
}

TEST(PlanarRegions, RingRegionHasAClockwiseHole) {
  const PolygonMesh m = flat_cells({{0, 0}, {1, 0}, {2, 0}, {0, 1}, {2, 1}, {0, 2}, {1, 2}, {2, 2}});
  const auto regions = regions_of(m);
  ASSERT_EQ(regions.size(), 1u);
  const auto& r = regions[0];
  EXPECT_NEAR(r.area, 8.0, 1e-12);
  ASSERT_EQ(r.boundary_loops.size(), 2u);
  EXPECT_EQ(r.boundary_loops[0].size(), 12u);
  EXPECT_NEAR(signed_area(m, r.boundary_loops[0], r.normal), 9.0, 1e-12);
  ASSERT_EQ(r.boundary_loops[1].size(), 4u);
  EXPECT_NEAR(signed_area(m, r.boundary_loops[1], r.normal), -1.0, 1e-12);
  for (Index v : r.boundary_loops[1]) {
    const Vec3 p = m.position(v);
    EXPECT_TRUE((p.x == 1 || p.x == 2) && (p.y == 1 || p.y == 2));
  }
  expect_consistent_loops(m, r);
}

TEST(PlanarRegions, KeyholeFaceDescribesAHole) {
  // One polygon whose bridge edge runs both ways: the bridge cancels out.
  PolygonMesh m;
  const Index a = m.add_vertex(Vec3(0, 0, 0)), b = m.add_vertex(Vec3(3, 0, 0)), c = m.add_vertex(Vec3(3, 3, 0)),
              d = m.add_vertex(Vec3(0, 3, 0));
  const Index e = m.add_vertex(Vec3(1, 1, 0)), f = m.add_vertex(Vec3(1, 2, 0)), g = m.add_vertex(Vec3(2, 2, 0)),
              h = m.add_vertex(Vec3(2, 1, 0));
  m.add_face({a, b, c, d, a, e, f, g, h, e});
  const auto regions = regions_of(m);
  ASSERT_EQ(regions.size(), 1u);
  ASSERT_EQ(regions[0].boundary_loops.size(), 2u);
  EXPECT_EQ(regions[0].boundary_loops[0].size(), 4u);
  EXPECT_EQ(regions[0].boundary_loops[1].size(), 4u);
  EXPECT_NEAR(regions[0].area, 8.0, 1e-12);
  expect_consistent_loops(m, regions[0]);
}

TEST(PlanarRegions, RegionTouchingItselfAtAVertexKeepsItsCornersApart) {
  // Ring with the (2,2) corner cell removed too: cells (2,1) and (1,2) meet
  // only at vertex (2,2), where the hole reaches the outside.
  const PolygonMesh m = flat_cells({{0, 0}, {1, 0}, {2, 0}, {0, 1}, {2, 1}, {0, 2}, {1, 2}});
  const auto regions = regions_of(m);
  ASSERT_EQ(regions.size(), 1u);
  const auto& r = regions[0];
  EXPECT_NEAR(r.area, 7.0, 1e-12);
  // The gap is connected to the outside through the pinch, so there is one
  // loop of all 16 boundary edges that visits the pinch vertex twice.
  ASSERT_EQ(r.boundary_loops.size(), 1u);
  const auto& loop = r.boundary_loops[0];
  ASSERT_EQ(loop.size(), 16u);
  std::size_t pinch_visits = 0;
  for (Index v : loop) pinch_visits += m.position(v) == Vec3(2, 2, 0);
  EXPECT_EQ(pinch_visits, 2u);
  std::set<Index> distinct(loop.begin(), loop.end());
  EXPECT_EQ(distinct.size(), 15u);
  // Between its two visits the loop goes all the way round one side: the
  // signed areas of the two halves are those of the outline (8) and gap (-1).
  auto first = std::find_if(loop.begin(), loop.end(), [&](Index v) { return m.position(v) == Vec3(2, 2, 0); });
  auto second = std::find_if(first + 1, loop.end(), [&](Index v) { return m.position(v) == Vec3(2, 2, 0); });
  const std::vector<Index> inner(first, second);
  const double inner_area = signed_area(m, inner, r.normal);
  EXPECT_TRUE(std::abs(inner_area + 1.0) < 1e-12 || std::abs(inner_area - 8.0) < 1e-12) << inner_area;
  expect_consistent_loops(m, r);
}

TEST(PlanarRegions, CylinderFacetsAreSeparateRegions) {
  const PolygonMesh c = cylinder(24);
  const auto regions = regions_of(c);
  ASSERT_EQ(regions.size(), 26u);
  for (const auto& r : regions) {
    EXPECT_EQ(r.faces.size(), 1u);
    expect_consistent_loops(c, r);
  }
  const auto top = region_with_normal(regions, Vec3(0, 0, 1));
  EXPECT_EQ(top.boundary_loops[0].size(), 24u);
  EXPECT_NEAR(top.centroid.z, 2.0, 1e-12);
  EXPECT_NEAR(glm::length(Vec3(top.centroid.x, top.centroid.y, 0.0)), 0.0, 1e-12);
}

TEST(PlanarRegions, StepTreadsShareANormalButNotARegion) {
  // Lower tread z=0 on x in [0,1], riser at x=1 facing -x, upper tread z=1 on x in [1,2].
  PolygonMesh m;
  const Index a = m.add_vertex(Vec3(0, 0, 0)), b = m.add_vertex(Vec3(1, 0, 0)), c = m.add_vertex(Vec3(1, 1, 0)),
              d = m.add_vertex(Vec3(0, 1, 0));
  const Index e = m.add_vertex(Vec3(1, 0, 1)), f = m.add_vertex(Vec3(2, 0, 1)), g = m.add_vertex(Vec3(2, 1, 1)),
              h = m.add_vertex(Vec3(1, 1, 1));
  m.add_face({a, b, c, d});
  m.add_face({b, e, h, c});
  m.add_face({e, f, g, h});
  const tools::NormalTable table(m);
  EXPECT_EQ(table.distinct_count(), 2u);
  const auto regions = regions_of(m);
  ASSERT_EQ(regions.size(), 3u);
  EXPECT_NEAR(glm::dot(regions[0].normal, Vec3(0, 0, 1)), 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(regions[1].normal, Vec3(-1, 0, 0)), 1.0, 1e-12);
  EXPECT_NEAR(glm::dot(regions[2].normal, Vec3(0, 0, 1)), 1.0, 1e-12);
}

TEST(PlanarRegions, NormalToleranceAndPlaneToleranceBothApply) {
  // Two unit squares sharing the edge x=1, the second bent down by `degrees`.
  auto hinge = [](double degrees) {
    PolygonMesh m;
    const double t = degrees * std::numbers::pi / 180.0;
    const Index a = m.add_vertex(Vec3(0, 0, 0)), b = m.add_vertex(Vec3(1, 0, 0)), c = m.add_vertex(Vec3(1, 1, 0)),
                d = m.add_vertex(Vec3(0, 1, 0));
    const Index e = m.add_vertex(Vec3(1 + std::cos(t), 0, -std::sin(t))),
                f = m.add_vertex(Vec3(1 + std::cos(t), 1, -std::sin(t)));
    m.add_face({a, b, c, d});
    m.add_face({b, e, f, c});
    return m;
  };
  PlanarRegionOptions loose_plane;
  loose_plane.plane_offset_tolerance = 0.01;
  EXPECT_EQ(regions_of(hinge(0.2), loose_plane).size(), 1u);
  EXPECT_EQ(regions_of(hinge(2.0), loose_plane).size(), 2u);
  // By default the 0.2 degree hinge moves the far edge 3.5e-3 off the plane:
  // more than 1e-5 of the diagonal, so the faces are not one plane.
  EXPECT_EQ(regions_of(hinge(0.2)).size(), 2u);
  EXPECT_EQ(regions_of(hinge(0.0)).size(), 1u);
}

TEST(PlanarRegions, GentleCurveDoesNotCreepIntoOneRegion) {
  // A strip bending 0.3 degrees per quad: each neighbour is within the normal
  // tolerance of the last, but regions compare against their seed.
  PolygonMesh m;
  Vec3 p(0.0);
  Index prev0 = m.add_vertex(p), prev1 = m.add_vertex(p + Vec3(0, 1, 0));
  for (int i = 0; i < 12; ++i) {
    const double t = 0.3 * i * std::numbers::pi / 180.0;
    p += Vec3(std::cos(t), 0, std::sin(t));
    const Index v0 = m.add_vertex(p), v1 = m.add_vertex(p + Vec3(0, 1, 0));
    m.add_face({prev0, v0, v1, prev1});
    prev0 = v0;
    prev1 = v1;
  }
  PlanarRegionOptions loose_plane;
  loose_plane.plane_offset_tolerance = 1.0;
  const auto regions = regions_of(m, loose_plane);
  EXPECT_EQ(regions.size(), 6u);  // pairs of quads: 0.3 degrees joins, 0.6 does not
  for (const auto& r : regions) {
    const Vec3 seed_normal = m.face_normal(r.faces.front());
    for (Index f : r.faces)
      EXPECT_GE(glm::dot(m.face_normal(f), seed_normal), std::cos(tools::kDefaultNormalToleranceRadians));
    // Not flat, so projected loop areas need not add up: just one closed outline.
    ASSERT_EQ(r.boundary_loops.size(), 1u);
    EXPECT_EQ(r.boundary_loops[0].size(), 2 * r.faces.size() + 2);
  }
}

TEST(PlanarRegions, DegenerateFacesAreInNoRegion) {
  PolygonMesh m = split_box(2, 2, 2);
  // A collinear sliver along the top's edge and a face with a repeated vertex.
  const Index a = m.add_vertex(Vec3(0, 0, 2)), b = m.add_vertex(Vec3(1, 0, 2));
  const Index sliver = m.add_face({a, b, m.add_vertex(Vec3(2, 0, 2))});
  const Index repeated = m.add_face({a, a, b});
  const auto topo = tools::build_edge_topology(m);
  const auto regions = tools::find_planar_regions(m, topo);
  ASSERT_EQ(regions.size(), 6u);
  const auto region_of = regions.region_of_faces();
  EXPECT_EQ(region_of[sliver], tools::NormalTable::kNone);
  EXPECT_EQ(region_of[repeated], tools::NormalTable::kNone);
  for (const auto& r : regions) expect_consistent_loops(m, r);
  EXPECT_THROW((void)tools::grow_planar_region(m, topo, sliver), std::invalid_argument);
  EXPECT_THROW((void)tools::grow_planar_region(m, topo, Index(m.face_count())), std::out_of_range);
}

TEST(PlanarRegions, NonManifoldFinIsItsOwnRegion) {
  // A unit square split along its diagonal, with a vertical fin on the diagonal.
  PolygonMesh m;
  const Index a = m.add_vertex(Vec3(0, 0, 0)), b = m.add_vertex(Vec3(1, 0, 0)), c = m.add_vertex(Vec3(1, 1, 0)),
              d = m.add_vertex(Vec3(0, 1, 0)), top = m.add_vertex(Vec3(0.5, 0.5, 1));
  m.add_face({a, b, c});
  m.add_face({a, c, d});
  const Index fin = m.add_face({a, c, top});
  const auto topo = tools::build_edge_topology(m);
  ASSERT_EQ(topo.non_manifold_edge_count(), 1u);
  const auto regions = tools::find_planar_regions(m, topo);
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_TRUE(std::ranges::equal(regions[0].faces, std::vector<Index>{0, 1}));
  ASSERT_EQ(regions[0].boundary_loops.size(), 1u);
  EXPECT_EQ(regions[0].boundary_loops[0].size(), 4u);
  EXPECT_NEAR(regions[0].area, 1.0, 1e-12);
  expect_consistent_loops(m, regions[0]);
  EXPECT_TRUE(std::ranges::equal(regions[1].faces, std::vector<Index>{fin}));
  expect_consistent_loops(m, regions[1]);
}

TEST(PlanarRegions, DuplicatedFaceDoesNotBreakTracing) {
  // The same quad twice (a common defect of exported models): both copies
  // join one region; the doubled boundary still closes into loops.
  PolygonMesh m = flat_cells({{0, 0}, {1, 0}});
  m.add_face({0, 1, 2, 3});  // copy of the first quad
  const auto regions = regions_of(m);
  ASSERT_EQ(regions.size(), 1u);
  EXPECT_EQ(regions[0].dropped_boundary_chains, 0u);
  for (const auto& loop : regions[0].boundary_loops) EXPECT_GE(loop.size(), 3u);
}

TEST(PlanarRegions, ManyCoincidentCopiesOfACubeGiveSixRegionsWithOneLoopPerCopy) {
  // 4,096 copies of a unit cube's six faces over one set of 8 vertices: each
  // edge is shared by 8,192 faces. Analytically: six regions, side s holding
  // faces s, s + 6, s + 12, ...; area 4,096 (each copy counts), centroid the
  // side's centre, and 4,096 loops, each the side's four corners in the
  // face's own order.
  constexpr int kCopies = 4096;
  const PolygonMesh cube = split_box(1, 1, 1);
  const PolygonMesh m = coincident_copies(cube, kCopies);
  ASSERT_EQ(m.face_count(), 6u * kCopies);
  const auto regions = regions_of(m);
  ASSERT_EQ(regions.size(), 6u);
  for (std::size_t r = 0; r < 6; ++r) {
    const auto region = regions[r];
    const auto side = cube.face(static_cast<Index>(r));
    ASSERT_EQ(region.faces.size(), std::size_t(kCopies));
    for (std::size_t k = 0; k < region.faces.size(); ++k) EXPECT_EQ(region.faces[k], r + 6 * k);
    EXPECT_NEAR(region.area, double(kCopies), 1e-9 * kCopies);
    Vec3 centre(0.0), expected_normal = glm::cross(cube.position(side[1]) - cube.position(side[0]),
                                                   cube.position(side[2]) - cube.position(side[1]));
    for (Index v : side) centre += cube.position(v) / 4.0;
    EXPECT_NEAR(glm::length(region.centroid - centre), 0.0, 1e-9);
    EXPECT_NEAR(glm::dot(region.normal, glm::normalize(expected_normal)), 1.0, 1e-12);
    EXPECT_EQ(region.dropped_boundary_chains, 0u);
    ASSERT_EQ(region.boundary_loops.size(), std::size_t(kCopies));
    for (const auto loop : region.boundary_loops) {
      ASSERT_EQ(loop.size(), 4u);
      // A rotation of the side's corner order.
      const auto first = std::find(side.begin(), side.end(), loop[0]);
      ASSERT_NE(first, side.end());
      const std::size_t offset = std::size_t(first - side.begin());
      for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(loop[i], side[(offset + i) % 4]);
    }
  }
  const PlanarRegion grown = tools::grow_planar_region(m, tools::build_edge_topology(m), 6 * 100 + 2);
  EXPECT_EQ(grown.faces.size(), std::size_t(kCopies));
  EXPECT_EQ(grown.boundary_loops.size(), std::size_t(kCopies));
}

TEST(PlanarRegions, RejectsBadOptionsAndForeignTopology) {
  const PolygonMesh box = split_box(1, 1, 1);
  const auto topo = tools::build_edge_topology(box);
  PlanarRegionOptions bad;
  bad.normal_tolerance_radians = 0.0;
  EXPECT_THROW((void)tools::find_planar_regions(box, topo, bad), std::invalid_argument);
  bad = {};
  bad.plane_offset_tolerance = -1.0;
  EXPECT_THROW((void)tools::find_planar_regions(box, topo, bad), std::invalid_argument);
  const PolygonMesh other = split_box(2, 1, 1);
  EXPECT_THROW((void)tools::find_planar_regions(other, topo), std::invalid_argument);
  EXPECT_TRUE(regions_of(PolygonMesh{}).empty());
}

// --- real models ------------------------------------------------------------

namespace {

// Structural invariants that hold on any input, however messy: regions
// partition the non-degenerate faces, every face of a region agrees with its
// seed, loops run along the region's own boundary half-edges, and where the
// region has no non-manifold edge its loops enclose exactly its area.
/// Adds to area_checked how many regions had their loop areas checked.
void check_regions_of_model(const std::string& relative, std::size_t& area_checked) {
  const PolygonMesh m = tools::import_mesh(testsupport::model_path(relative)).mesh;
  const auto topo = tools::build_edge_topology(m);
  const auto regions = tools::find_planar_regions(m, topo);
  const tools::NormalTable table(m);
  const auto region_of = regions.region_of_faces();
  const double cos_tol = std::cos(tools::kDefaultNormalToleranceRadians);
  const double plane_tol = PlanarRegionOptions{}.plane_offset_tolerance * m.bounding_box().diagonal();

  std::vector<int> times_seen(m.face_count(), 0);
  for (std::size_t r = 0; r < regions.size(); ++r) {
    const auto region = regions[r];
    ASSERT_FALSE(region.faces.empty());
    const Index seed = region.faces.front();
    const Vec3 n = table.face_normal(seed);
    const Vec3 origin = m.position(m.face(seed)[0]);
    double area = 0.0;
    for (Index f : region.faces) {
      ++times_seen[f];
      area += m.face_area(f);
      if (f == seed) continue;  // the seed is in its region even when warped
      ASSERT_GE(glm::dot(table.face_normal(f), n), cos_tol) << relative << " region " << r;
      for (Index v : m.face(f)) ASSERT_LE(std::abs(glm::dot(m.position(v) - origin, n)), plane_tol);
    }
    ASSERT_NEAR(region.area, area, 1e-9 * std::max(1.0, area));

    // Directed region half-edges, to check that loops follow them.
    std::set<std::pair<Index, Index>> half_edges;
    bool manifold = true;
    for (Index f : region.faces) {
      const auto verts = m.face(f);
      for (std::size_t i = 0; i < verts.size(); ++i) {
        half_edges.insert({verts[i], verts[(i + 1) % verts.size()]});
        manifold = manifold && !topo.is_non_manifold(topo.corner_edge[m.first_corner(f) + i]);
      }
    }
    double loop_sum = 0.0;
    for (const auto& loop : region.boundary_loops) {
      ASSERT_GE(loop.size(), 3u);
      for (std::size_t i = 0; i < loop.size(); ++i)
        ASSERT_TRUE(half_edges.count({loop[i], loop[(i + 1) % loop.size()]})) << relative << " region " << r;
      loop_sum += signed_area(m, loop, region.normal);
    }
    if (manifold && region.dropped_boundary_chains == 0) {
      ++area_checked;
      // Faces may tilt by the normal tolerance against the region's mean
      // normal, which shrinks their projected area by up to 1 - cos.
      const double tilt = 1.0 - std::cos(2.0 * tools::kDefaultNormalToleranceRadians);
      EXPECT_NEAR(loop_sum, region.area, (tilt + 1e-9) * region.area + 1e-12) << relative << " region " << r;
    }
  }
  for (Index f = 0; f < m.face_count(); ++f)
    ASSERT_EQ(times_seen[f], table.entry_of_face(f) == tools::NormalTable::kNone ? 0 : 1) << relative << " face " << f;
}

}  // namespace

TEST(PlanarRegions, RealModelsHoldTheInvariants) {
  REQUIRE_MODELS();
  std::size_t area_checked = 0;
  for (const char* model : {"quaternius-house1/House1.fbx", "castle-village/medieval_castle_with_village.glb",
                            "drummyfish-house2/house2_baked.obj", "kenney-castle-kit/wallDoor.fbx"})
    check_regions_of_model(model, area_checked);
  EXPECT_GT(area_checked, 1000u);  // the loop-area check was not vacuous
}
