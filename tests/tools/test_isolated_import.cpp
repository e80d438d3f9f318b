// Import in a worker process (isolated_import.hpp): files that crash or hang
// Assimp's readers become errors naming them; good files come back whole.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <string>

#include <cstdlib>

#include "import_worker.hpp"
#include "test_support.hpp"
#include "tools/isolated_import.hpp"

namespace fs = std::filesystem;

namespace {

fs::path write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// Every test runs twice: with the worker forked from the test process, and
// with the worker program (tools/worker/) started fresh, which the import
// chooses by file size (ARCHCOLLAGE_IMPORT_SPAWN_FROM moves the line).
class IsolatedImport : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override { ::setenv("ARCHCOLLAGE_IMPORT_SPAWN_FROM", GetParam(), 1); }
  void TearDown() override { ::unsetenv("ARCHCOLLAGE_IMPORT_SPAWN_FROM"); }
  // A folder of this run's own: the two runs of a test go in parallel under ctest.
  [[nodiscard]] fs::path scratch(const std::string& name) const {
    return testsupport::scratch_dir(name + (GetParam()[0] == '0' ? "_spawned" : "_forked"));
  }
};

}  // namespace

INSTANTIATE_TEST_SUITE_P(ForkedAndSpawned, IsolatedImport, ::testing::Values("18446744073709551615", "0"),
                         [](const auto& info) { return std::string(info.index == 0 ? "Forked" : "Spawned"); });

TEST(IsolatedImportWorker, TheWorkerProgramIsBuiltBesideTheTests) {
  const auto worker = tools::detail::import_worker_executable();
  ASSERT_TRUE(worker.has_value()) << "archcollage-import-worker not found: the spawned runs would fork instead";
  EXPECT_EQ(worker->filename(), "archcollage-import-worker");
}

TEST_P(IsolatedImport, AReaderThatCrashesGivesAnErrorNamingTheFile) {
  const auto dir = scratch("isolated_crash");
  const auto dae = write_text(dir / "houses.dae", testsupport::kCrashingCollada);
  try {
    (void)tools::import_mesh_isolated(dae);
    FAIL() << "imported a file the reader cannot read";
  } catch (const tools::MeshIoError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("houses.dae"), std::string::npos) << what;
    // Either the reader crashed (5.2) or a fixed reader refused the file: never a crash of ours.
    EXPECT_TRUE(what.find("crashed") != std::string::npos || what.find("cannot be read") != std::string::npos) << what;
  }
}

TEST_P(IsolatedImport, AReaderThatNeverFinishesIsStoppedAtTheLimit) {
  const auto dir = scratch("isolated_hang");
  // A PLY header that ends mid-line: Assimp 5.2's reader loops forever.
  const auto ply = write_text(dir / "cut-short.ply",
                              "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                              "property float z\nend_head");
  tools::IsolationLimits limits;
  limits.time = std::chrono::seconds(3);
  const auto start = std::chrono::steady_clock::now();
  try {
    (void)tools::import_mesh_isolated(ply, {}, limits);
    FAIL() << "imported a truncated header";
  } catch (const tools::MeshIoError& e) {
    EXPECT_NE(std::string(e.what()).find("cut-short.ply"), std::string::npos) << e.what();
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
}

TEST_P(IsolatedImport, AGoodModelComesBackWholeWithItsTexturesAndReport) {
  const auto dir = scratch("isolated_good");
  const auto png = testsupport::png_bytes(3, 2, 0x336699ffu);
  testsupport::write_bytes(dir / "brick.png", png);
  write_text(dir / "m.mtl", "newmtl brick\nKd 0.5 0.25 0.125\nmap_Kd brick.png\nnewmtl glass\nmap_Kd missing.png\n");
  const auto obj = write_text(dir / "m.obj",
                              "mtllib m.mtl\nv 0 0 0\nv 2 0 0\nv 2 3 0\nv 0 3 0\nv 0 0 4\nvt 0 0\nvt 1 1\n"
                              "usemtl brick\nf 1/1 2/2 3/1 4/2\nusemtl glass\nf 1 2 5\nl 1 5\n");
  const tools::ImportedModel m = tools::import_mesh_isolated(obj);
  ASSERT_EQ(m.mesh.face_count(), 2u);
  EXPECT_EQ(m.mesh.valence(0), 4u);
  EXPECT_EQ(m.mesh.positions().size(), 5u);
  EXPECT_EQ(m.mesh.position(2), tools::Vec3(2, 3, 0));
  EXPECT_TRUE(m.mesh.has_uvs());
  ASSERT_EQ(m.textures.size(), 1u);
  EXPECT_EQ(m.textures[0].bytes, std::vector<std::uint8_t>(png.begin(), png.end()));
  EXPECT_EQ(m.textures[0].name, "brick.png");
  EXPECT_NEAR(m.mesh.materials()[m.mesh.face_material(0)].base_color.g, 0.25f, 1e-6);
  EXPECT_EQ(m.report.dropped_lines, 1u);
  ASSERT_EQ(m.report.missing_textures.size(), 1u);
  EXPECT_EQ(fs::path(m.report.missing_textures[0]).filename(), "missing.png");
  EXPECT_FALSE(m.report.stated_metres_per_unit.has_value()) << "OBJ states no unit";
}

TEST_P(IsolatedImport, ErrorsOfTheImporterPassThrough) {
  const auto dir = scratch("isolated_errors");
  EXPECT_THROW((void)tools::import_mesh_isolated(dir / "absent.obj"), tools::MeshIoError);
  const auto nan = write_text(dir / "nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  try {
    (void)tools::import_mesh_isolated(nan);
    FAIL();
  } catch (const tools::MeshIoError& e) {
    EXPECT_NE(std::string(e.what()).find("nan.obj"), std::string::npos) << e.what();
  }
}

#if !defined(__SANITIZE_ADDRESS__)
TEST_P(IsolatedImport, AnImportPastTheMemoryLimitFailsAndTheCallerCarriesOn) {
  const auto dir = scratch("isolated_memory");
  // 400,000 triangles: far more than 24 MiB of new address space holds once
  // Assimp and the importer have their copies.
  std::ofstream out(dir / "big.obj");
  for (int i = 0; i < 400000; ++i) out << "v " << i << " 0 0\nv " << i << " 1 0\nv " << i << " 0 1\n";
  for (int i = 0; i < 400000; ++i) out << "f " << 3 * i + 1 << " " << 3 * i + 2 << " " << 3 * i + 3 << "\n";
  out.close();
  tools::IsolationLimits limits;
  limits.memory_bytes = 24ull << 20;
  EXPECT_THROW((void)tools::import_mesh_isolated(dir / "big.obj", {}, limits), tools::MeshIoError);
  // And the same file imports with the default limit.
  EXPECT_EQ(tools::import_mesh_isolated(dir / "big.obj").mesh.face_count(), 400000u);
}
#endif

// The options reach the worker, forked or started as a program.
TEST_P(IsolatedImport, TheImportOptionsReachTheWorker) {
  const auto dir = scratch("isolated_options");
  const auto obj = write_text(dir / "cube.obj",
                              "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                              "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
  tools::ImportOptions options;
  options.limits.max_faces = 6;
  EXPECT_EQ(tools::import_mesh_isolated(obj, options).mesh.face_count(), 6u);
  options.limits.max_faces = 5;
  try {
    (void)tools::import_mesh_isolated(obj, options);
    ADD_FAILURE() << "the face limit did not reach the worker";
  } catch (const tools::MeshIoError& e) {
    EXPECT_NE(std::string(e.what()).find("cube.obj"), std::string::npos) << e.what();
  }
}
