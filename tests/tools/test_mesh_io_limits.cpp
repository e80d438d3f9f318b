// The import limits (tools::ImportLimits): a generated file just past each
// limit is refused with a message naming the file and the limit, and one at
// the limit loads. Node depth, instances and texture pixels are tested at
// their default values; the face limit, whose default needs a file of
// gigabytes, at a lowered one.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <string>

#include "test_support.hpp"
#include "tools/mesh_io.hpp"

namespace fs = std::filesystem;

namespace {

fs::path write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// One triangle (0,0,0) (1,0,0) (0,1,0) as 9 little-endian floats, base64.
constexpr const char* kTriangleBuffer = "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA";

// A glTF whose nodes are given as JSON (each may use "mesh": 0, the triangle)
// with the scene's root nodes.
std::string gltf(const std::string& nodes, const std::string& scene_nodes) {
  return std::string(R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[)") + scene_nodes +
         R"(]}],"nodes":[)" + nodes +
         R"(],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
         R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",)"
         R"("min":[0,0,0],"max":[1,1,0]}],"bufferViews":[{"buffer":0,"byteLength":36}],)"
         R"("buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)" +
         kTriangleBuffer + R"("}]})";
}

// `levels` nodes, each the only child of the one before; the last holds the
// triangle. The scene's one root node is Assimp's root (depth 0), so the
// deepest node is at depth levels - 1.
std::string nested_nodes(std::size_t levels) {
  std::string nodes;
  for (std::size_t i = 0; i + 1 < levels; ++i) nodes += R"({"children":[)" + std::to_string(i + 1) + "]},";
  nodes += R"({"mesh":0})";
  return gltf(nodes, "0");
}

// `count` root nodes, each an instance of the triangle.
std::string instanced_triangles(std::size_t count) {
  std::string nodes, roots;
  for (std::size_t i = 0; i < count; ++i) {
    nodes += std::string(i ? "," : "") + R"({"mesh":0})";
    roots += (i ? "," : "") + std::to_string(i);
  }
  return gltf(nodes, roots);
}

// A PNG's signature and header chunk: all that is read of a texture before
// it is accepted (its pixels are decoded only when drawn).
std::string png_header(std::uint32_t width, std::uint32_t height) {
  std::string png = "\x89PNG\r\n\x1a\n";
  auto be32 = [&](std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8) png += char((v >> shift) & 0xff);
  };
  be32(13);
  png += "IHDR";
  be32(width);
  be32(height);
  png += std::string("\x08\x06\x00\x00\x00", 5);  // 8-bit RGBA, no interlace
  be32(0);                                       // CRC, not checked by the header probe
  return png;
}

// An OBJ with one textured triangle per size in `sides` (texture i is
// sides[i] x sides[i] pixels).
fs::path textured_obj(const fs::path& dir, const std::vector<std::uint32_t>& sides) {
  std::string obj = "mtllib m.mtl\n", mtl;
  for (std::size_t i = 0; i < sides.size(); ++i) {
    const std::string n = std::to_string(i);
    write_bytes(dir / ("t" + n + ".png"), png_header(sides[i], sides[i]));
    mtl += "newmtl m" + n + "\nKd 1 1 1\nmap_Kd t" + n + ".png\n";
    obj += "v " + n + " 0 0\nv " + n + " 1 0\nv " + n + " 0 1\nusemtl m" + n + "\nf -3 -2 -1\n";
  }
  write_bytes(dir / "m.mtl", mtl);
  return write_bytes(dir / "model.obj", obj);
}

