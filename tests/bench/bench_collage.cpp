// Collage speed (issue 16): pre-processing a 10k-face element, k-NN queries,
// assembly from a 40-element library and re-assembly after one parameter
// change, each beside a baseline measured in the same run that is a floor
// for it: sampling alone, brute-force k-NN, the k-NN search the matching
// makes, and sorting the candidates by score.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "../tools/collage_meshes.hpp"
#include "../tools/snap_meshes.hpp"
#include "tools/collage.hpp"
#include "tools/surface_sampling.hpp"

namespace {

using namespace collagetest;

// 6 * 41^2 = 10,086 quads.
const PolygonMesh& element_10k() {
  static const PolygonMesh mesh = snaptest::grid_box(Vec3(4, 3, 2), 41);
  return mesh;
}

// 40 elements: the building shapes of the tests in several proportions.
std::vector<PolygonMesh> library_40() {
  std::vector<PolygonMesh> out;
  for (int v = 0; v < 5; ++v) {
    const double a = 1.0 + 0.15 * v;
    out.push_back(l_block(6 * a, 5, 3));
    out.push_back(gabled_house(4, 2.5 * a, 4 * a, 5));
    out.push_back(polygon_tower(6 + v, 1.2, 7 * a));
    out.push_back(box(3 * a, 3, 3 / a));
    out.push_back(wedge(3, 2 * a, 3));
    out.push_back(stairs(3 + v, 1, 0.7, 2 * a));
    out.push_back(plus_block(5 * a, 1.5));
    out.push_back(t_block(5, 2.5 * a));
  }
  return out;
}

PolygonMesh target_mesh() {
  const auto lib = library_40();
  PolygonMesh t;
  const double xs[3] = {0.0, 9.0, 16.0};
  for (int i = 0; i < 3; ++i) {
    Transform tr;
    tr.rotation = glm::angleAxis(0.7 * (i + 1), Vec3(0, 1, 0));
    tr.scale = Vec3(0.9 + 0.1 * i);
    const tools::Aabb b = transformed(lib[std::size_t(i)], tr).bounding_box();
    tr.translation = Vec3(xs[i] - b.center().x, -b.min.y, -b.center().z);
    t.append(transformed(lib[std::size_t(i)], tr));
  }
  return t;
}

struct Setup {
  tools::CollageLibrary library;
  tools::CollageTarget target;
  tools::CollageMatches matches;
  std::vector<tools::Descriptor> queries;
};

const Setup& setup() {
  static const std::unique_ptr<Setup> s = [] {
    auto s = std::make_unique<Setup>();
    std::vector<tools::CollageElement> pre;
    for (const PolygonMesh& m : library_40()) pre.push_back(tools::preprocess_element(m));
    s->library = tools::build_library(std::move(pre));
    s->target = tools::prepare_target(target_mesh());
    s->matches = tools::match_target(s->target, s->library);
    for (const auto& p : s->target.patches.upright)
      for (const auto& f : tools::frame_variants(p.frame, tools::FrameMode::upright)) {
        tools::Descriptor d = tools::variant_moments(p.moments, p.frame, f);
        tools::apply_weighting(d, tools::DescriptorWeighting::per_order);
        s->queries.push_back(d);
      }
    return s;
  }();
  return *s;
}

std::vector<tools::Descriptor> library_descriptors() {
  std::vector<tools::Descriptor> data;
  for (const auto& e : setup().library.elements)
    for (const auto& p : e.patches.upright) {
      tools::Descriptor d = p.moments;
      tools::apply_weighting(d, tools::DescriptorWeighting::per_order);
      data.push_back(d);
    }
  return data;
}

void BM_CollageSampleOnly10k(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(tools::sample_surface(element_10k(), 6000, 1).samples.data());
  state.counters["faces"] = double(element_10k().face_count());
}
BENCHMARK(BM_CollageSampleOnly10k)->Unit(benchmark::kMillisecond);

void BM_CollagePreprocess10k(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(tools::preprocess_element(element_10k()).patches.upright.data());
  state.counters["faces"] = double(element_10k().face_count());
}
BENCHMARK(BM_CollagePreprocess10k)->Unit(benchmark::kMillisecond);

// One query batch: every target patch (and frame variant) of the setup, k = 6.
void knn(benchmark::State& state, tools::IndexKind kind, double eps = 0.0) {
  const auto data = library_descriptors();
  tools::IndexOptions o;
  o.kind = kind;
  o.kd_eps = eps;
  const tools::DescriptorIndex index(data, o);
  const auto& queries = setup().queries;
  std::vector<tools::Neighbour> out, truth;
  tools::brute_force_knn(data, queries, 6, truth);
  for (auto _ : state) {
    index.search(queries, 6, out);
    benchmark::DoNotOptimize(out.data());
  }
  std::size_t hits = 0;
  for (std::size_t q = 0; q < queries.size(); ++q)
    for (std::size_t i = 0; i < 6; ++i)
      for (std::size_t j = 0; j < 6; ++j) hits += out[q * 6 + i].id == truth[q * 6 + j].id ? 1 : 0;
  state.counters["recall"] = double(hits) / double(queries.size() * 6);
  state.counters["queries"] = double(queries.size());
  state.counters["descriptors"] = double(data.size());
  state.counters["us_per_query"] = benchmark::Counter(double(queries.size()), benchmark::Counter::kIsIterationInvariantRate |
                                                                                  benchmark::Counter::kInvert);
}
void BM_CollageKnnBruteForce(benchmark::State& s) { knn(s, tools::IndexKind::brute_force); }
void BM_CollageKnnKdTree(benchmark::State& s) { knn(s, tools::IndexKind::kd_tree); }
void BM_CollageKnnKdTreeEps1(benchmark::State& s) { knn(s, tools::IndexKind::kd_tree, 1.0); }
void BM_CollageKnnKdTreeEps3(benchmark::State& s) { knn(s, tools::IndexKind::kd_tree, 3.0); }
void BM_CollageKnnFaissFlat(benchmark::State& s) { knn(s, tools::IndexKind::faiss_flat); }
void BM_CollageKnnFaissHnsw(benchmark::State& s) { knn(s, tools::IndexKind::faiss_hnsw); }
BENCHMARK(BM_CollageKnnBruteForce)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CollageKnnKdTree)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CollageKnnKdTreeEps1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CollageKnnKdTreeEps3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CollageKnnFaissFlat)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CollageKnnFaissHnsw)->Unit(benchmark::kMillisecond);

