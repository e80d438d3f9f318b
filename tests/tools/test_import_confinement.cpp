// A model may make the importer read only regular files inside its own
// folder, of bounded size, and only images as textures. Each case here is a
// model built to read something it must not: the file's bytes must appear
// nowhere in what the import returns.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <cstring>
#include <string>

#include "test_support.hpp"
#include "tools/atomic_file.hpp"
#include "tools/image_probe.hpp"
#include "tools/mesh_io.hpp"

namespace fs = std::filesystem;

namespace {

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

const std::string kQuad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nusemtl m\nf 1 2 3 4\n";

// An OBJ in dir/model/ whose material's texture is `map`, beside a secret
// image one level up.
struct ModelWithTexture {
  fs::path dir, model_dir, obj;
  std::vector<unsigned char> secret;
};

ModelWithTexture setup(const std::string& name, const std::string& map) {
  ModelWithTexture s;
  s.dir = testsupport::scratch_dir(name);
  s.model_dir = s.dir / "model";
  fs::create_directories(s.model_dir);
  s.secret = testsupport::png_bytes(3, 3, 0x11223344u);
  testsupport::write_bytes(s.dir / "secret.png", s.secret);
  write_text(s.model_dir / "m.mtl", "newmtl m\nKd 0.2 0.4 0.6\nmap_Kd " + map + "\n");
  s.obj = s.model_dir / "m.obj";
  write_text(s.obj, "mtllib m.mtl\n" + kQuad);
  return s;
}

bool carries(const tools::ImportedModel& model, const std::vector<unsigned char>& bytes) {
  return std::any_of(model.textures.begin(), model.textures.end(), [&](const tools::EmbeddedTexture& t) {
    return t.bytes == std::vector<std::uint8_t>(bytes.begin(), bytes.end());
  });
}

bool mentions(const std::vector<std::string>& lines, const std::string& what) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(what) != std::string::npos; });
}

}  // namespace

TEST(ImportConfinement, RelativeTextureOutsideTheFolderIsNotRead) {
  const ModelWithTexture s = setup("Confine_Relative", "../secret.png");
  const auto model = tools::import_mesh(s.obj);
  EXPECT_FALSE(carries(model, s.secret));
  EXPECT_EQ(model.mesh.materials()[model.mesh.face_material(0)].texture_path, "");
  EXPECT_TRUE(mentions(model.report.refused_files, "outside")) << ::testing::PrintToString(model.report.refused_files);
  EXPECT_NEAR(model.mesh.materials()[model.mesh.face_material(0)].base_color.g, 0.4f, 1e-6) << "the material keeps its colour";
}

TEST(ImportConfinement, AbsoluteTextureOutsideTheFolderIsNotRead) {
  const ModelWithTexture first = setup("Confine_Absolute", "placeholder");
  write_text(first.model_dir / "m.mtl", "newmtl m\nmap_Kd " + fs::absolute(first.dir / "secret.png").string() + "\n");
  const auto model = tools::import_mesh(first.obj);
  EXPECT_FALSE(carries(model, first.secret));
  EXPECT_TRUE(mentions(model.report.refused_files, "outside"));
}

TEST(ImportConfinement, LinkInsideTheFolderPointingOutIsNotFollowed) {
  const ModelWithTexture s = setup("Confine_Link", "inside.png");
  fs::create_symlink(s.dir / "secret.png", s.model_dir / "inside.png");
  const auto model = tools::import_mesh(s.obj);
  EXPECT_FALSE(carries(model, s.secret));
  EXPECT_TRUE(mentions(model.report.refused_files, "outside"));
}

TEST(ImportConfinement, LinkStayingInsideTheFolderIsFollowed) {
  const ModelWithTexture s = setup("Confine_LinkInside", "alias.png");
  const auto image = testsupport::png_bytes(2, 2, 0x00ff00ffu);
  fs::create_directories(s.model_dir / "textures");
  testsupport::write_bytes(s.model_dir / "textures" / "real.png", image);
  fs::create_symlink("textures/real.png", s.model_dir / "alias.png");
  const auto model = tools::import_mesh(s.obj);
  EXPECT_TRUE(carries(model, image));
  EXPECT_EQ(model.mesh.materials()[model.mesh.face_material(0)].texture_path, "*0");
}

TEST(ImportConfinement, MaterialLibraryOutsideTheFolderIsNotRead) {
  const auto dir = testsupport::scratch_dir("Confine_Mtllib");
  fs::create_directories(dir / "model");
  // Colours from a file outside would leak its content into the model.
  write_text(dir / "outside.mtl", "newmtl m\nKd 0.9 0.1 0.3\n");
  write_text(dir / "model" / "m.obj", "mtllib ../outside.mtl\n" + kQuad);
  const auto model = tools::import_mesh(dir / "model" / "m.obj");
  for (const tools::Material& m : model.mesh.materials()) EXPECT_NE(m.base_color.r, 0.9f) << m.name;
  EXPECT_TRUE(mentions(model.report.refused_files, "outside.mtl"));
}

