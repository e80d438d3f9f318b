// Normal metadata (normal table + planar regions) against the cost of just
// computing the Newell normals, on generated 30k-face meshes and real models.
// Target: metadata for a 30k-face model under 5 ms.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>

#include "../tools/metadata_test_meshes.hpp"
#include "test_support.hpp"
#include "tools/edge_topology.hpp"
#include "tools/mesh_io.hpp"
#include "tools/normal_table.hpp"
#include "tools/planar_regions.hpp"

namespace {

using tools::PolygonMesh;
using tools::Vec3;

// 6 * 70 * 70 = 29,400 quads in six large planar regions.
const PolygonMesh& split_box_30k() {
  static const PolygonMesh m = testmeshes::split_box(70, 70, 70);
  return m;
}

// A "town": 1,225 randomly rotated boxes, each side split 2x2 (24 quads per
// box, 29,400 faces): many distinct normals and many small regions.
const PolygonMesh& town_30k() {
  static const PolygonMesh m = [] {
    PolygonMesh town;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> angle(0.0, 2.0 * std::numbers::pi);
    const PolygonMesh block = testmeshes::split_box(2, 2, 2, 0.5);
    for (int i = 0; i < 35; ++i)
      for (int j = 0; j < 35; ++j) {
        PolygonMesh b = block;
        const double a = angle(rng);
        for (auto& p : b.positions())
          p = Vec3(std::cos(a) * p.x - std::sin(a) * p.y + 3.0 * i, std::sin(a) * p.x + std::cos(a) * p.y + 3.0 * j,
                   p.z);
        town.append(b);
      }
    return town;
  }();
  return m;
}

// Worst case for the table: a 30k-face UV sphere, every face its own normal.
const PolygonMesh& sphere_30k() {
  static const PolygonMesh m = [] {
    PolygonMesh s;
    const int rings = 122, segments = 246;  // (rings - 2) * segments quads + 2 * segments triangles
    for (int r = 1; r < rings; ++r)
      for (int k = 0; k < segments; ++k) {
        const double t = std::numbers::pi * r / rings, p = 2.0 * std::numbers::pi * k / segments;
        s.add_vertex(Vec3(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)));
      }
    const auto north = s.add_vertex(Vec3(0, 0, 1)), south = s.add_vertex(Vec3(0, 0, -1));
    auto at = [&](int r, int k) { return PolygonMesh::Index((r - 1) * segments + (k % segments)); };
    for (int k = 0; k < segments; ++k) {
      s.add_face({north, at(1, k), at(1, k + 1)});
      s.add_face({south, at(rings - 1, k + 1), at(rings - 1, k)});
      for (int r = 1; r + 1 < rings; ++r) s.add_face({at(r, k), at(r + 1, k), at(r + 1, k + 1), at(r, k + 1)});
    }
    return s;
  }();
  return m;
}

// Real models (empty mesh when the models folder is absent).
const char* const kModels[] = {"quaternius-house1/House1.fbx", "quaternius-building1-large-gltf/Building1_Large.gltf",
                               "castle-village/medieval_castle_with_village.glb"};

const PolygonMesh& model(int which) {
  static std::vector<PolygonMesh> loaded = [] {
    std::vector<PolygonMesh> out;
    for (const char* name : kModels)
      out.push_back(testsupport::models_dir().empty() ? PolygonMesh{}
                                                      : tools::import_mesh(testsupport::model_path(name)).mesh);
    return out;
  }();
  return loaded[which];
}

// 0-2 generated, 3-5 real models.
const PolygonMesh& mesh_for(int which) {
  switch (which) {
    case 0:
      return split_box_30k();
    case 1:
      return town_30k();
    case 2:
      return sphere_30k();
    default:
      return model(which - 3);
  }
}

const char* name_of(int which) {
  static const char* const names[] = {"split_box", "town", "sphere", "House1", "Building1_Large", "castle-village"};
  return names[which];
}

