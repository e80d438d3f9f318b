// Bezier deformation: re-evaluating and re-meshing a 64 x 64 patch after a
// control-point move (target: under 1 ms median), next to the baseline of
// just evaluating the 65 x 65 patch points.
#include <benchmark/benchmark.h>

#include <vector>

#include "../tools/metadata_test_meshes.hpp"
#include "tools/bezier_patch.hpp"

namespace {

using tools::PolygonMesh;
using tools::Vec3;

// The top of a 4 x 4 x 2 box of quads (16 faces in its region, 16 neighbours split).
struct Scene {
  PolygonMesh box = testmeshes::split_box(4, 4, 2);
  PolygonMesh::Index top = 0;
  Scene() {
    for (PolygonMesh::Index f = 0; f < box.face_count(); ++f)
      if (box.face_normal(f).z > 0.99) top = f;
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

tools::BezierDeformation deformation(int resolution) {
  tools::BezierDeformation d = tools::make_bezier_deformation(scene().box, scene().top, resolution, resolution);
  tools::offset_control_points(d, tools::kCentralControlPoints, Vec3(0, 0, 0.5));
  return d;
}

// Baseline: the patch points alone, no mesh.
void BM_EvaluatePatchPoints(benchmark::State& state) {
  const int n = int(state.range(0));
  const tools::DeformResult r = tools::apply_bezier_deformation(scene().box, deformation(n));
  tools::BezierPatch patch = r.patch;
  std::vector<Vec3> points(std::size_t(n + 1) * (n + 1));
  double t = 0.0;
  for (auto _ : state) {
    patch.control[1][1].z = 0.5 + 0.01 * (t += 1.0);  // a move
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) points[std::size_t(j) * (n + 1) + i] = patch.evaluate(double(i) / n, double(j) / n);
    benchmark::DoNotOptimize(points.data());
  }
  state.counters["points"] = double(points.size());
}

// After a control-point move: re-evaluate and re-mesh, with the region,
// corners and undeformed grid prepared once.
void BM_RemeshAfterMove(benchmark::State& state) {
  const int n = int(state.range(0));
  tools::BezierDeformation d = deformation(n);
  const tools::PreparedBezierDeformation prepared(scene().box, d);
  std::size_t faces = 0;
  double t = 0.0;
  for (auto _ : state) {
    d.offsets[1][1].z = 0.5 + 0.01 * (t += 1.0);
    const tools::DeformResult r = prepared.apply(d.offsets);
    faces = r.mesh.face_count();
    benchmark::DoNotOptimize(r.mesh.positions().data());
  }
  state.counters["faces"] = double(faces);
}

// Everything from the undeformed mesh (what a change of resolution costs).
void BM_ApplyFromBase(benchmark::State& state) {
  const int n = int(state.range(0));
  tools::BezierDeformation d = deformation(n);
  double t = 0.0;
  for (auto _ : state) {
    d.offsets[1][1].z = 0.5 + 0.01 * (t += 1.0);
    const tools::DeformResult r = tools::apply_bezier_deformation(scene().box, d);
    benchmark::DoNotOptimize(r.mesh.positions().data());
  }
}

}  // namespace

BENCHMARK(BM_EvaluatePatchPoints)->Arg(10)->Arg(64)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RemeshAfterMove)->Arg(10)->Arg(64)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ApplyFromBase)->Arg(10)->Arg(64)->Unit(benchmark::kMicrosecond);
