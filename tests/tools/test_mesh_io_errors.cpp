// Bad files: each gives one MeshIoError whose message names the file and the
// problem. Inputs are written into the test's scratch folder.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

#include "test_support.hpp"
#include "tools/mesh_io.hpp"

namespace fs = std::filesystem;
using tools::PolygonMesh;
using tools::Vec3;

namespace {

fs::path write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Asserts that importing fails with a MeshIoError for this path whose
// problem mentions `expected`.
void expect_import_error(const fs::path& path, const std::string& expected) {
  try {
    (void)tools::import_mesh(path);
    ADD_FAILURE() << path << " imported without error";
  } catch (const tools::MeshIoError& e) {
    EXPECT_EQ(e.path(), path);
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path.string() + ": ", 0), 0u) << what;
    EXPECT_NE(e.problem().find(expected), std::string::npos) << "message: " << what;
  }
}

// An n x n grid of quads: big enough that half of a binary file of it cuts
// through the geometry, not just the header.
PolygonMesh quad_grid(int n) {
  PolygonMesh m;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) m.add_vertex(Vec3(i, j, 0));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const auto v = [&](int a, int b) { return static_cast<PolygonMesh::Index>(a * (n + 1) + b); };
      m.add_face({v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)});
    }
  return m;
}

}  // namespace

TEST(MeshImportErrors, MissingFile) {
  const auto dir = testsupport::scratch_dir("MeshImportErrors_Missing");
  expect_import_error(dir / "nothing-here.obj", "does not exist");
}

TEST(MeshImportErrors, Directory) {
  const auto dir = testsupport::scratch_dir("MeshImportErrors_Directory");
  fs::create_directory(dir / "folder.obj");
  expect_import_error(dir / "folder.obj", "is a directory");
}

TEST(MeshImportErrors, NotARegularFile) {
  const auto dir = testsupport::scratch_dir("MeshImportErrors_Fifo");
  const auto fifo = dir / "pipe.obj";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_import_error(fifo, "not a regular file");
}