void BM_CollageIndexBuild(benchmark::State& state) {
  const auto data = library_descriptors();
  tools::IndexOptions o;
  o.kind = tools::IndexKind(state.range(0));
  for (auto _ : state) {
    tools::DescriptorIndex index(data, o);
    benchmark::DoNotOptimize(index.size());
  }
}
BENCHMARK(BM_CollageIndexBuild)->Arg(int(tools::IndexKind::kd_tree))->Arg(int(tools::IndexKind::faiss_hnsw))->Unit(benchmark::kMillisecond);

// Full assembly once the library is pre-processed: target, matching, greedy.
void BM_CollageAssembleFull40(benchmark::State& state) {
  const Setup& s = setup();
  const PolygonMesh t = target_mesh();
  for (auto _ : state) {
    const tools::CollageTarget target = tools::prepare_target(t);
    const tools::CollageMatches m = tools::match_target(target, s.library);
    benchmark::DoNotOptimize(tools::assemble_collage(m).placed.data());
  }
  state.counters["elements"] = double(s.library.elements.size());
  state.counters["candidates"] = double(s.matches.candidates.size());
}
BENCHMARK(BM_CollageAssembleFull40)->Unit(benchmark::kMillisecond);

void BM_CollageTargetOnly(benchmark::State& state) {
  const PolygonMesh t = target_mesh();
  for (auto _ : state) benchmark::DoNotOptimize(tools::prepare_target(t).signed_distance.data());
}
BENCHMARK(BM_CollageTargetOnly)->Unit(benchmark::kMillisecond);

void BM_CollageMatchOnly(benchmark::State& state) {
  const Setup& s = setup();
  for (auto _ : state) benchmark::DoNotOptimize(tools::match_target(s.target, s.library).candidates.data());
}
BENCHMARK(BM_CollageMatchOnly)->Unit(benchmark::kMillisecond);

// Re-assembly after alpha changed: the greedy over the kept matches ...
void BM_CollageReassembleAlpha(benchmark::State& state) {
  const Setup& s = setup();
  tools::AssemblyParams p;
  int flip = 0;
  for (auto _ : state) {
    p.alpha = (flip ^= 1) ? 60.0 : 100.0;
    benchmark::DoNotOptimize(tools::assemble_collage(s.matches, p).placed.data());
  }
  state.counters["candidates"] = double(s.matches.candidates.size());
}
BENCHMARK(BM_CollageReassembleAlpha)->Unit(benchmark::kMicrosecond);

// ... beside its floor: Q of every candidate at the new alpha (the greedy
// must read each once; it then sorts only those passing the static constraints).
void BM_CollageScoreCandidatesOnly(benchmark::State& state) {
  const Setup& s = setup();
  std::vector<double> q(s.matches.candidates.size());
  int flip = 0;
  for (auto _ : state) {
    const double alpha = (flip ^= 1) ? 60.0 : 100.0;
    for (std::uint32_t c = 0; c < q.size(); ++c) q[c] = s.matches.candidates[c].score(alpha);
    benchmark::DoNotOptimize(q.data());
  }
}
BENCHMARK(BM_CollageScoreCandidatesOnly)->Unit(benchmark::kMicrosecond);

}  // namespace
