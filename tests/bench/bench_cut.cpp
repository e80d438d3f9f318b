// The plane cut with caps against two baselines in the same run:
// - the floor: one pass classifying every vertex and triangle against the
//   plane, nothing else (no cut can do less); and a plain copy of the mesh,
//   the output memory a cut must write;
// - CGAL::Polygon_mesh_processing::clip on a Surface_mesh copy of the same
//   triangles (only the clip is timed; it keeps one side, we make both).
// Inputs: finely subdivided spheres and tori (about 100k and 1M triangles) and
// every shared real model, each cut horizontally through its bounding-box centre.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <iomanip>
#include <memory>
#include <set>
#include <string>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/clip.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <glm/geometric.hpp>

#include "mesh_corpus.hpp"
#include "test_support.hpp"
#include "tools/cut_by_plane.hpp"
#include "tools/mesh_io.hpp"

namespace {

using tools::PolygonMesh;
using tools::Vec3;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

tools::CutPlane through_centre(const PolygonMesh& m, const Vec3& normal) {
  // A little off centre, so the plane meets no vertex row of the generated meshes exactly.
  const tools::Aabb box = m.bounding_box();
  return {box.center() + 1e-3 * box.size(), glm::normalize(normal), std::nullopt};
}

// Built on first use, so that a filtered run builds only the meshes it cuts
// (the 1M-triangle ones take seconds).
struct Case {
  std::string name;
  std::function<PolygonMesh()> make;  // triangles, so all three contenders see the same input
  Vec3 normal;
  std::optional<PolygonMesh> built;
  tools::CutPlane cut_plane;

  const PolygonMesh& mesh() {
    if (!built) {
      built = make();
      cut_plane = through_centre(*built, normal);
    }
    return *built;
  }
  const tools::CutPlane& plane() {
    mesh();
    return cut_plane;
  }
};

// Builds the case's mesh, or marks the benchmark failed with the reason.
bool ready(benchmark::State& state, Case* c) {
  try {
    c->mesh();
    return true;
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return false;
  }
}

void bm_floor(benchmark::State& state, Case* c) {
  if (!ready(state, c)) return;
  const PolygonMesh& m = c->mesh();
  const Vec3 n = c->plane().normal, o = c->plane().point;
  const double eps = 1e-10 * m.bounding_box().diagonal();
  std::vector<std::int8_t> sign(m.vertex_count());
  for (auto _ : state) {
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      const double d = glm::dot(m.position(static_cast<PolygonMesh::Index>(v)) - o, n);
      sign[v] = static_cast<std::int8_t>((d > eps) - (d < -eps));
    }
    std::size_t straddling = 0;
    for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) {
      int lo = 1, hi = -1;
      for (auto v : m.face(f)) lo = std::min<int>(lo, sign[v]), hi = std::max<int>(hi, sign[v]);
      straddling += lo < 0 && hi > 0;
    }
    benchmark::DoNotOptimize(straddling);
  }
  state.counters["triangles"] = static_cast<double>(m.face_count());
}

// Copying the input: the memory any cut returning both parts must at least
// write. Where fresh pages are expensive (virtual machines) this, not the
// floor above, bounds the cut from below.
void bm_copy(benchmark::State& state, Case* c) {
  if (!ready(state, c)) return;
  for (auto _ : state) {
    PolygonMesh copy = c->mesh();
    benchmark::DoNotOptimize(copy.face_count());
  }
}

void bm_cut(benchmark::State& state, Case* c, bool report_boundaries) {
  if (!ready(state, c)) return;
  tools::CutOptions options;
  options.count_boundary_edges = report_boundaries;
  tools::CutReport last;
  for (auto _ : state) {
    tools::CutResult r = tools::cut_by_plane(c->mesh(), c->plane(), options);
    benchmark::DoNotOptimize(r.front.face_count());
    last = std::move(r.report);
  }
  state.counters["triangles"] = static_cast<double>(c->mesh().face_count());
  state.counters["split"] = static_cast<double>(last.split_faces);
  state.counters["loops"] = static_cast<double>(last.loops_capped);
  state.counters["open_chains"] = static_cast<double>(last.open_chains.size());
  // Where the time goes (last run): classification, splitting, caps, and
  // writing the two output meshes (bound by fresh-memory page faults on VMs).
  state.counters["classify_ms"] = last.classify_ms;
  state.counters["split_ms"] = last.split_ms;
  state.counters["cap_ms"] = last.cap_ms;
  state.counters["assemble_ms"] = last.assemble_ms;
}