TEST(MeshImportErrors, UnreadableFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: file permissions do not stop reads";
  const auto dir = testsupport::scratch_dir("MeshImportErrors_Unreadable");
  const auto path = write_bytes(dir / "secret.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  fs::permissions(path, fs::perms::none);
  expect_import_error(path, "cannot be opened for reading");
}

TEST(MeshImportErrors, EmptyFile) {
  const auto dir = testsupport::scratch_dir("MeshImportErrors_Empty");
  for (const char* name : {"empty.obj", "empty.glb", "empty.stl"}) expect_import_error(write_bytes(dir / name, ""), "empty");
}

TEST(MeshImportErrors, GarbageBytes) {
  const auto dir = testsupport::scratch_dir("MeshImportErrors_Garbage");
  std::string garbage(4096, '\0');
  std::uint32_t x = 12345;
  for (char& c : garbage) {
    x = x * 1664525u + 1013904223u;  // deterministic noise
    c = static_cast<char>(x >> 24);
  }
  for (const char* name : {"garbage.glb", "garbage.ply", "garbage.fbx", "garbage.bin"})
    expect_import_error(write_bytes(dir / name, garbage), "");
  // Plain text that is not any format.
  expect_import_error(write_bytes(dir / "letter.dat", "Dear reader,\nthis is not a mesh.\n"), "not a mesh format");
  // The formats of design programs that no reader opens say how to get one that does.
  expect_import_error(write_bytes(dir / "house.skp", garbage), "from SketchUp: File > Export > 3D Model, as COLLADA (.dae)");
  expect_import_error(write_bytes(dir / "tower.RVT", garbage), "from Revit: export as FBX or IFC");
}

TEST(MeshImportErrors, TruncatedBinaryFiles) {
  // Written by our exporter, then cut in half: the headers promise more data
  // than the files hold.
  const auto dir = testsupport::scratch_dir("MeshImportErrors_Truncated");
  const PolygonMesh mesh = quad_grid(20);
  for (const char* name : {"box.glb", "box.ply", "box.stl"}) {
    const auto whole = dir / name;
    tools::export_mesh(mesh, whole);
    const std::string bytes = read_bytes(whole);
    ASSERT_GT(bytes.size(), 1000u);
    const auto half = write_bytes(dir / ("half-" + std::string(name)), bytes.substr(0, bytes.size() / 2));
    expect_import_error(half, "");
  }
}

TEST(MeshImportErrors, TruncatedRealModels) {
  REQUIRE_MODELS();
  const auto dir = testsupport::scratch_dir("MeshImportErrors_TruncatedReal");
  for (const char* rel : {"kenney-city-builder/building-small-a.glb", "quaternius-mayan-temple-ply/MayanTemple.ply",
                          "quaternius-egyptian-temple-stl/EgyptianTemple.stl", "quaternius-pantheon/Pantheon.fbx"}) {
    const std::string bytes = read_bytes(testsupport::model_path(rel));
    const auto half = write_bytes(dir / fs::path(rel).filename(), bytes.substr(0, bytes.size() / 2));
    expect_import_error(half, "");
  }
}

TEST(MeshImportErrors, NonFiniteCoordinates) {
  const auto dir = testsupport::scratch_dir("MeshImportErrors_NonFinite");
  const std::string tail = "v 1 0 0\nv 0 1 0\nf 1 2 3\n";
  expect_import_error(write_bytes(dir / "nan.obj", "v nan 0 0\n" + tail), "non-finite");
  expect_import_error(write_bytes(dir / "inf.obj", "v 0 inf 0\n" + tail), "non-finite");
  // Finite in the text, infinite once read as float.
  expect_import_error(write_bytes(dir / "huge.obj", "v 0 0 1e39\n" + tail), "beyond the 3.4e38 that 32-bit floats hold");
}

TEST(MeshImportErrors, OutOfRangeIndices) {
  const auto dir = testsupport::scratch_dir("MeshImportErrors_Indices");
  const std::string verts = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  expect_import_error(write_bytes(dir / "high.obj", verts + "f 1 2 99\n"), "out of range");
  expect_import_error(write_bytes(dir / "negative.obj", verts + "f 1 2 -9\n"), "out of range");
  expect_import_error(write_bytes(dir / "high.ply",
                                  "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                  "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                  "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
                      "out of range");
}

TEST(MeshImportErrors, NoFaces) {
  const auto dir = testsupport::scratch_dir("MeshImportErrors_NoFaces");
  const std::string verts = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  expect_import_error(write_bytes(dir / "lines.obj", verts + "l 1 2\np 3\n"), "no polygon faces");
  expect_import_error(write_bytes(dir / "vertices.obj", verts), "no faces");
}

TEST(MeshImportErrors, OnlyDegenerateFaces) {
  const auto dir = testsupport::scratch_dir("MeshImportErrors_AllDegenerate");
  expect_import_error(write_bytes(dir / "flat.obj", "v 0 0 0\nv 0 0 0\nv 1 0 0\nf 1 2 3\n"), "degenerate");
}

TEST(MeshImportErrors, InvalidOptions) {
  const auto dir = testsupport::scratch_dir("MeshImportErrors_Options");
  const auto path = write_bytes(dir / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  tools::ImportOptions options;
  options.weld_tolerance = -1.0;
  EXPECT_THROW((void)tools::import_mesh(path, options), std::invalid_argument);
}

TEST(MeshImportErrors, NamesFromTheFileBecomeValidUtf8) {
  // Found by the mutation run: a flipped byte in a material name made
  // `info --json` fail ("invalid UTF-8 byte"). Bytes that start no
  // well-formed UTF-8 sequence become U+FFFD; well-formed text stays.
  const auto dir = testsupport::scratch_dir("MeshImportErrors_Utf8");
  write_bytes(dir / "m.mtl",
              "newmtl flip\x8Fped\nKd 1 0 0\n"
              "newmtl Ziegel\xC3\xA4\xE2\x82\xAC\nKd 0 1 0\n"
              "newmtl over\xC0\xAFlong\nKd 0 0 1\n"
              "newmtl sur\xED\xA0\x80rogate\nKd 1 1 0\n"
              "newmtl cut\xE2\x82\nKd 0 1 1\n");
  std::string obj = "mtllib m.mtl\n";
  const char* names[] = {"flip\x8Fped", "Ziegel\xC3\xA4\xE2\x82\xAC", "over\xC0\xAFlong", "sur\xED\xA0\x80rogate",
                         "cut\xE2\x82"};
  for (int i = 0; i < 5; ++i)
    obj += "v " + std::to_string(i) + " 0 0\nv " + std::to_string(i) + " 1 0\nv " + std::to_string(i) +
           " 0 1\nusemtl " + names[i] + "\nf -3 -2 -1\n";
  const auto model = tools::import_mesh(write_bytes(dir / "names.obj", obj));
  std::set<std::string> got;
  for (const auto& m : model.mesh.materials()) got.insert(m.name);
  const std::string r = "\xEF\xBF\xBD";
  for (const std::string& expected : {"flip" + r + "ped", std::string("Ziegel\xC3\xA4\xE2\x82\xAC"),
                                      "over" + r + r + "long", "sur" + r + r + r + "rogate", "cut" + r + r})
    EXPECT_EQ(got.count(expected), 1u) << expected;
}