TEST(ImportConfinement, GltfBufferOutsideTheFolderIsRefused) {
  const auto dir = testsupport::scratch_dir("Confine_GltfBuffer");
  fs::create_directories(dir / "model");
  // 3 float vertices of a triangle, 36 bytes, kept outside the model's folder.
  std::vector<unsigned char> buffer(36, 0);
  const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::memcpy(buffer.data(), v, sizeof v);
  testsupport::write_bytes(dir / "geometry.bin", buffer);
  write_text(dir / "model" / "t.gltf", R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],
    "nodes":[{"mesh":0}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
    "buffers":[{"uri":"../geometry.bin","byteLength":36}],
    "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}]})");
  try {
    (void)tools::import_mesh(dir / "model" / "t.gltf");
    FAIL() << "the buffer outside the folder was read";
  } catch (const tools::MeshIoError& e) {
    EXPECT_NE(std::string(e.what()).find("outside"), std::string::npos) << e.what();
  }
}

TEST(ImportConfinement, DeviceAndFifoTexturesAreRefusedAtOnce) {
  const ModelWithTexture s = setup("Confine_Fifo", "pipe.png");
  ASSERT_EQ(::mkfifo((s.model_dir / "pipe.png").c_str(), 0600), 0);
  fs::create_symlink("/dev/zero", s.model_dir / "zero.png");
  write_text(s.model_dir / "m.mtl", "newmtl m\nmap_Kd pipe.png\nnewmtl n\nmap_Kd zero.png\n");
  write_text(s.obj, "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nusemtl m\nf 1 2 3\nusemtl n\nf 1 3 4\n");
  const auto start = std::chrono::steady_clock::now();
  const auto model = tools::import_mesh(s.obj);  // a blocking open of the FIFO would never return
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(20));
  EXPECT_TRUE(model.textures.empty());
  EXPECT_TRUE(mentions(model.report.refused_files, "pipe.png"));
  EXPECT_TRUE(mentions(model.report.refused_files, "zero.png"));
}

TEST(ImportConfinement, TextureThatIsNoImageIsNotKept) {
  const ModelWithTexture s = setup("Confine_NotImage", "notes.png");
  write_text(s.model_dir / "notes.png", "private notes, not a picture\n");
  const auto model = tools::import_mesh(s.obj);
  EXPECT_TRUE(model.textures.empty());
  EXPECT_TRUE(mentions(model.report.refused_files, "not an image"));
}

TEST(ImageProbe, HeadersGiveFormatAndSizeAndLimitsHold) {
  const auto png = testsupport::png_bytes(7, 5);
  const tools::ImageProbe p = tools::probe_image(std::vector<std::uint8_t>(png.begin(), png.end()));
  EXPECT_EQ(p.format, "png");
  EXPECT_EQ(p.width, 7u);
  EXPECT_EQ(p.height, 5u);
  tools::ImageLimits small;
  small.max_side = 6;
  EXPECT_THROW((void)tools::probe_image(std::vector<std::uint8_t>(png.begin(), png.end()), small), tools::ImageError);
  // A header claiming 20000 x 20000 pixels (1.6 GB decoded): refused before any decoding.
  auto huge = testsupport::png_bytes(1, 1);
  for (int k = 0; k < 2; ++k) {
    const unsigned v = 20000;
    const std::size_t at = 16 + 4 * std::size_t(k);
    huge[at] = 0, huge[at + 1] = 0, huge[at + 2] = (v >> 8) & 0xff, huge[at + 3] = v & 0xff;
  }
  EXPECT_THROW((void)tools::probe_image(std::vector<std::uint8_t>(huge.begin(), huge.end())), tools::ImageError);
  EXPECT_THROW((void)tools::probe_image(std::vector<std::uint8_t>{'h', 'i'}), tools::ImageError);
  EXPECT_THROW((void)tools::probe_image({}), tools::ImageError);
}

TEST(ReadFileBeneath, ReadsInsideRefusesOutside) {
  const auto dir = testsupport::scratch_dir("ReadFileBeneath");
  fs::create_directories(dir / "in" / "sub");
  write_text(dir / "in" / "sub" / "a.txt", "inside");
  write_text(dir / "out.txt", "outside");
  const auto inside = tools::read_file_beneath(dir / "in", "sub/a.txt", 100);
  EXPECT_EQ(std::string(inside.begin(), inside.end()), "inside");
  EXPECT_THROW((void)tools::read_file_beneath(dir / "in", "../out.txt", 100), tools::FileError);
  EXPECT_THROW((void)tools::read_file_beneath(dir / "in", dir / "out.txt", 100), tools::FileError);
  EXPECT_THROW((void)tools::read_file_beneath(dir / "in", "sub/a.txt", 3), tools::FileError) << "over the size limit";
  EXPECT_THROW((void)tools::read_file_beneath(dir / "in", "sub", 100), tools::FileError) << "a folder";
}

TEST(ReadFile, RefusesDevicesAndFifosWithoutBlocking) {
  const auto dir = testsupport::scratch_dir("ReadFileSpecial");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  EXPECT_THROW((void)tools::read_file(dir / "fifo"), tools::FileError);
  EXPECT_THROW((void)tools::read_file("/dev/zero"), tools::FileError);
  write_text(dir / "big", std::string(1000, 'x'));
  EXPECT_THROW((void)tools::read_file(dir / "big", 999), tools::FileError);
  EXPECT_EQ(tools::read_file(dir / "big", 1000).size(), 1000u);
}
