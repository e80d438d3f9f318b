#include "cli_runner.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "base64.hpp"
#include "engine/png.hpp"

namespace clitest {

std::string quote(const std::filesystem::path& p) {
  std::string s = "'";
  for (char c : p.string()) s += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return s + "'";
}

std::filesystem::path write_box_obj(const std::filesystem::path& path, double sx, double sy, double sz) {
  std::ofstream f(path);
  for (int i = 0; i < 8; ++i) f << "v " << sx * (i & 1) << " " << sy * ((i >> 1) & 1) << " " << sz * ((i >> 2) & 1) << "\n";
  f << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  return path;
}

RunResult run(const std::string& args, const std::filesystem::path& scratch) {
  const auto out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string cmd = "ARCHCOLLAGE_VALIDATION=1 ARCHCOLLAGE_LIBRARY=" + quote(scratch / "library.sqlite") +
                          " ARCHCOLLAGE_AUTOSAVE_DIR=" + quote(scratch / "autosave") + " " +
                          quote(ARCHCOLLAGE_EXE) + " " + args + " >" + quote(out) + " 2>" + quote(err) + " </dev/null";
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

namespace {

engine::RgbaImage solid_image(unsigned char r, unsigned char g, unsigned char b) {
  engine::RgbaImage image{4, 4, {}};
  for (int i = 0; i < 16; ++i) image.pixels.insert(image.pixels.end(), {r, g, b, 255});
  return image;
}

// The unit box's faces as quads of corner indices (from 0), wound outwards.
constexpr std::uint16_t kBoxQuads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                           {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
// The unit box's corners, as the quads number them.
constexpr float kBoxCorners[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

}  // namespace

std::filesystem::path write_textured_box(const std::filesystem::path& dir, unsigned char r, unsigned char g,
                                         unsigned char b) {
  engine::write_png(dir / "box.png", solid_image(r, g, b));
  std::ofstream(dir / "box.mtl") << "newmtl painted\nKd 1 1 1\nmap_Kd box.png\n";
  // Every corner at the texture's middle.
  std::ofstream obj(dir / "box.obj");
  obj << "mtllib box.mtl\n";
  for (const auto& p : kBoxCorners) obj << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
  obj << "vt 0.5 0.5\nusemtl painted\n";
  for (const auto& q : kBoxQuads) obj << "f " << q[0] + 1 << "/1 " << q[1] + 1 << "/1 " << q[2] + 1 << "/1 " << q[3] + 1 << "/1\n";
  return dir / "box.obj";
}

std::filesystem::path write_embedded_texture_box(const std::filesystem::path& dir, unsigned char r, unsigned char g,
                                                 unsigned char b) {
  // One buffer: 8 positions, 8 texture coordinates (all the middle), 36 indices.
  std::vector<std::uint8_t> buffer;
  auto put = [&](const void* data, std::size_t size) {
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    buffer.insert(buffer.end(), bytes, bytes + size);
  };
  put(kBoxCorners, sizeof kBoxCorners);
  for (int v = 0; v < 8; ++v) {
    const float uv[2] = {0.5f, 0.5f};
    put(uv, sizeof uv);
  }
  for (const auto& q : kBoxQuads) {
    const std::uint16_t tri[6] = {q[0], q[1], q[2], q[0], q[2], q[3]};
    put(tri, sizeof tri);
  }
  const nlohmann::json gltf = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}}, {"indices", 2}, {"material", 0}}}}}}},
      {"materials", {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}}},
      {"textures", {{{"source", 0}}}},
      {"images", {{{"uri", "data:image/png;base64," + app::base64_encode(engine::encode_png(solid_image(r, g, b)))}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", 8}, {"type", "VEC3"}, {"min", {0, 0, 0}}, {"max", {1, 1, 1}}},
        {{"bufferView", 1}, {"componentType", 5126}, {"count", 8}, {"type", "VEC2"}},
        {{"bufferView", 2}, {"componentType", 5123}, {"count", 36}, {"type", "SCALAR"}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 96}},
        {{"buffer", 0}, {"byteOffset", 96}, {"byteLength", 64}},
        {{"buffer", 0}, {"byteOffset", 160}, {"byteLength", 72}}}},
      {"buffers", {{{"byteLength", buffer.size()}, {"uri", "data:application/octet-stream;base64," + app::base64_encode(buffer)}}}},
  };
  std::ofstream(dir / "box.gltf") << gltf.dump();
  return dir / "box.gltf";
}

}  // namespace clitest
