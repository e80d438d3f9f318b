// A model's own textures travel with its parts: the library keeps the image
// files a model names, so its parts keep their look after the download moves.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "cli_runner.hpp"
#include "component_library.hpp"
#include "engine/png.hpp"
#include "test_support.hpp"
#include "tools/atomic_file.hpp"
#include "tools/mesh_io.hpp"

using clitest::quote;
using clitest::run;

namespace {

// The library's components of model "box".
std::vector<app::ComponentSummary> box_components(app::ComponentLibrary& library) {
  std::vector<app::ComponentSummary> out;
  for (const auto& c : library.list())
    if (c.model_name == "box") out.push_back(c);
  return out;
}

// Renders `doc` and checks it shows the boxes' green texture (whatever the
// shading) and says nothing about textures it could not show.
void expect_renders_in_the_green_texture(const std::filesystem::path& doc, const std::filesystem::path& dir) {
  const auto png = dir / (doc.stem().string() + "-render.png");
  const auto r = run("render " + quote(doc) + " --out " + quote(png) + " --size 160x120", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("texture"), std::string::npos) << r.err;
  const engine::RgbaImage image = engine::read_image(png);
  std::size_t green = 0;
  for (std::uint32_t y = 0; y < image.height; ++y)
    for (std::uint32_t x = 0; x < image.width; ++x) {
      const auto p = image.at(x, y);
      green += p[1] > 60 && p[1] > 3 * p[0] && p[1] > 2 * p[2];
    }
  EXPECT_GT(green, image.width * image.height / 20) << doc << " is not drawn in its texture";
}

}  // namespace