// Baseline: only the Newell normals, which any metadata needs first.
void BM_NewellNormals(benchmark::State& state) {
  PolygonMesh m = mesh_for(int(state.range(0)));
  state.SetLabel(name_of(int(state.range(0))));
  for (auto _ : state) {
    m.invalidate_normals();
    benchmark::DoNotOptimize(m.face_normals().data());
  }
  state.counters["faces"] = double(m.face_count());
}

void BM_NormalTable(benchmark::State& state) {
  PolygonMesh m = mesh_for(int(state.range(0)));
  state.SetLabel(name_of(int(state.range(0))));
  std::size_t distinct = 0;
  for (auto _ : state) {
    m.invalidate_normals();
    const tools::NormalTable table(m);
    distinct = table.distinct_count();
    benchmark::DoNotOptimize(distinct);
  }
  state.counters["faces"] = double(m.face_count());
  state.counters["normals"] = double(distinct);
}

// The metadata the paper precomputes: normals, normal table and planar
// regions with boundary loops (edge topology prebuilt, as the app keeps it).
void BM_NormalMetadata(benchmark::State& state) {
  PolygonMesh m = mesh_for(int(state.range(0)));
  state.SetLabel(name_of(int(state.range(0))));
  const auto topo = tools::build_edge_topology(m);
  std::size_t regions = 0;
  for (auto _ : state) {
    m.invalidate_normals();
    const tools::NormalTable table(m);
    const auto found = tools::find_planar_regions(m, topo);
    regions = found.size();
    benchmark::DoNotOptimize(table.distinct_count());
  }
  state.counters["faces"] = double(m.face_count());
  state.counters["regions"] = double(regions);
}

// For scale: the edge topology the regions need (built once per component).
void BM_EdgeTopology(benchmark::State& state) {
  const PolygonMesh& m = mesh_for(int(state.range(0)));
  state.SetLabel(name_of(int(state.range(0))));
  for (auto _ : state) benchmark::DoNotOptimize(tools::build_edge_topology(m).edges.data());
}

// Planar regions on k coincident copies of a unit cube's faces (one set of
// 8 vertices, 8,192 faces on each edge at k = 4,096) beside the baseline of
// k separate cubes with as many faces: coincident faces must cost about what
// the same number of ordinary faces costs, not k times more.
void BM_PlanarRegionsCoincidentCopies(benchmark::State& state) {
  const int copies = int(state.range(0));
  const PolygonMesh m = testmeshes::coincident_copies(testmeshes::split_box(1, 1, 1), copies);
  const auto topo = tools::build_edge_topology(m);
  std::size_t regions = 0;
  for (auto _ : state) regions = tools::find_planar_regions(m, topo).size();
  state.counters["faces"] = double(m.face_count());
  state.counters["regions"] = double(regions);
}

void BM_PlanarRegionsSeparateCubes(benchmark::State& state) {
  const int copies = int(state.range(0));
  PolygonMesh m;
  const PolygonMesh cube = testmeshes::split_box(1, 1, 1);
  for (int c = 0; c < copies; ++c) {
    PolygonMesh moved = cube;
    for (auto& p : moved.positions()) p += Vec3(2.0 * (c % 64), 2.0 * (c / 64), 0.0);
    m.append(moved);
  }
  const auto topo = tools::build_edge_topology(m);
  std::size_t regions = 0;
  for (auto _ : state) regions = tools::find_planar_regions(m, topo).size();
  state.counters["faces"] = double(m.face_count());
  state.counters["regions"] = double(regions);
}

}  // namespace

BENCHMARK(BM_NewellNormals)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NormalTable)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NormalMetadata)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EdgeTopology)->DenseRange(0, 5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanarRegionsCoincidentCopies)->RangeMultiplier(4)->Range(64, 4096)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanarRegionsSeparateCubes)->RangeMultiplier(4)->Range(64, 4096)->Unit(benchmark::kMillisecond);
