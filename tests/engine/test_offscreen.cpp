// Pixels of the offscreen renderer: what must be where, and golden images.
#include "engine_test_support.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <limits>

using namespace engine;
using enginetest::channel_difference;

namespace {

constexpr glm::vec4 grey{0.5f, 0.5f, 0.5f, 1.0f};

uint8_t to_byte(float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }
std::array<uint8_t, 4> bytes(glm::vec4 c) { return {to_byte(c.r), to_byte(c.g), to_byte(c.b), to_byte(c.a)}; }
int luminance(std::array<uint8_t, 4> p) { return (299 * p[0] + 587 * p[1] + 114 * p[2]) / 1000; }

Scene plain_scene() {
  Scene scene;
  scene.grid.visible = false;
  scene.background = grey;
  return scene;
}

/// Lighting that leaves surface colours unchanged: ambient 1 from everywhere, no sun.
void flat_lighting(Scene& scene) {
  scene.lighting.light_colour = glm::vec3(0.0f);
  scene.lighting.sky_colour = glm::vec3(1.0f);
  scene.lighting.ground_colour = glm::vec3(1.0f);
}

Camera camera_for(const Scene& scene, ViewPreset preset, float aspect = 1.0f) {
  Camera camera;
  camera.set_preset(preset);
  camera.frame(scene.bounds(), aspect);
  return camera;
}

class Offscreen : public enginetest::EngineTest {
 protected:
  /// Renders and keeps a PNG of the result in the test's scratch folder for inspection.
  RgbaImage render(const Scene& scene, const Camera& camera, uint32_t width = 128, uint32_t height = 128,
                   VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_4_BIT) {
    OffscreenTarget target(context(), {.width = width, .height = height, .max_samples = samples});
    target.render(scene, camera);
    RgbaImage image = target.read_pixels();
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    write_png(testsupport::scratch_dir(std::string("offscreen-") + info->name() + "-" + std::to_string(shot_++)) /
                  "render.png",
              image);
    return image;
  }
  static std::array<uint8_t, 4> pixel_at(const RgbaImage& image, const Camera& camera, glm::vec3 world) {
    const glm::vec3 p = camera.project(world, {float(image.width), float(image.height)});
    return image.at(uint32_t(std::clamp(p.x, 0.0f, float(image.width - 1))),
                    uint32_t(std::clamp(p.y, 0.0f, float(image.height - 1))));
  }
  int shot_ = 0;
};

TEST_F(Offscreen, RedCubeOnGreyHasRedCentreAndGreyCorners) {
  GpuMesh cube(context(), make_box(glm::vec3(-1), glm::vec3(1)));
  Scene scene = plain_scene();
  scene.items.push_back({.mesh = &cube, .colour = {1, 0, 0, 1}});
  const RgbaImage image = render(scene, camera_for(scene, ViewPreset::Iso));
  ASSERT_EQ(image.width, 128u);
  const auto centre = image.at(64, 64);
  EXPECT_GT(centre[0], 60);
  EXPECT_LT(centre[1], 10);
  EXPECT_LT(centre[2], 10);
  for (auto [x, y] : {std::pair{0u, 0u}, {127u, 0u}, {0u, 127u}, {127u, 127u}})
    EXPECT_LE(channel_difference(image.at(x, y), bytes(grey)), 1) << "corner " << x << "," << y;
}

TEST_F(Offscreen, NearObjectOccludesFarOneWhateverTheDrawOrder) {
  GpuMesh near_box(context(), make_box(glm::vec3(-0.5f, -0.5f, 1.0f), glm::vec3(0.5f, 0.5f, 2.0f)));
  GpuMesh far_box(context(), make_box(glm::vec3(-2.0f, -2.0f, -3.0f), glm::vec3(2.0f, 2.0f, -2.0f)));
  for (bool near_first : {true, false}) {
    Scene scene = plain_scene();
    flat_lighting(scene);
    const DrawItem near_item{.mesh = &near_box, .colour = {1, 0, 0, 1}};
    const DrawItem far_item{.mesh = &far_box, .colour = {0, 0, 1, 1}};
    scene.items = near_first ? std::vector{near_item, far_item} : std::vector{far_item, near_item};
    const Camera camera = camera_for(scene, ViewPreset::Front);
    const RgbaImage image = render(scene, camera);
    const auto centre = pixel_at(image, camera, {0.0f, 0.0f, 2.0f});
    EXPECT_GT(centre[0], 240) << "near_first=" << near_first;
    EXPECT_LT(centre[2], 15) << "near_first=" << near_first;
    const auto beside = pixel_at(image, camera, {1.5f, 1.5f, -2.0f});  // only the far box is there
    EXPECT_GT(beside[2], 240) << "near_first=" << near_first;
    EXPECT_LT(beside[0], 15) << "near_first=" << near_first;
  }
}

TEST_F(Offscreen, FaceTowardsTheLightIsBrighter) {
  GpuMesh cube(context(), make_box(glm::vec3(-1), glm::vec3(1)));
  Scene scene = plain_scene();
  scene.items.push_back({.mesh = &cube, .colour = {1, 1, 1, 1}});
  const Camera camera = camera_for(scene, ViewPreset::Iso);
  const glm::vec3 x_face{1.0f, 0.0f, 0.0f}, z_face{0.0f, 0.0f, 1.0f};

  scene.lighting.direction_to_light = {1.0f, 0.1f, 0.0f};
  RgbaImage image = render(scene, camera);
  EXPECT_GT(luminance(pixel_at(image, camera, x_face)), luminance(pixel_at(image, camera, z_face)) + 40);

  scene.lighting.direction_to_light = {0.0f, 0.1f, 1.0f};
  image = render(scene, camera);
  EXPECT_GT(luminance(pixel_at(image, camera, z_face)), luminance(pixel_at(image, camera, x_face)) + 40);
}

TEST_F(Offscreen, HemisphereAmbientLightsTopFromSkyAndBottomFromGround) {
  GpuMesh cube(context(), make_box(glm::vec3(-1), glm::vec3(1)));
  Scene scene = plain_scene();
  scene.items.push_back({.mesh = &cube, .colour = {1, 1, 1, 1}});
  scene.lighting.light_colour = glm::vec3(0.0f);
  scene.lighting.sky_colour = {0.0f, 0.0f, 1.0f};
  scene.lighting.ground_colour = {1.0f, 0.0f, 0.0f};
  Camera top = camera_for(scene, ViewPreset::Top);
  auto p = pixel_at(render(scene, top), top, {0.0f, 1.0f, 0.0f});
  EXPECT_GT(p[2], 240);
  EXPECT_LT(p[0], 15);
  Camera bottom = camera_for(scene, ViewPreset::Bottom);
  p = pixel_at(render(scene, bottom), bottom, {0.0f, -1.0f, 0.0f});
  EXPECT_GT(p[0], 240);
  EXPECT_LT(p[2], 15);
}

TEST_F(Offscreen, LinesAndPointsAppearWhereProjected) {
  Scene scene = plain_scene();
  scene.lines = {{{-1.0f, 0.5f, 0.0f}, {0, 1, 0, 1}}, {{1.0f, 0.5f, 0.0f}, {0, 1, 0, 1}}};
  scene.points = {{{0.0f, -0.5f, 0.0f}, {1, 1, 0, 1}}};
  scene.line_width = 3.0f;
  scene.point_size = 9.0f;
  Camera camera;
  camera.set_preset(ViewPreset::Front);
  camera.frame(Bounds{{-1.2f, -1.2f, -0.1f}, {1.2f, 1.2f, 0.1f}}, 1.0f);
  const RgbaImage image = render(scene, camera);
  for (float x : {-0.8f, -0.3f, 0.0f, 0.4f, 0.8f}) {
    const auto p = pixel_at(image, camera, {x, 0.5f, 0.0f});
    EXPECT_GT(p[1], 200) << "line at x=" << x;
    EXPECT_LT(p[0], 40) << "line at x=" << x;
  }
  const auto off_line = pixel_at(image, camera, {0.0f, 0.2f, 0.0f});
  EXPECT_LE(channel_difference(off_line, bytes(grey)), 1);
  const auto point = pixel_at(image, camera, {0.0f, -0.5f, 0.0f});
  EXPECT_GT(point[0], 200);
  EXPECT_GT(point[1], 200);
  EXPECT_LT(point[2], 40);
}

TEST_F(Offscreen, LinesBehindGeometryAreHiddenUnlessOnTop) {
  GpuMesh wall(context(), make_box(glm::vec3(-1.0f, -1.0f, 0.0f), glm::vec3(1.0f, 1.0f, 0.2f)));
  Scene scene = plain_scene();
  flat_lighting(scene);
  scene.items.push_back({.mesh = &wall, .colour = {0, 0, 1, 1}});
  scene.lines = {{{-2.0f, 0.0f, -1.0f}, {0, 1, 0, 1}}, {{2.0f, 0.0f, -1.0f}, {0, 1, 0, 1}}};
  scene.line_width = 3.0f;
  const Camera camera = camera_for(scene, ViewPreset::Front);
  auto p = pixel_at(render(scene, camera), camera, {0.0f, 0.0f, -1.0f});
  EXPECT_GT(p[2], 240) << "line behind the wall must be hidden";
  scene.lines_on_top = true;
  p = pixel_at(render(scene, camera), camera, {0.0f, 0.0f, -1.0f});
  EXPECT_GT(p[1], 200) << "lines_on_top draws over the wall";
}

TEST_F(Offscreen, WireframeOverlayDrawsEdgesButNotFaceInteriors) {
  GpuMesh cube(context(), make_box(glm::vec3(-1), glm::vec3(1)));
  Scene scene = plain_scene();
  flat_lighting(scene);
  scene.items.push_back({.mesh = &cube, .colour = {1, 0, 0, 1}, .wireframe = true, .wireframe_colour = {0, 0, 0, 1}});
  const Camera camera = camera_for(scene, ViewPreset::Iso);
  const RgbaImage image = render(scene, camera, 256, 256);
  // Edge between the top and the front face, and the vertical front-right edge.
  for (glm::vec3 edge : {glm::vec3(0.0f, 1.0f, 1.0f), glm::vec3(1.0f, 0.0f, 1.0f)})
    EXPECT_LT(luminance(pixel_at(image, camera, edge)), 60) << edge.x << "," << edge.y << "," << edge.z;
  // The box's edge list has no triangulation diagonals: face centres stay red.
  const auto face = pixel_at(image, camera, {0.0f, 0.0f, 1.0f});
  EXPECT_GT(face[0], 240);
}

TEST_F(Offscreen, WireframeWithoutEdgeListUsesTriangleEdges) {
  MeshData data = make_box(glm::vec3(-1), glm::vec3(1));
  data.edge_indices.clear();
  GpuMesh cube(context(), data);
  Scene scene = plain_scene();
  flat_lighting(scene);
  scene.items.push_back({.mesh = &cube, .colour = {1, 0, 0, 1}, .wireframe = true, .wireframe_colour = {0, 0, 0, 1}});
  const Camera camera = camera_for(scene, ViewPreset::Front);
  const RgbaImage image = render(scene, camera, 256, 256);
  // make_box splits each face along its 0-2 diagonal, which passes through the face centre.
  EXPECT_LT(luminance(pixel_at(image, camera, {0.0f, 0.0f, 1.0f})), 60);
  EXPECT_GT(pixel_at(image, camera, {0.5f, -0.3f, 1.0f})[0], 240);
}

TEST_F(Offscreen, MsaaResolveProducesIntermediateEdgeValues) {
  GpuMesh cube(context(), make_box(glm::vec3(-1), glm::vec3(1)));
  Scene scene = plain_scene();
  flat_lighting(scene);
  scene.background = {0, 0, 0, 1};
  scene.items.push_back({.mesh = &cube, .colour = {1, 1, 1, 1}});
  Camera camera = camera_for(scene, ViewPreset::Front);
  camera.orbit(0.0f, 0.0f);
  camera.yaw = 0.3f;  // slanted edges
  auto count_intermediate = [](const RgbaImage& image) {
    int n = 0;
    for (uint32_t y = 0; y < image.height; ++y)
      for (uint32_t x = 0; x < image.width; ++x)
        if (image.at(x, y)[0] > 20 && image.at(x, y)[0] < 235) ++n;
    return n;
  };
  if (context().device_info().max_msaa_samples == VK_SAMPLE_COUNT_1_BIT) GTEST_SKIP() << "device has no MSAA";
  const int with_msaa = count_intermediate(render(scene, camera, 128, 128, VK_SAMPLE_COUNT_4_BIT));
  const int without = count_intermediate(render(scene, camera, 128, 128, VK_SAMPLE_COUNT_1_BIT));
  EXPECT_GT(with_msaa, 100);
  EXPECT_EQ(without, 0);
}

TEST_F(Offscreen, FramingPutsTheBoundsInsideTheImageForEveryPreset) {
  GpuMesh box(context(), make_box(glm::vec3(3.0f, 0.0f, -2.0f), glm::vec3(7.0f, 1.5f, 0.0f)));
  Scene scene = plain_scene();
  scene.items.push_back({.mesh = &box, .colour = {1, 0, 0, 1}});
  for (ViewPreset preset : {ViewPreset::Iso, ViewPreset::Front, ViewPreset::Back, ViewPreset::Left, ViewPreset::Right,
                            ViewPreset::Top}) {
    for (bool ortho : {false, true}) {
      const uint32_t w = 160, h = 96;
      Camera camera;
      camera.orthographic = ortho;
      camera.set_preset(preset);
      camera.frame(scene.bounds(), float(w) / float(h));
      const RgbaImage image = render(scene, camera, w, h);
      int object_pixels = 0, border_object_pixels = 0;
      for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
          if (channel_difference(image.at(x, y), bytes(grey)) <= 2) continue;
          ++object_pixels;
          if (x == 0 || y == 0 || x == w - 1 || y == h - 1) ++border_object_pixels;
        }
      EXPECT_EQ(border_object_pixels, 0) << "preset " << int(preset) << " ortho " << ortho;
      EXPECT_GT(object_pixels, int(w * h) / 20) << "preset " << int(preset) << " ortho " << ortho;
    }
  }
}