void expect_refused(const fs::path& path, const std::string& expected, const tools::ImportOptions& options = {}) {
  try {
    (void)tools::import_mesh(path, options);
    ADD_FAILURE() << path << " imported without error";
  } catch (const tools::MeshIoError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_NE(e.problem().find(expected), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(MeshImportLimits, NodeDepth) {
  const auto dir = testsupport::scratch_dir("MeshImportLimits_NodeDepth");
  const std::size_t limit = tools::ImportLimits{}.max_node_depth;
  ASSERT_EQ(limit, 1024u);  // the README states this value
  const auto at_limit = tools::import_mesh(write_bytes(dir / "at.gltf", nested_nodes(limit + 1)));
  EXPECT_EQ(at_limit.mesh.face_count(), 1u);
  expect_refused(write_bytes(dir / "past.gltf", nested_nodes(limit + 2)), "more than 1024 levels deep");
}

TEST(MeshImportLimits, Instances) {
  const auto dir = testsupport::scratch_dir("MeshImportLimits_Instances");
  const std::size_t limit = tools::ImportLimits{}.max_instances;
  ASSERT_EQ(limit, 100'000u);
  const auto at_limit = tools::import_mesh(write_bytes(dir / "at.gltf", instanced_triangles(limit)));
  // Every instance is the same triangle: welding makes them coincident copies.
  EXPECT_EQ(at_limit.report.instanced_faces, limit);
  EXPECT_EQ(at_limit.mesh.face_count(), limit);
  EXPECT_EQ(at_limit.mesh.vertex_count(), 3u);
  expect_refused(write_bytes(dir / "past.gltf", instanced_triangles(limit + 1)), "more than 100000 mesh instances");
}

TEST(MeshImportLimits, FacesAfterInstancing) {
  const auto dir = testsupport::scratch_dir("MeshImportLimits_Faces");
  EXPECT_EQ(tools::ImportLimits{}.max_faces, 20'000'000u);
  tools::ImportOptions options;
  options.limits.max_faces = 300;
  std::string obj;
  for (int i = 0; i < 301; ++i) obj += "v " + std::to_string(i) + " 0 0\nv " + std::to_string(i) + " 1 0\n";
  for (int i = 1; i <= 300; ++i)
    obj += "f " + std::to_string(2 * i - 1) + " " + std::to_string(2 * i + 1) + " " + std::to_string(2 * i) + "\n";
  const auto at_limit = tools::import_mesh(write_bytes(dir / "at.obj", obj), options);
  EXPECT_EQ(at_limit.mesh.face_count(), 300u);
  expect_refused(write_bytes(dir / "past.obj", obj + "f 1 3 4\n"), "more than 300 faces after instancing", options);
  // Instances count: 3 of one triangle are 3 faces.
  options.limits.max_faces = 2;
  expect_refused(write_bytes(dir / "instanced.gltf", instanced_triangles(3)), "more than 2 faces after instancing",
                 options);
  options.limits.max_faces = 3;
  EXPECT_EQ(tools::import_mesh(dir / "instanced.gltf", options).report.instanced_faces, 3u);
}

TEST(MeshImportLimits, TexturePixelsInAll) {
  const auto dir = testsupport::scratch_dir("MeshImportLimits_TexturePixels");
  ASSERT_EQ(tools::ImportLimits{}.max_texture_pixels, 512ull << 20);
  // Eight textures of 8192 x 8192 (64 Mpx, the most one may have) are the
  // 512 Mpx budget exactly; one more pixel is past it.
  fs::create_directories(dir / "at");
  const auto at_limit = tools::import_mesh(textured_obj(dir / "at", std::vector<std::uint32_t>(8, 8192)));
  EXPECT_EQ(at_limit.textures.size(), 8u);
  EXPECT_TRUE(at_limit.report.refused_files.empty());

  fs::create_directories(dir / "past");
  std::vector<std::uint32_t> sides(8, 8192);
  sides.push_back(1);
  const auto past = tools::import_mesh(textured_obj(dir / "past", sides));
  EXPECT_EQ(past.textures.size(), 8u);
  ASSERT_EQ(past.report.refused_files.size(), 1u);
  EXPECT_NE(past.report.refused_files[0].find("past the 512 Mpx a model's textures may have in all"),
            std::string::npos)
      << past.report.refused_files[0];
  // The model still loads, the refused texture's material in its colour.
  EXPECT_EQ(past.mesh.face_count(), 9u);
  std::size_t textured = 0;
  for (const auto& m : past.mesh.materials()) textured += !m.texture_path.empty();
  EXPECT_EQ(textured, 8u);
}