// Surface_mesh refuses faces that would make it non-manifold; clip then
// would work on a different surface, so such inputs count as not accepted.
std::unique_ptr<SurfaceMesh> to_surface_mesh(const PolygonMesh& m, std::string& why_not) {
  auto sm = std::make_unique<SurfaceMesh>();
  std::vector<SurfaceMesh::Vertex_index> vs;
  vs.reserve(m.vertex_count());
  for (const Vec3& p : m.positions()) vs.push_back(sm->add_vertex(Kernel::Point_3(p.x, p.y, p.z)));
  std::size_t rejected = 0;
  for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) {
    const auto t = m.face(f);
    if (sm->add_face(vs[t[0]], vs[t[1]], vs[t[2]]) == SurfaceMesh::null_face()) ++rejected;
  }
  if (rejected) {
    why_not = "Surface_mesh rejects " + std::to_string(rejected) + " non-manifold or degenerate triangles";
    return nullptr;
  }
  // clip's precondition; in release builds it is not checked, and broken input may crash it.
  if (PMP::does_self_intersect(*sm)) {
    why_not = "self-intersecting (outside clip's precondition)";
    return nullptr;
  }
  return sm;
}

void bm_cgal_clip(benchmark::State& state, Case* c) {
  if (!ready(state, c)) return;
  std::string why_not;
  const auto original = to_surface_mesh(c->mesh(), why_not);
  if (!original) {
    state.SkipWithError(("CGAL clip not run: " + why_not).c_str());
    return;
  }
  const Vec3 n = c->plane().normal, p = c->plane().point;
  // clip keeps the negative side of the plane; use -n to keep our front.
  const Kernel::Plane_3 plane(Kernel::Point_3(p.x, p.y, p.z), Kernel::Vector_3(-n.x, -n.y, -n.z));
  const bool closed = CGAL::is_closed(*original);
  bool ok = true;
  for (auto _ : state) {
    state.PauseTiming();
    SurfaceMesh copy = *original;
    state.ResumeTiming();
    ok = PMP::clip(copy, plane, CGAL::parameters::clip_volume(closed)) && ok;
    benchmark::DoNotOptimize(copy.number_of_faces());
  }
  state.counters["triangles"] = static_cast<double>(c->mesh().face_count());
  state.counters["closed"] = closed;
  if (!ok) state.SkipWithError("CGAL clip returned false");
}

void add_case(std::vector<std::unique_ptr<Case>>& cases, std::string name, std::function<PolygonMesh()> make,
              const Vec3& normal) {
  auto c = std::make_unique<Case>();
  c->name = std::move(name);
  c->make = std::move(make);
  c->normal = normal;
  cases.push_back(std::move(c));
}

std::vector<std::unique_ptr<Case>> make_cases() {
  std::vector<std::unique_ptr<Case>> cases;
  using testcorpus::triangulated;
  add_case(cases, "sphere_100k", [] { return triangulated(testcorpus::uv_sphere(1.0, 160, 320)); }, {0.2, 1, 0.1});
  add_case(cases, "sphere_1M", [] { return triangulated(testcorpus::uv_sphere(1.0, 500, 1000)); }, {0.2, 1, 0.1});
  add_case(cases, "torus_100k", [] { return triangulated(testcorpus::torus(2.0, 0.6, 320, 160)); }, {1, 0.3, 0.2});
  add_case(cases, "torus_1M", [] { return triangulated(testcorpus::torus(2.0, 0.6, 1000, 500)); }, {1, 0.3, 0.2});
  const std::vector<std::filesystem::path> files = testsupport::model_files();
  // An unreadable model is the importer's tests' business: its benchmarks
  // fail with the importer's message, the rest run.
  for (const auto& f : files)
    add_case(cases, f.filename().string(), [f] { return triangulated(tools::import_mesh(f).mesh); }, {0, 1, 0});
  return cases;
}

// With ARCHCOLLAGE_BENCH_EXPORT=DIR the inputs are also written there (OBJ and
// the plane as JSON), so that scripts/bench-cut-peers.sh can time Blender's
// bisect + fill on exactly the same meshes and planes.
void export_cases(const std::vector<std::unique_ptr<Case>>& cases) {
  const char* dir = std::getenv("ARCHCOLLAGE_BENCH_EXPORT");
  if (!dir || !*dir) return;
  std::filesystem::create_directories(dir);
  for (const auto& c : cases) {
    const std::filesystem::path base = std::filesystem::path(dir) / c->name;
    try {
      tools::export_mesh(c->mesh(), base.string() + ".obj");
    } catch (const std::exception& e) {
      std::cerr << "not exported: " << c->name << ": " << e.what() << "\n";
      continue;
    }
    std::ofstream(base.string() + ".plane.json") << std::setprecision(17)
        << "{\"point\": [" << c->plane().point.x << ", " << c->plane().point.y << ", " << c->plane().point.z
        << "], \"normal\": [" << c->plane().normal.x << ", " << c->plane().normal.y << ", " << c->plane().normal.z << "]}\n";
  }
}

const bool registered = [] {
  static const auto cases = make_cases();
  export_cases(cases);
  for (const auto& c : cases) {
    Case* p = c.get();
    benchmark::RegisterBenchmark(("Cut/floor/" + c->name).c_str(), bm_floor, p)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Cut/copy/" + c->name).c_str(), bm_copy, p)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Cut/caps/" + c->name).c_str(), bm_cut, p, false)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Cut/caps+report/" + c->name).c_str(), bm_cut, p, true)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("Cut/cgal_clip/" + c->name).c_str(), bm_cgal_clip, p)->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
