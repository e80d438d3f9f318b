// What a hostile model or a hostile output path must not make the commands
// do: copy a file from outside the model's folder into an output, or write
// where a save should not.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "composition.hpp"
#include "test_support.hpp"
#include "tools/atomic_file.hpp"

using clitest::quote;
using clitest::run;

namespace {

// A box in dir/model/ whose material names `map` as its texture.
std::filesystem::path box_naming(const std::filesystem::path& dir, const std::string& map) {
  std::filesystem::create_directories(dir / "model");
  const auto obj = clitest::write_textured_box(dir / "model", 40, 200, 60);
  std::ofstream(dir / "model" / "box.mtl", std::ios::trunc) << "newmtl painted\nKd 1 1 1\nmap_Kd " << map << "\n";
  return obj;
}

// Every file below `dir` whose bytes equal `bytes`.
std::vector<std::filesystem::path> copies_of(const std::filesystem::path& dir, const std::string& bytes) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file() && tools::read_file(e.path()) == bytes) out.push_back(e.path());
  return out;
}

}  // namespace

TEST(CliFileSafety, ATextureOutsideTheModelsFolderIsNeitherCopiedNorEmbedded) {
  const auto dir = testsupport::scratch_dir("cli_safety_outside_texture");
  const auto secret_png = testsupport::png_bytes(5, 5, 0x12345678u);
  testsupport::write_bytes(dir / "secret.png", secret_png);
  const std::string secret(secret_png.begin(), secret_png.end());
  const auto box = box_naming(dir, "../secret.png");
  std::filesystem::create_directories(dir / "out");

  auto r = run("cut " + quote(box) + " --plane 0,0.5,0,0,1,0 --out-front " + quote(dir / "out" / "top.obj") +
                   " --out-back " + quote(dir / "out" / "bottom.glb"),
               dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("outside"), std::string::npos) << "the refusal is not reported: " << r.err;
  r = run("compose add " + quote(box) + " --out " + quote(dir / "out" / "doc.archcollage"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run("library add " + quote(box) + " --cut 0,0.5,0,0,1,0 --no-thumbnails", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run("library export 1 --out " + quote(dir / "out" / "part.obj"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  EXPECT_EQ(copies_of(dir / "out", secret), std::vector<std::filesystem::path>{}) << "the file was copied out";
  // Nor embedded (base64 in the document, a blob in the library).
  const app::Composition doc = app::load_composition(dir / "out" / "doc.archcollage");
  for (const auto& i : doc.instances())
    for (const auto& t : doc.asset(i.component).textures)
      EXPECT_NE(std::string(t.bytes.begin(), t.bytes.end()), secret);
  const std::string library = tools::read_file(dir / "library.sqlite");
  EXPECT_EQ(library.find(secret.substr(8, 40)), std::string::npos) << "the file's bytes are in the library";
}

TEST(CliFileSafety, ADocumentNamingAFileAsTextureDoesNotReadIt) {
  const auto dir = testsupport::scratch_dir("cli_safety_document_texture");
  const auto box = clitest::write_textured_box(dir, 40, 200, 60);
  const auto doc = dir / "doc.archcollage";
  ASSERT_EQ(run("compose add " + quote(box) + " --out " + quote(doc), dir).exit_code, 0);
  // Point the part's texture at a file instead of the image the document carries.
  const auto secret_png = testsupport::png_bytes(5, 5, 0x0a0b0c0du);
  testsupport::write_bytes(dir / "secret.png", secret_png);
  app::Composition loaded = app::load_composition(doc);
  ASSERT_FALSE(loaded.instances().empty());
  auto asset = loaded.asset(loaded.instances()[0].component);
  tools::PolygonMesh mesh = *asset.mesh;
  for (tools::Material& m : mesh.materials())
    if (!m.texture_path.empty()) m.texture_path = (dir / "secret.png").string();
  const auto forged = dir / "forged.archcollage";
  app::Composition out;
  asset.mesh = std::make_shared<const tools::PolygonMesh>(mesh);
  asset.hash.clear();
  asset.textures.clear();
  const std::string hash = out.add_asset(asset);
  app::CompositionState state;
  app::Instance part;
  part.id = 1;
  part.component = hash;
  part.name = "forged";
  state.instances.push_back(part);
  state.next_id = 2;
  out.replace_state(state);
  app::save_composition(out, forged);

  std::filesystem::create_directories(dir / "export");
  const auto r = run("compose --from " + quote(forged) + " --out " + quote(dir / "export" / "x.obj"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(copies_of(dir / "export", std::string(secret_png.begin(), secret_png.end())),
            std::vector<std::filesystem::path>{});
}

TEST(CliFileSafety, RenderOnAFullDiskFailsAndKeepsTheOldImage) {
  const auto dir = testsupport::scratch_dir("cli_safety_full_disk");
  const auto box = clitest::write_box_obj(dir / "box.obj", 1, 1, 1);
  const auto png = dir / "view.png";
  std::ofstream(png) << "the previous render";
  // ulimit -f (512-byte blocks) makes every write past 4 KB fail as a full disk does.
  const std::string cmd = "bash -c " + quote("ulimit -f 8; exec \"$0\" \"$@\"") + " " + quote(ARCHCOLLAGE_EXE) +
                          " render " + quote(box) + " --out " + quote(png) + " --size 320x240 > " +
                          quote(dir / "stdout.txt") + " 2> " + quote(dir / "stderr.txt");
  const int status = std::system(cmd.c_str());
  EXPECT_NE(status, 0) << "a render that could not be written exited 0";
  EXPECT_EQ(tools::read_file(png), "the previous render");
  EXPECT_NE(tools::read_file(dir / "stderr.txt").find("view.png"), std::string::npos) << tools::read_file(dir / "stderr.txt");
}

TEST(CliFileSafety, OutputsOntoDevicesLinksOrEachOtherAreRefused) {
  const auto dir = testsupport::scratch_dir("cli_safety_outputs");
  const auto box = clitest::write_box_obj(dir / "box.obj", 1, 1, 1);
  auto r = run("cut " + quote(box) + " --plane 0,0.5,0,0,1,0 --out-front " + quote(dir / "part.obj") + " --out-back " +
                   quote(dir / "." / "part.obj"),
               dir);
  EXPECT_NE(r.exit_code, 0) << "two parts into one file";
  EXPECT_NE(r.err.find("part.obj"), std::string::npos) << r.err;

  std::ofstream(dir / "victim.png") << "someone else's";
  std::filesystem::create_symlink(dir / "victim.png", dir / "planted.png");
  r = run("render " + quote(box) + " --out " + quote(dir / "planted.png") + " --size 64x64", dir);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(tools::read_file(dir / "victim.png"), "someone else's");
  EXPECT_NE(r.err.find("symbolic link"), std::string::npos) << r.err;
}

// A file that crashes Assimp's COLLADA reader (an empty position array read
// as three vertices) is an error naming it, from every command that reads
// models, and the program exits normally.
TEST(CliFileSafety, AModelThatCrashesTheReaderIsAnErrorNotACrash) {
  const auto dir = testsupport::scratch_dir("cli_safety_reader_crash");
  std::ofstream(dir / "houses.dae") << testsupport::kCrashingCollada;
  const auto dae = dir / "houses.dae";
  for (const std::string& command :
       {"info " + quote(dae), "render " + quote(dae) + " --out " + quote(dir / "x.png") + " --size 64x64",
        "cut " + quote(dae) + " --plane 0,0,0,0,1,0 --out-front " + quote(dir / "f.obj"),
        "library add " + quote(dae) + " --no-thumbnails"}) {
    SCOPED_TRACE(command);
    const auto r = run(command, dir);
    EXPECT_EQ(r.exit_code, 1) << "not a clean error exit: " << r.err;
    EXPECT_NE(r.err.find("houses.dae"), std::string::npos) << r.err;
  }
}

TEST(CliFileSafety, TheImportWorkersTimeLimitComesFromTheEnvironment) {
  // A PLY whose header ends mid-line: Assimp 5.2's reader never returns.
  const auto dir = testsupport::scratch_dir("cli_safety_import_seconds");
  const auto ply = dir / "midline.ply";
  std::ofstream(ply) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty flo";
  setenv("ARCHCOLLAGE_IMPORT_SECONDS", "2", 1);
  const auto start = std::chrono::steady_clock::now();
  const auto r = run("info " + quote(ply), dir);
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("midline.ply: the PLY reader gave up: it had not finished after 2 s"), std::string::npos)
      << r.err;
  EXPECT_LT(took, 30.0);  // not the default minute
  setenv("ARCHCOLLAGE_IMPORT_SECONDS", "two", 1);
  const auto bad = run("info " + quote(ply), dir);
  unsetenv("ARCHCOLLAGE_IMPORT_SECONDS");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("ARCHCOLLAGE_IMPORT_SECONDS: 'two' is not a whole number"), std::string::npos) << bad.err;
}

TEST(CliFileSafety, InfoJsonOfAModelWithAStrayByteInAMaterialName) {
  // Found by the mutation run (a flipped byte in pandora.mtl): the JSON
  // printer refused the name and info failed with a library message.
  const auto dir = testsupport::scratch_dir("cli_safety_utf8_names");
  std::ofstream(dir / "m.mtl") << "newmtl brick\x8F\nKd 1 0 0\n";
  std::ofstream(dir / "tri.obj") << "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl brick\x8F\nf 1 2 3\n";
  const auto r = run("info " + quote(dir / "tri.obj") + " --json", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("faces"), 1);
}