TEST_F(Offscreen, TextureAndVertexColoursModulateTheItemColour) {
  // Left half white, right half black.
  std::vector<uint8_t> rgba(8 * 8 * 4);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x)
      for (int c = 0; c < 4; ++c) rgba[(y * 8 + x) * 4 + c] = (x < 4 || c == 3) ? 255 : 0;
  Texture texture(context(), 8, 8, rgba, {.repeat = false});
  MeshData data = make_box(glm::vec3(-1), glm::vec3(1), {0, 1, 0, 1});  // green vertices
  GpuMesh cube(context(), data);
  Scene scene = plain_scene();
  flat_lighting(scene);
  scene.items.push_back({.mesh = &cube, .colour = {1, 1, 1, 1}, .texture = &texture});
  const Camera camera = camera_for(scene, ViewPreset::Front);
  const RgbaImage image = render(scene, camera);
  const auto left = pixel_at(image, camera, {-0.6f, 0.0f, 1.0f});
  const auto right = pixel_at(image, camera, {0.6f, 0.0f, 1.0f});
  EXPECT_GT(left[1], 240);
  EXPECT_LT(left[0], 15);
  EXPECT_LT(luminance(right), 15);
}

TEST_F(Offscreen, MipmappedPatternsAverageOutInsteadOfAliasing) {
  // A one-texel checkerboard, 4 to 5 texels to a pixel: sampled at one level
  // it breaks into moire; from the mip chain it is an even grey.
  constexpr uint32_t n = 512;
  std::vector<uint8_t> rgba(std::size_t(n) * n * 4);
  for (uint32_t y = 0; y < n; ++y)
    for (uint32_t x = 0; x < n; ++x)
      for (int c = 0; c < 4; ++c) rgba[(std::size_t(y) * n + x) * 4 + c] = ((x + y) % 2 || c == 3) ? 255 : 0;
  GpuMesh cube(context(), make_box(glm::vec3(-1), glm::vec3(1)));
  auto face_statistics = [&](const TextureOptions& options) {
    Texture texture(context(), n, n, rgba, options);
    Scene scene = plain_scene();
    flat_lighting(scene);
    scene.items.push_back({.mesh = &cube, .colour = {1, 1, 1, 1}, .texture = &texture});
    const Camera camera = camera_for(scene, ViewPreset::Front);
    const RgbaImage image = render(scene, camera);
    // The middle of the front face.
    const glm::vec2 size(float(image.width), float(image.height));
    const glm::vec3 a = camera.project({-0.5f, -0.5f, 1.0f}, size), b = camera.project({0.5f, 0.5f, 1.0f}, size);
    double sum = 0.0, sum2 = 0.0;
    int count = 0;
    for (auto y = uint32_t(std::min(a.y, b.y)); y <= uint32_t(std::max(a.y, b.y)); ++y)
      for (auto x = uint32_t(std::min(a.x, b.x)); x <= uint32_t(std::max(a.x, b.x)); ++x) {
        const double l = luminance(image.at(x, y));
        sum += l, sum2 += l * l, ++count;
      }
    const double mean = sum / count;
    return std::pair{mean, std::sqrt(std::max(0.0, sum2 / count - mean * mean))};
  };
  const auto [mip_mean, mip_spread] = face_statistics({.mipmaps = true});
  const auto [plain_mean, plain_spread] = face_statistics({.mipmaps = false});
  EXPECT_NEAR(mip_mean, 127.5, 20.0);
  EXPECT_LT(mip_spread, 10.0);
  EXPECT_GT(plain_spread, 2.0 * mip_spread + 5.0) << "the test pattern should alias without mipmaps";
}

