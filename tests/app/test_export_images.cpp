// The images an export takes along (export_images.hpp): which files, under
// which names, and what the exported materials then name.
#include <gtest/gtest.h>

#include "imaging/image.hpp"
#include "export_images.hpp"
#include "test_support.hpp"
#include "tools/atomic_file.hpp"

namespace {

// A triangle per material, each material textured as given.
tools::PolygonMesh triangles(const std::vector<std::pair<std::string, std::string>>& name_and_texture) {
  tools::PolygonMesh m;
  double x = 0.0;
  for (const auto& [name, texture] : name_and_texture) {
    tools::Material mat;
    mat.name = name;
    mat.texture_path = texture;
    const auto material = m.add_material(mat);
    const auto a = m.add_vertex({x, 0, 0}), b = m.add_vertex({x + 1, 0, 0}), c = m.add_vertex({x, 1, 0});
    m.add_face({a, b, c}, material);
    x += 2.0;
  }
  return m;
}

std::vector<std::uint8_t> png_of(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return imaging::encode_png({2, 2, std::vector<std::uint8_t>{r, g, b, 255, r, g, b, 255, r, g, b, 255, r, g, b, 255}});
}

}  // namespace

TEST(ExportImages, FilesAreNamedAfterTheirImagesAndStoredOnce) {
  const auto dir = testsupport::scratch_dir("export_images_names");
  const std::vector<std::uint8_t> red = png_of(200, 0, 0), blue = png_of(0, 0, 200);
  std::vector<tools::EmbeddedTexture> embedded;
  embedded.push_back({"a.png", red, "png", 0, 0});
  embedded.push_back({"textures/a.png", blue, "png", 0, 0});  // another image of the same name
  embedded.push_back({"", red, "png", 0, 0});                 // the first image again, unnamed
  embedded.push_back({"", blue, "png", 0, 0});
  // Raw texels (BGRA), named as the file they came from: written as PNG.
  embedded.push_back({"wood.tga", {10, 20, 30, 255}, "argb8888", 1, 1});
  tools::PolygonMesh mesh = triangles({{"red", "*0"},
                                       {"blue", "*1"},
                                       {"red again", "*2"},
                                       {"Material.001", "*3"},
                                       {"wood", "*4"},
                                       {"gone", (dir / "missing.png").string()},
                                       {"out of range", "*9"}});
  const std::filesystem::path out = dir / "model.obj";
  app::ExportImages images(out);
  images.take_textures_of(mesh, embedded);
  const auto folder = dir / "model-textures";
  auto named = [&](std::size_t m) { return std::filesystem::path(mesh.materials()[m].texture_path); };
  // materials()[0] is the default material.
  EXPECT_EQ(named(1), std::filesystem::absolute(folder / "a.png"));
  EXPECT_EQ(named(2), std::filesystem::absolute(folder / "a-2.png"));
  EXPECT_EQ(named(3), named(1)) << "the same image is one file";
  EXPECT_EQ(named(4), named(2));
  EXPECT_EQ(named(5), std::filesystem::absolute(folder / "wood.png"));
  EXPECT_EQ(mesh.materials()[6].texture_path, "") << "a missing file is left out";
  EXPECT_EQ(mesh.materials()[7].texture_path, "") << "a texture the model does not have is left out";

  images.export_with(mesh);
  EXPECT_EQ(tools::read_file(folder / "a.png"), std::string(red.begin(), red.end()));
  EXPECT_EQ(tools::read_file(folder / "a-2.png"), std::string(blue.begin(), blue.end()));
  const imaging::RgbaImage wood = imaging::read_image(folder / "wood.png");
  EXPECT_EQ(wood.at(0, 0)[0], 30);  // BGRA texels reordered
  EXPECT_EQ(wood.at(0, 0)[2], 10);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(folder)) ++files;
  EXPECT_EQ(files, 3u);
}

// An unnamed texture takes its material's name, dots and all.
TEST(ExportImages, AnUnnamedTextureTakesItsMaterialsName) {
  const auto dir = testsupport::scratch_dir("export_images_unnamed");
  tools::PolygonMesh mesh = triangles({{"Material.001", "*0"}});
  app::ExportImages images(dir / "m.glb");
  images.take_textures_of(mesh, {{"", png_of(1, 2, 3), "png", 0, 0}});
  EXPECT_EQ(std::filesystem::path(mesh.materials()[1].texture_path).filename(), "Material.001.png");
}

// STL and PLY keep no materials: the model is written, no image folder.
TEST(ExportImages, FormatsWithoutMaterialsGetNoImages) {
  const auto dir = testsupport::scratch_dir("export_images_stl");
  app::export_with_textures(triangles({{"red", "*0"}}), {{"a.png", png_of(200, 0, 0), "png", 0, 0}}, dir / "m.stl");
  EXPECT_TRUE(std::filesystem::exists(dir / "m.stl"));
  EXPECT_FALSE(std::filesystem::exists(dir / "m-textures"));
}
