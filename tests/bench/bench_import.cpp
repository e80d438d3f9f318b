// Import speed: every shared model, and a generated 100k-face OBJ beside the
// baselines of reading its bytes and of Assimp alone (with and without its
// own vertex joining). Also triangulation speed against a plain fan.
//
//   archcollage_bench --benchmark_filter='Import|Triangulate'
#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <string>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "test_support.hpp"
#include "tools/isolated_import.hpp"
#include "tools/mesh_io.hpp"
#include "tools/triangulate.hpp"

namespace fs = std::filesystem;

namespace {

const char* const kModels[] = {
    "kenney-city-builder/building-small-a.glb",       "kenney-city-builder/building-small-c.glb",
    "kenney-city-builder/building-garage.glb",        "kenney-castle-kit/towerSquareBase.fbx",
    "kenney-castle-kit/towerSquareMidWindows.fbx",    "kenney-castle-kit/towerSquareRoof.fbx",
    "kenney-castle-kit/wall.fbx",                     "kenney-castle-kit/wallDoor.fbx",
    "quaternius-pantheon/Pantheon.fbx",               "quaternius-japanese-temple/JapaneseTemple.fbx",
    "quaternius-house1/House1.fbx",                   "drummyfish-houses/houses.3ds",
    "drummyfish-houses/houses.dae",                   "drummyfish-house2/house2_baked.obj",
    "rauma-town-hall/rauma_town_hall.glb",            "castle-village/medieval_castle_with_village.glb",
    "sauerbraten-pandora/pandora.obj",                "quaternius-egyptian-temple-stl/EgyptianTemple.stl",
    "quaternius-mayan-temple-ply/MayanTemple.ply",    "quaternius-building1-large-gltf/Building1_Large.gltf",
};

// A 250 x 400 grid of quads with uvs (100,000 faces), written once.
const fs::path& generated_obj() {
  static const fs::path path = [] {
    const fs::path p = testsupport::scratch_dir("bench_import") / "grid-100k.obj";
    std::ofstream out(p);
    const int nx = 250, ny = 400;
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) out << "v " << i * 0.5 << " " << j * 0.5 << " " << std::sin(i * 0.1) << "\n";
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) out << "vt " << double(i) / nx << " " << double(j) / ny << "\n";
    auto v = [&](int i, int j) { return j * (nx + 1) + i + 1; };
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        out << "f";
        for (int k : {v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)}) out << " " << k << "/" << k;
        out << "\n";
      }
    return p;
  }();
  return path;
}

void BM_ReadBytes_Obj100k(benchmark::State& state) {
  const fs::path& path = generated_obj();
  for (auto _ : state) {
    std::ifstream in(path, std::ios::binary);
    std::string bytes(fs::file_size(path), '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    benchmark::DoNotOptimize(bytes.data());
  }
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(fs::file_size(path)));
}
BENCHMARK(BM_ReadBytes_Obj100k)->Unit(benchmark::kMillisecond);

// Assimp alone, with what import_mesh asks of it (validation only).
void BM_AssimpRead_Obj100k(benchmark::State& state) {
  const fs::path& path = generated_obj();
  for (auto _ : state) {
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path.string(), aiProcess_ValidateDataStructure);
    if (!scene) state.SkipWithError(importer.GetErrorString());
    benchmark::DoNotOptimize(scene);
  }
}
BENCHMARK(BM_AssimpRead_Obj100k)->Unit(benchmark::kMillisecond);

// The alternative to our hash-map welding: Assimp's own vertex joining.
void BM_AssimpReadJoinVertices_Obj100k(benchmark::State& state) {
  const fs::path& path = generated_obj();
  for (auto _ : state) {
    Assimp::Importer importer;
    const aiScene* scene =
        importer.ReadFile(path.string(), aiProcess_ValidateDataStructure | aiProcess_JoinIdenticalVertices);
    if (!scene) state.SkipWithError(importer.GetErrorString());
    benchmark::DoNotOptimize(scene);
  }
}
BENCHMARK(BM_AssimpReadJoinVertices_Obj100k)->Unit(benchmark::kMillisecond);

void BM_Import_Obj100k(benchmark::State& state) {
  const fs::path& path = generated_obj();
  std::size_t faces = 0;
  for (auto _ : state) {
    const tools::ImportedModel model = tools::import_mesh(path);
    faces = model.mesh.face_count();
    benchmark::DoNotOptimize(model.mesh.positions().data());
  }
  state.counters["faces"] = static_cast<double>(faces);
}
BENCHMARK(BM_Import_Obj100k)->Unit(benchmark::kMillisecond);

void BM_ImportModel(benchmark::State& state, const fs::path& path) {
  std::size_t faces = 0;
  for (auto _ : state) {
    const tools::ImportedModel model = tools::import_mesh(path);
    faces = model.mesh.face_count();
    benchmark::DoNotOptimize(model.mesh.positions().data());
  }
  state.counters["faces"] = static_cast<double>(faces);
}