TEST_F(Offscreen, GridIsDrawnOnTheGroundOnlyWhenEnabled) {
  Scene scene = plain_scene();
  scene.grid.visible = true;
  Camera camera;
  camera.set_preset(ViewPreset::Iso);
  camera.frame(Bounds{glm::vec3(-5.0f, 0.0f, -5.0f), glm::vec3(5.0f, 0.0f, 5.0f)}, 1.0f);
  camera.pitch = 0.3f;  // low enough to see the horizon
  auto differing = [](const RgbaImage& image, uint32_t y0, uint32_t y1) {
    int n = 0;
    for (uint32_t y = y0; y < y1; ++y)
      for (uint32_t x = 0; x < image.width; ++x)
        if (channel_difference(image.at(x, y), bytes(grey)) > 3) ++n;
    return n;
  };
  RgbaImage image = render(scene, camera);
  EXPECT_GT(differing(image, 64, 128), 150) << "grid lines below the horizon";
  EXPECT_EQ(differing(image, 0, 10), 0) << "nothing in the sky";
  scene.grid.visible = false;
  image = render(scene, camera);
  EXPECT_EQ(differing(image, 0, 128), 0);
}

TEST_F(Offscreen, GoldenIsoScene) {
  GpuMesh cube(context(), make_box(glm::vec3(-1.0f, 0.0f, -1.0f), glm::vec3(1.0f, 2.0f, 1.0f)));
  GpuMesh sphere(context(), make_sphere(glm::vec3(0.0f), 0.8f, 16, 24));
  Scene scene;
  scene.items.push_back({.mesh = &cube, .colour = {0.9f, 0.4f, 0.3f, 1}, .wireframe = true});
  scene.items.push_back(
      {.mesh = &sphere, .model = glm::translate(glm::mat4(1.0f), {2.2f, 0.8f, 0.5f}), .colour = {0.3f, 0.6f, 0.9f, 1}});
  scene.lines = {{{-1.5f, 2.5f, 0.0f}, {1, 1, 0, 1}}, {{3.0f, 2.5f, 0.0f}, {1, 1, 0, 1}}};
  scene.points = {{{3.0f, 2.5f, 0.0f}, {1, 0.5f, 0, 1}}};
  Camera camera = camera_for(scene, ViewPreset::Iso);
  const RgbaImage image = render(scene, camera);
  enginetest::expect_matches_golden(image, "iso_scene");
  // The small features, each where it projects: the comparison's budget is
  // about the whole image, these are about themselves.
  const auto point = pixel_at(image, camera, {3.0f, 2.5f, 0.0f});
  EXPECT_GT(point[0], 200) << "the orange point";
  EXPECT_NEAR(point[1], 128, 40) << "the orange point";
  EXPECT_LT(point[2], 60) << "the orange point";
  const auto line = pixel_at(image, camera, {0.0f, 2.5f, 0.0f});
  EXPECT_GT(line[0], 200) << "the yellow line";
  EXPECT_GT(line[1], 200) << "the yellow line";
  EXPECT_LT(line[2], 60) << "the yellow line";
}

