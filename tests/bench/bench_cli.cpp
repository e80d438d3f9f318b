// Whole-process timings of the archcollage program, as a user sees them:
// `render` of a 100k-triangle model at 1280x720 (Vulkan start-up, import,
// upload, first frame with pipeline compilation, PNG), beside `info` on the
// same file (process start-up and import only) in the same run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

namespace {

// A UV sphere of about 100k triangles as OBJ, written once.
const std::filesystem::path& sphere_obj() {
  static const std::filesystem::path path = [] {
    const auto p = std::filesystem::temp_directory_path() / "archcollage_bench_sphere_100k.obj";
    std::ofstream f(p);
    const int rings = 159, segments = 316;
    for (int i = 1; i < rings; ++i)
      for (int j = 0; j < segments; ++j) {
        const double t = std::numbers::pi * i / rings, a = 2 * std::numbers::pi * j / segments;
        f << "v " << std::sin(t) * std::cos(a) << " " << 1 + std::cos(t) << " " << std::sin(t) * std::sin(a) << "\n";
      }
    f << "v 0 2 0\nv 0 0 0\n";
    const int top = (rings - 1) * segments + 1, bottom = top + 1;
    auto v = [&](int i, int j) { return (i - 1) * segments + (j % segments) + 1; };
    for (int j = 0; j < segments; ++j) {
      f << "f " << top << " " << v(1, j + 1) << " " << v(1, j) << "\n";
      f << "f " << bottom << " " << v(rings - 1, j) << " " << v(rings - 1, j + 1) << "\n";
    }
    for (int i = 1; i + 1 < rings; ++i)
      for (int j = 0; j < segments; ++j) {
        f << "f " << v(i, j) << " " << v(i, j + 1) << " " << v(i + 1, j + 1) << "\n";
        f << "f " << v(i, j) << " " << v(i + 1, j + 1) << " " << v(i + 1, j) << "\n";
      }
    return p;
  }();
  return path;
}

void run_command(benchmark::State& state, const std::string& args) {
  const std::string cmd = std::string(ARCHCOLLAGE_EXE) + " " + args + " >/dev/null 2>&1";
  for (auto _ : state)
    if (std::system(cmd.c_str()) != 0) state.SkipWithError(("failed: " + cmd).c_str());
}

void BM_ProcessInfo100k(benchmark::State& state) { run_command(state, "info " + sphere_obj().string()); }

void BM_ProcessRender100k(benchmark::State& state) {
  const auto png = std::filesystem::temp_directory_path() / "archcollage_bench_render.png";
  run_command(state, "render " + sphere_obj().string() + " --out " + png.string() + " --size 1280x720");
}

}  // namespace

BENCHMARK(BM_ProcessInfo100k)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK(BM_ProcessRender100k)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
