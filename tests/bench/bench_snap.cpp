// Snapping speed: BVH build, ray casts, and the whole snap on 100k-face
// components, each beside a baseline measured in the same run.
//
// The components are boxes whose six faces are each an n x n grid of quads
// (n = 129: 99,846 faces), so the attachable faces are large planar regions
// of ~16.6k quads, as on a finely tessellated real model. The regions, their
// outlines and their tree are found once per component (make_snap_component);
// a snap reads them.
#include <benchmark/benchmark.h>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <random>

#include <glm/geometric.hpp>

#include "../tools/snap_meshes.hpp"
#include "test_support.hpp"
#include "tools/cut_by_plane.hpp"
#include "tools/edge_topology.hpp"
#include "tools/mesh_io.hpp"
#include "tools/ray_cast.hpp"
#include "tools/snap_faces.hpp"

namespace {

using tools::PolygonMesh;
using tools::Transform;
using tools::Vec3;

constexpr int kGrid = 129;  // 6 * 129^2 = 99,846 faces

const PolygonMesh& big_box() {
  static const PolygonMesh mesh = snaptest::grid_box(Vec3(4, 3, 2), kGrid);
  return mesh;
}

const PolygonMesh& big_cube() {
  static const PolygonMesh mesh = snaptest::grid_box(Vec3(1.5), kGrid);
  return mesh;
}

// Random rays through the box's bounding region, fixed seed.
std::vector<std::pair<Vec3, Vec3>> random_rays(std::size_t count) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::vector<std::pair<Vec3, Vec3>> rays;
  for (std::size_t i = 0; i < count; ++i) {
    const Vec3 o(u(rng), u(rng), u(rng)), target(u(rng) * 0.5, u(rng) * 0.4, u(rng) * 0.3);
    rays.emplace_back(o, target - o);
  }
  return rays;
}

void BM_BvhBuild(benchmark::State& state) {
  const PolygonMesh& mesh = big_box();
  for (auto _ : state) {
    tools::FaceBvh bvh(mesh);
    benchmark::DoNotOptimize(bvh.node_count());
  }
  state.counters["faces"] = static_cast<double>(mesh.face_count());
}

// Baseline: building the edge adjacency of the same mesh (one hash per corner).
void BM_EdgeTopologyBuild(benchmark::State& state) {
  const PolygonMesh& mesh = big_box();
  for (auto _ : state) {
    auto topo = tools::build_edge_topology(mesh);
    benchmark::DoNotOptimize(topo.edges.data());
  }
}

// Everything a component needs before its first snap (make_snap_component):
// BVH, edge topology, planar regions, their outlines and their region tree
// (once per component, not per snap).
void BM_MakeSnapComponent(benchmark::State& state) {
  const PolygonMesh& mesh = big_box();
  for (auto _ : state) {
    auto c = tools::make_snap_component(mesh);
    benchmark::DoNotOptimize(c.region_of_face.data());
  }
}

void BM_RayCastBvh(benchmark::State& state) {
  const PolygonMesh& mesh = big_box();
  const tools::FaceBvh bvh(mesh);
  const auto rays = random_rays(1024);
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    const auto& [o, d] = rays[i++ % rays.size()];
    const auto hit = bvh.cast(o, d);
    hits += hit.has_value();
    benchmark::DoNotOptimize(hit);
  }
  state.counters["hit_rate"] = static_cast<double>(hits) / static_cast<double>(state.iterations());
}

// Baseline: the same rays against every face (Moller-Trumbore on the fans), no BVH.
void BM_RayCastBruteForce(benchmark::State& state) {
  const PolygonMesh& mesh = big_box();
  const auto rays = random_rays(64);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [o, d] = rays[i++ % rays.size()];
    double best = 1e300;
    for (PolygonMesh::Index f = 0; f < mesh.face_count(); ++f) {
      const auto verts = mesh.face(f);
      const Vec3 p0 = mesh.position(verts[0]);
      for (std::size_t k = 1; k + 1 < verts.size(); ++k) {
        const Vec3 e1 = mesh.position(verts[k]) - p0, e2 = mesh.position(verts[k + 1]) - p0;
        const Vec3 p = glm::cross(d, e2);
        const double det = glm::dot(e1, p);
        if (det == 0.0) continue;
        const Vec3 t0 = o - p0;
        const double uu = glm::dot(t0, p) / det;
        if (uu < 0.0 || uu > 1.0) continue;
        const Vec3 q = glm::cross(t0, e1);
        const double vv = glm::dot(d, q) / det;
        if (vv < 0.0 || uu + vv > 1.0) continue;
        const double t = glm::dot(e2, q) / det;
        if (t >= 0.0 && t < best) best = t;
      }
    }
    benchmark::DoNotOptimize(best);
  }
}