TEST(CliTextures, TheLibraryKeepsTheTextureFilesAModelNames) {
  const auto dir = testsupport::scratch_dir("cli_textures_library");
  const auto box = clitest::write_textured_box(dir, 40, 200, 60);
  const std::string png = tools::read_file(dir / "box.png");
  const auto r = run("library add " + quote(box) + " --cut 0,0.5,0,0,1,0 --no-thumbnails", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  std::filesystem::remove(dir / "box.png");  // the download is gone; the library must not need it

  app::ComponentLibrary library(dir / "library.sqlite");
  const auto parts = box_components(library);
  ASSERT_EQ(parts.size(), 2u);
  const auto textures = library.textures(parts[0].model_id);
  ASSERT_EQ(textures.size(), 1u);
  EXPECT_EQ(textures[0].name, "box.png");
  EXPECT_EQ(std::string(textures[0].bytes.begin(), textures[0].bytes.end()), png);
  for (const auto& c : parts) {
    const tools::PolygonMesh mesh = library.mesh(c.id);
    bool textured = false;
    for (const auto& m : mesh.materials()) textured |= m.texture_path == "*0";
    EXPECT_TRUE(textured) << c.name << ": its material does not name the kept texture";
  }
  // library show names it.
  const auto shown = run("library show " + std::to_string(parts[0].id), dir);
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  EXPECT_NE(shown.out.find("textures box.png"), std::string::npos) << shown.out;
  // And a component exported from the library takes the image along.
  const auto exported = dir / "part.obj";
  const auto e = run("library export " + std::to_string(parts[0].id) + " --out " + quote(exported), dir);
  ASSERT_EQ(e.exit_code, 0) << e.err;
  ASSERT_TRUE(std::filesystem::exists(dir / "part-textures" / "box.png"));
  EXPECT_EQ(tools::read_file(dir / "part-textures" / "box.png"), png);
  bool names_it = false;
  const tools::ImportedModel back = tools::import_mesh(exported);
  for (const auto& m : back.mesh.materials())
    if (const auto n = tools::embedded_texture_index(m.texture_path))
      names_it |= std::filesystem::equivalent(back.textures.at(*n).source_path, dir / "part-textures" / "box.png");
  EXPECT_TRUE(names_it);
}

// A material naming a file that is no image: the model is still added, the
// note names the file, and the parts keep the material's colour.
TEST(CliTextures, ATextureFileThatIsNoImageIsNamedAndLeftOut) {
  const auto dir = testsupport::scratch_dir("cli_textures_bad_file");
  const auto box = clitest::write_textured_box(dir, 40, 200, 60);
  std::ofstream(dir / "box.png", std::ios::trunc) << "not a png";
  const auto r = run("library add " + quote(box) + " --cut 0,0.5,0,0,1,0 --no-thumbnails", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("box.png"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'painted'"), std::string::npos) << r.err;  // the material

  app::ComponentLibrary library(dir / "library.sqlite");
  const auto parts = box_components(library);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_TRUE(library.textures(parts[0].model_id).empty());
  const tools::PolygonMesh mesh = library.mesh(parts[0].id);
  for (const auto& m : mesh.materials()) EXPECT_EQ(m.texture_path, "") << m.name;
}

// A composition carries its parts' textures: it renders textured after both
// the model's files and the library are gone.
TEST(CliTextures, ACompositionDrawsItsPartsTexturesWithoutTheLibrary) {
  const auto dir = testsupport::scratch_dir("cli_textures_composition");
  const auto box = clitest::write_textured_box(dir, 40, 200, 60);
  ASSERT_EQ(run("library add " + quote(box) + " --cut 0,0.5,0,0,1,0 --no-thumbnails", dir).exit_code, 0);
  std::filesystem::remove(dir / "box.png");
  std::vector<app::ComponentSummary> parts;
  {
    app::ComponentLibrary library(dir / "library.sqlite");
    parts = box_components(library);
  }
  ASSERT_EQ(parts.size(), 2u);
  const auto doc = dir / "boxes.archcollage";
  auto r = run("compose add lib:" + std::to_string(parts[0].id) + " add lib:" + std::to_string(parts[1].id) +
                   " --out " + quote(doc),
               dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::filesystem::remove(dir / "library.sqlite");

  expect_renders_in_the_green_texture(doc, dir);
}

// An export can be moved or sent as it is: the parts' texture images go in
// NAME-textures/ beside it, whether they came with the composition (from the
// library) or from a file a part's material names, and the model refers to
// them there.
TEST(CliTextures, ExportsCarryThePartsTextureImages) {
  const auto dir = testsupport::scratch_dir("cli_textures_export");
  const auto library_dir = dir / "from-library";
  const auto file_dir = dir / "from-file";
  std::filesystem::create_directories(library_dir);
  std::filesystem::create_directories(file_dir);
  const auto kept = clitest::write_textured_box(library_dir, 40, 200, 60);
  const auto loose = clitest::write_textured_box(file_dir, 200, 40, 60);
  const std::string kept_png = tools::read_file(library_dir / "box.png");
  const std::string loose_png = tools::read_file(file_dir / "box.png");
  ASSERT_EQ(run("library add " + quote(kept) + " --cut 0,0.5,0,0,1,0 --no-thumbnails", dir).exit_code, 0);
  std::filesystem::remove(library_dir / "box.png");
  std::int64_t part = 0;
  {
    app::ComponentLibrary library(dir / "library.sqlite");
    part = box_components(library).at(0).id;
  }
  const auto doc = dir / "boxes.archcollage";
  auto r = run("compose add lib:" + std::to_string(part) + " add " + quote(loose) + " move 2 3,0,0 --out " + quote(doc), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;

  for (const char* ext : {".obj", ".glb"}) {
    SCOPED_TRACE(ext);
    const auto sent = dir / ext;  // a folder of its own, as if sent elsewhere
    std::filesystem::create_directories(sent);
    const auto out = sent / (std::string("boxes") + ext);
    r = run("compose --from " + quote(doc) + " --out " + quote(out), dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // Both images, under distinct names though both files were box.png.
    std::set<std::string> images;
    for (const auto& e : std::filesystem::directory_iterator(sent / "boxes-textures"))
      images.insert(tools::read_file(e.path()));
    EXPECT_EQ(images, (std::set<std::string>{kept_png, loose_png}));
    // The model names them there, relatively: moved with its folder, it still finds them.
    const auto moved = dir / (std::string("moved") + ext);
    std::filesystem::remove_all(moved);
    std::filesystem::rename(sent, moved);
    const tools::ImportedModel model = tools::import_mesh(moved / (std::string("boxes") + ext));
    std::set<std::string> named;
    for (const tools::Material& m : model.mesh.materials())
      if (const auto n = tools::embedded_texture_index(m.texture_path))
        named.insert(std::string(model.textures.at(*n).bytes.begin(), model.textures.at(*n).bytes.end()));
    EXPECT_EQ(named, (std::set<std::string>{kept_png, loose_png}));
  }
}

// Cutting or bending a model whose texture is embedded in its file writes
// the parts with that image beside them, not untextured.
TEST(CliTextures, CutAndDeformedPartsKeepAnEmbeddedTexture) {
  const auto dir = testsupport::scratch_dir("cli_textures_cut");
  const auto box = clitest::write_embedded_texture_box(dir, 40, 200, 60);
  auto r = run("cut " + quote(box) + " --plane 0,0.5,0,0,1,0 --out-front " + quote(dir / "top.obj") + " --out-back " +
                   quote(dir / "bottom.glb"),
               dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run("deform " + quote(box) + " --face-at 0.5,1,0.5 --group 1,1+1,2+2,1+2,2:0,0.3,0 --out " + quote(dir / "bent.obj"), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* part : {"top.obj", "bottom.glb", "bent.obj"}) {
    SCOPED_TRACE(part);
    const tools::ImportedModel model = tools::import_mesh(dir / part);
    std::size_t textured = 0;
    for (const auto& m : model.mesh.materials()) {
      if (m.texture_path.empty()) continue;
      ++textured;
      // Read back from the image file beside the part (the importer carries it in).
      const auto n = tools::embedded_texture_index(m.texture_path);
      ASSERT_TRUE(n.has_value()) << m.texture_path;
      const auto& bytes = model.textures.at(*n).bytes;
      const engine::RgbaImage image = engine::decode_image(bytes);
      const auto p = image.at(image.width / 2, image.height / 2);
      EXPECT_EQ(p[1], 200);  // the embedded image's colour
      bool beside = false;
      for (const auto& e : std::filesystem::directory_iterator(dir / (std::filesystem::path(part).stem().string() + "-textures")))
        beside |= tools::read_file(e.path()) == std::string(bytes.begin(), bytes.end());
      EXPECT_TRUE(beside) << "the image is not in the part's -textures folder";
    }
    EXPECT_EQ(textured, 1u);
  }
}

// A part taken straight from a model file carries the image file its
// material names, so the composition keeps its look when the file goes.
TEST(CliTextures, APartFromAModelFileCarriesItsTextureFile) {
  const auto dir = testsupport::scratch_dir("cli_textures_model_file");
  const auto box = clitest::write_textured_box(dir, 40, 200, 60);
  const auto doc = dir / "box.archcollage";
  auto r = run("compose add " + quote(box) + " --out " + quote(doc), dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::filesystem::remove(dir / "box.png");
  expect_renders_in_the_green_texture(doc, dir);
}

// Rendering a model whose texture file is missing draws it in its colour and
// says which file.
TEST(CliTextures, RenderNamesAMissingTextureFile) {
  const auto dir = testsupport::scratch_dir("cli_textures_missing_render");
  const auto box = clitest::write_textured_box(dir, 40, 200, 60);
  std::filesystem::remove(dir / "box.png");
  const auto r = run("render " + quote(box) + " --out " + quote(dir / "box-render.png") + " --size 160x120", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("note: texture not shown"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("box.png"), std::string::npos) << r.err;
}
