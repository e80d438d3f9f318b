// A model's own textures travel with its parts: the library keeps the image
// files a model names, so its parts keep their look after the download moves.
#include <gtest/gtest.h>

#include <fstream>

#include "cli_runner.hpp"
#include "component_library.hpp"
#include "engine/png.hpp"
#include "test_support.hpp"
#include "tools/atomic_file.hpp"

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
  EXPECT_EQ(std::string(textures[0].data.begin(), textures[0].data.end()), png);
  for (const auto& c : parts) {
    const tools::PolygonMesh mesh = library.mesh(c.id);
    bool textured = false;
    for (const auto& m : mesh.materials()) textured |= m.texture_path == "*0";
    EXPECT_TRUE(textured) << c.name << ": its material does not name the kept texture";
  }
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