TEST_F(Offscreen, GoldenOrthoTopTextured) {
  std::vector<uint8_t> rgba(16 * 16 * 4);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      const bool dark = ((x / 4) + (y / 4)) % 2;
      uint8_t* p = &rgba[(y * 16 + x) * 4];
      p[0] = dark ? 40 : 230;
      p[1] = dark ? 60 : 220;
      p[2] = dark ? 90 : 200;
      p[3] = 255;
    }
  Texture texture(context(), 16, 16, rgba);
  GpuMesh slab(context(), make_box(glm::vec3(-2.0f, 0.0f, -1.0f), glm::vec3(2.0f, 0.3f, 1.0f)));
  Scene scene;
  scene.items.push_back({.mesh = &slab, .colour = {1, 1, 1, 1}, .texture = &texture});
  Camera camera;
  camera.orthographic = true;
  camera.set_preset(ViewPreset::Top);
  camera.frame(scene.bounds(), 1.0f);
  enginetest::expect_matches_golden(render(scene, camera), "ortho_top_textured");
}

TEST_F(Offscreen, BadSizesAndEarlyReadbackAreClearErrors) {
  EXPECT_THROW(OffscreenTarget(context(), {.width = 0, .height = 10}), std::invalid_argument);
  EXPECT_THROW(OffscreenTarget(context(), {.width = 10, .height = 100000}), std::invalid_argument);
  OffscreenTarget target(context(), {.width = 8, .height = 8});
  EXPECT_THROW(target.read_pixels(), std::logic_error);
  EXPECT_THROW(target.save_png("/nonexistent-folder/x.png"), std::logic_error);
}