struct BigPair {
  tools::SnapComponent master, slave;
  BigPair() {
    master = tools::make_snap_component(big_box());
    Transform t = Transform::from_rotation(glm::angleAxis(0.4, glm::normalize(Vec3(0.2, 0.1, 1.0))));
    t.translation = Vec3(0.1, -0.05, 2.5);
    slave = tools::make_snap_component(big_cube(), t);
  }
};

const BigPair& big_pair() {
  static const BigPair pair;
  return pair;
}

// Baseline for the snap: the two centroid-line ray casts alone.
void BM_CentroidLineRayCasts(benchmark::State& state) {
  const BigPair& p = big_pair();
  const Vec3 cm = p.master.transform.apply_point(p.master.local_centroid);
  const Vec3 cs = p.slave.transform.apply_point(p.slave.local_centroid);
  for (auto _ : state) {
    const Vec3 a = p.master.transform.apply_inverse_point(cs);
    auto hm = p.master.bvh.cast_all(p.master.local_centroid, a - p.master.local_centroid);
    const Vec3 b = p.slave.transform.apply_inverse_point(cm);
    auto hs = p.slave.bvh.cast_all(p.slave.local_centroid, b - p.slave.local_centroid);
    benchmark::DoNotOptimize(hm.data());
    benchmark::DoNotOptimize(hs.data());
  }
}

void BM_FindAttachableFaces(benchmark::State& state) {
  const BigPair& p = big_pair();
  std::size_t faces = 0;
  for (auto _ : state) {
    const auto f = tools::find_attachable_faces(p.master, p.slave);
    faces = p.master.regions[f.master.region].faces.size() + p.slave.regions[f.slave.region].faces.size();
    benchmark::DoNotOptimize(f.master.area);
  }
  state.counters["region_faces"] = static_cast<double>(faces);
}