// The same import in a worker process (what the program does with every
// model): the in-process import above is its floor, the difference what the
// isolation costs (the fork, the pipe, encoding and decoding the result).
void BM_ImportModelIsolated(benchmark::State& state, const fs::path& path) {
  std::size_t faces = 0;
  for (auto _ : state) {
    const tools::ImportedModel model = tools::import_mesh_isolated(path);
    faces = model.mesh.face_count();
    benchmark::DoNotOptimize(model.mesh.positions().data());
  }
  state.counters["faces"] = static_cast<double>(faces);
}
BENCHMARK_CAPTURE(BM_ImportModelIsolated, Obj100k, generated_obj())->Unit(benchmark::kMillisecond);

// One benchmark per shared model, when the folder is there, in process and isolated.
const bool models_registered = [] {
  if (testsupport::models_dir().empty()) return false;
  for (const char* rel : kModels) {
    const fs::path path = testsupport::model_path(rel);
    if (!fs::exists(path)) continue;
    benchmark::RegisterBenchmark(("BM_ImportModel/" + std::string(rel)).c_str(), BM_ImportModel, path)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(("BM_ImportModelIsolated/" + std::string(rel)).c_str(), BM_ImportModelIsolated, path)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

// --- triangulation ------------------------------------------------------------

// ~1M triangles: a grid of quads with every 16th cell pair merged into a
// non-convex hexagon (an L), the mix a building model has.
const tools::PolygonMesh& render_mesh() {
  static const tools::PolygonMesh mesh = [] {
    tools::PolygonMesh m;
    const int nx = 700, ny = 700;
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) m.add_vertex(tools::Vec3(i, j, 0.01 * ((i * 7 + j * 3) % 5)));
    auto v = [&](int i, int j) { return static_cast<tools::PolygonMesh::Index>(j * (nx + 1) + i); };
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (i % 16 == 0 && i + 1 < nx && j + 1 < ny && j % 2 == 0) {
          // L-hexagon over cells (i,j), (i+1,j), (i,j+1); the cell (i+1,j+1) stays a quad.
          m.add_face({v(i, j), v(i + 2, j), v(i + 2, j + 1), v(i + 1, j + 1), v(i + 1, j + 2), v(i, j + 2)});
          continue;
        }
        if (i % 16 == 1 && j % 2 == 0 && j + 1 < ny && i + 1 < nx) continue;       // covered by the L
        if (i % 16 == 0 && j % 2 == 1 && j > 0 && i + 1 < nx) continue;            // covered by the L
        m.add_face({v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)});
      }
    return m;
  }();
  return mesh;
}

void BM_Triangulate_1M(benchmark::State& state) {
  const tools::PolygonMesh& mesh = render_mesh();
  for (auto _ : state) {
    tools::Triangulation t = tools::triangulate(mesh);
    benchmark::DoNotOptimize(t.triangles.data());
  }
  state.counters["triangles"] = static_cast<double>(mesh.triangle_count());
}
BENCHMARK(BM_Triangulate_1M)->Unit(benchmark::kMillisecond);

// Baseline: a plain fan of every face, no geometry looked at (wrong for the
// L-hexagons, but the least work any triangulation can do).
void BM_FanOnly_1M(benchmark::State& state) {
  const tools::PolygonMesh& mesh = render_mesh();
  for (auto _ : state) {
    std::vector<std::array<std::uint32_t, 3>> tris;
    std::vector<std::uint32_t> face_of;
    tris.reserve(mesh.triangle_count());
    face_of.reserve(mesh.triangle_count());
    for (tools::PolygonMesh::Index f = 0; f < mesh.face_count(); ++f) {
      const auto face = mesh.face(f);
      for (std::size_t i = 1; i + 1 < face.size(); ++i) {
        tris.push_back({face[0], face[i], face[i + 1]});
        face_of.push_back(f);
      }
    }
    benchmark::DoNotOptimize(tris.data());
  }
}
BENCHMARK(BM_FanOnly_1M)->Unit(benchmark::kMillisecond);

}  // namespace

namespace {

// One non-convex n-gon (random radii around a circle): ear clipping's
// quadratic worst case, to show how far a single big face can go.
void BM_Triangulate_StarNgon(benchmark::State& state) {
  const auto n = static_cast<int>(state.range(0));
  tools::PolygonMesh m;
  std::vector<tools::PolygonMesh::Index> face;
  std::uint32_t x = 1;
  for (int i = 0; i < n; ++i) {
    x = x * 1664525u + 1013904223u;
    const double r = 0.5 + 0.5 * (x >> 8) / double(1u << 24), a = 2 * M_PI * i / n;
    face.push_back(m.add_vertex(tools::Vec3(r * std::cos(a), r * std::sin(a), 0)));
  }
  m.add_face(face);
  for (auto _ : state) {
    tools::Triangulation t = tools::triangulate(m);
    benchmark::DoNotOptimize(t.triangles.data());
  }
  state.SetComplexityN(n);
}
BENCHMARK(BM_Triangulate_StarNgon)->RangeMultiplier(4)->Range(64, 4096)->Unit(benchmark::kMillisecond)->Complexity();

}  // namespace