TEST_F(Offscreen, SavePngWritesAReadableFileAndNamesBadPaths) {
  Scene scene = plain_scene();
  OffscreenTarget target(context(), {.width = 32, .height = 16});
  target.render(scene, Camera{});
  const auto dir = testsupport::scratch_dir("offscreen-save-png");
  target.save_png(dir / "out.png");
  const RgbaImage back = read_image(dir / "out.png");
  EXPECT_EQ(back.width, 32u);
  EXPECT_EQ(back.height, 16u);
  EXPECT_LE(channel_difference(back.at(5, 5), bytes(grey)), 1);
  try {
    target.save_png("/nonexistent-folder/x.png");
    ADD_FAILURE() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/x.png"), std::string::npos);
  }
}

}  // namespace

namespace {

class OffscreenRobustness : public enginetest::EngineTest {};

TEST_F(OffscreenRobustness, SingularOrNanModelMatricesAreSkippedNotDrawn) {
  GpuMesh cube(context(), make_box(glm::vec3(-1), glm::vec3(1)));
  Scene scene = plain_scene();
  scene.items.push_back({.mesh = &cube, .model = glm::mat4(0.0f), .colour = {1, 0, 0, 1}, .wireframe = true});
  glm::mat4 nan_matrix(1.0f);
  nan_matrix[3][0] = std::nanf("");
  scene.items.push_back({.mesh = &cube, .model = nan_matrix, .colour = {0, 1, 0, 1}});
  scene.items.push_back({.mesh = nullptr});
  Camera camera;
  camera.frame(Bounds{glm::vec3(-1), glm::vec3(1)}, 1.0f);
  OffscreenTarget target(context(), {.width = 64, .height = 64});
  target.render(scene, camera);
  const RgbaImage image = target.read_pixels();
  for (uint32_t y = 0; y < 64; y += 7)
    for (uint32_t x = 0; x < 64; x += 7) EXPECT_LE(channel_difference(image.at(x, y), bytes(grey)), 1);
}

// The renderer itself refuses every non-finite matrix entry (what a GPU draws
// from NaN positions is undefined: lavapipe happens to drop them), and the
// scene's bounds leave such items out.
TEST_F(OffscreenRobustness, AnyNonFiniteMatrixEntryMakesAnItemUndrawable) {
  GpuMesh cube(context(), make_box(glm::vec3(-1), glm::vec3(1)));
  const DrawItem regular{.mesh = &cube, .model = glm::mat4(1.0f)};
  EXPECT_TRUE(drawable(regular));
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      for (float bad : {std::nanf(""), std::numeric_limits<float>::infinity()}) {
        DrawItem item = regular;
        item.model[c][r] = bad;
        EXPECT_FALSE(drawable(item)) << "entry [" << c << "][" << r << "] = " << bad;
      }
  Scene scene = plain_scene();
  // Moved far away, with a NaN in the projective row the 3x3 part and the
  // bounds' affine transform do not read.
  glm::mat4 far_nan = glm::translate(glm::mat4(1.0f), glm::vec3(100.0f, 0.0f, 0.0f));
  far_nan[0][3] = std::nanf("");
  scene.items.push_back(regular);
  scene.items.push_back({.mesh = &cube, .model = far_nan});
  const Bounds b = scene.bounds();
  EXPECT_EQ(b.min, glm::vec3(-1));
  EXPECT_EQ(b.max, glm::vec3(1)) << "the non-finite item widened the bounds";
}

}  // namespace