void BM_SnapFaces(benchmark::State& state) {
  const BigPair& p = big_pair();
  tools::SnapOptions options;
  options.compute_fit = state.range(0) != 0;
  double find_us = 0, align_us = 0, fit_us = 0;
  for (auto _ : state) {
    const auto r = tools::snap_faces(p.master, p.slave, options);
    find_us += r.timings.find_faces_us;
    align_us += r.timings.align_us;
    fit_us += r.timings.fit_us;
    benchmark::DoNotOptimize(r.slave_transform.translation);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["find_us"] = find_us / n;
  state.counters["align_us"] = align_us / n;
  state.counters["fit_us"] = fit_us / n;
}

void BM_SnapWhileDragging(benchmark::State& state) {
  const BigPair& p = big_pair();
  // A drag path of poses near the master's top face, each a mouse move.
  std::vector<Transform> path;
  for (int i = 0; i < 64; ++i) {
    Transform t = p.slave.transform;
    t.translation = Vec3(0.1 + 0.004 * i, -0.05, 1.0 + 0.75 + 0.05 + 0.002 * i);
    path.push_back(t);
  }
  std::size_t i = 0, snapped = 0;
  for (auto _ : state) {
    const auto d = tools::snap_while_dragging(p.master, p.slave, path[i++ % path.size()]);
    snapped += d.has_value();
    benchmark::DoNotOptimize(d);
  }
  state.counters["snapped"] = static_cast<double>(snapped) / static_cast<double>(state.iterations());
}

// A real model (House1: 14k polygons, many small planar regions) dropped onto the big box.
void BM_SnapRealModelOntoBigBox(benchmark::State& state) {
  if (testsupport::models_dir().empty()) {
    state.SkipWithError("shared models folder not found");
    return;
  }
  static const auto model = tools::import_mesh(testsupport::model_path("quaternius-house1/House1.fbx"));
  const BigPair& p = big_pair();
  const double diag = model.mesh.bounding_box().diagonal();
  Transform t = Transform::from_uniform_scale(2.0 / diag);
  t.translation = Vec3(0.0, 0.0, 3.0);
  static const auto slave = tools::make_snap_component(model.mesh, t);
  double find_us = 0, align_us = 0, fit_us = 0;
  for (auto _ : state) {
    const auto r = tools::snap_faces(p.master, slave);
    find_us += r.timings.find_faces_us;
    align_us += r.timings.align_us;
    fit_us += r.timings.fit_us;
    benchmark::DoNotOptimize(r.slave_transform.translation);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["faces"] = static_cast<double>(model.mesh.face_count());
  state.counters["find_us"] = find_us / n;
  state.counters["align_us"] = align_us / n;
  state.counters["fit_us"] = fit_us / n;
}

// Pieces cut from real models at a third and two thirds of their height,
// the top put back where it was cut from: the town hall (its central section
// is the hall's roofs and its tower; 831 planar regions in the two) and the
// castle village (hundreds of houses: 37k regions, thousands of caps in the
// one plane). Finding the faces there (find_attachable_faces: the search
// for faces held against each other) beside the centroid line alone (the
// paper's rule: find_attachable_face from each side, a ray cast each).
struct RealPieces {
  PolygonMesh central, top;
  tools::SnapComponent central_component, top_component;
};

const RealPieces* real_pieces(const std::string& model) {
  static std::map<std::string, std::unique_ptr<RealPieces>> cache;
  if (testsupport::models_dir().empty()) return nullptr;
  auto& entry = cache[model];
  if (!entry) {
    const PolygonMesh mesh = tools::import_mesh(testsupport::model_path(model)).mesh;
    const tools::Aabb box = mesh.bounding_box();
    auto at = [&](double share) {
      return tools::CutPlane{box.min + share * (box.max - box.min), Vec3(0, 1, 0), std::nullopt};
    };
    const tools::CutResult upper = tools::cut_by_plane(mesh, at(2.0 / 3.0));
    entry = std::make_unique<RealPieces>();
    entry->central = tools::cut_by_plane(upper.back, at(1.0 / 3.0)).front;
    entry->top = upper.front;
    entry->central_component = tools::make_snap_component(entry->central);
    entry->top_component = tools::make_snap_component(entry->top);
  }
  return entry.get();
}

void BM_FindFacesOfRealPieces(benchmark::State& state, const std::string& model, bool contact) {
  const RealPieces* p = real_pieces(model);
  if (!p) {
    state.SkipWithError("shared models folder not found");
    return;
  }
  const tools::SnapComponent& central = p->central_component;
  const tools::SnapComponent& top = p->top_component;
  const Vec3 central_centroid = central.transform.apply_point(central.local_centroid);
  const Vec3 top_centroid = top.transform.apply_point(top.local_centroid);
  for (auto _ : state) {
    if (contact) {
      benchmark::DoNotOptimize(tools::find_attachable_faces(central, top).master.area);
    } else {
      benchmark::DoNotOptimize(tools::find_attachable_face(central, central.transform, top_centroid).area);
      benchmark::DoNotOptimize(tools::find_attachable_face(top, top.transform, central_centroid).area);
    }
  }
  state.counters["regions"] = static_cast<double>(central.regions.size() + top.regions.size());
}

}  // namespace

BENCHMARK(BM_BvhBuild)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_EdgeTopologyBuild)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_MakeSnapComponent)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_RayCastBvh)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_RayCastBruteForce)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_CentroidLineRayCasts)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_FindAttachableFaces)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SnapFaces)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SnapWhileDragging)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SnapRealModelOntoBigBox)->Unit(benchmark::kMicrosecond)->Repetitions(5)->ReportAggregatesOnly(true);
// Both real-model cases, each with its baseline.
const bool kRealPiecesRegistered = [] {
  for (const auto& [name, model] : {std::pair{"town_hall", "rauma-town-hall/rauma_town_hall.glb"},
                                    std::pair{"castle_village", "castle-village/medieval_castle_with_village.glb"}})
    for (const bool contact : {true, false})
      benchmark::RegisterBenchmark(("BM_FindFacesOfRealPieces/" + std::string(name) +
                                    (contact ? "_contact_then_centroid_line" : "_centroid_line_only"))
                                       .c_str(),
                                   BM_FindFacesOfRealPieces, std::string(model), contact)
          ->Unit(benchmark::kMicrosecond)
          ->Repetitions(5)
          ->ReportAggregatesOnly(true);
  return true;
}();
