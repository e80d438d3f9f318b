// The collage render styles: back-to-front per element and depth-darkening. Pixels are
// checked in regions computed from the geometry (orthographic front views, flat lighting,
// so every surface shows its own colour), against a CPU model of the depth-darkening
// formula on the analytic depth, and against golden images whose tolerance is derived from
// the number of pixels the least visible element changes.
#include "engine_test_support.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <functional>

using namespace engine;

namespace {

constexpr glm::vec4 grey{0.5f, 0.5f, 0.5f, 1.0f};
constexpr glm::vec4 red{1.0f, 0.0f, 0.0f, 1.0f};
constexpr glm::vec4 blue{0.0f, 0.0f, 1.0f, 1.0f};
constexpr glm::vec4 green{0.0f, 1.0f, 0.0f, 1.0f};
constexpr glm::vec4 yellow{1.0f, 1.0f, 0.0f, 1.0f};

Scene flat_scene() {
  Scene scene;
  scene.grid.visible = false;
  scene.background = grey;
  // Ambient 1 from everywhere, no sun: surfaces show their colour unchanged.
  scene.lighting.light_colour = glm::vec3(0.0f);
  scene.lighting.sky_colour = glm::vec3(1.0f);
  scene.lighting.ground_colour = glm::vec3(1.0f);
  return scene;
}

Camera front_ortho(const Scene& scene) {
  Camera camera;
  camera.orthographic = true;
  camera.set_preset(ViewPreset::Front);  // looks along -z: world x right, world y up
  camera.frame(scene.bounds(), 1.0f);
  return camera;
}

/// A rectangle in world x/y on a front view.
struct Region {
  glm::vec2 min, max;
};

glm::vec3 mean_in(const RgbaImage& image, const Camera& camera, Region r) {
  const glm::vec2 viewport{float(image.width), float(image.height)};
  const glm::vec3 a = camera.project({r.min.x, r.max.y, 0.0f}, viewport);  // top-left on screen
  const glm::vec3 b = camera.project({r.max.x, r.min.y, 0.0f}, viewport);
  glm::dvec3 sum(0.0);
  int n = 0;
  for (uint32_t y = 0; y < image.height; ++y)
    for (uint32_t x = 0; x < image.width; ++x) {
      const float cx = float(x) + 0.5f, cy = float(y) + 0.5f;
      if (cx < a.x || cx > b.x || cy < a.y || cy > b.y) continue;
      const auto p = image.at(x, y);
      sum += glm::dvec3(p[0], p[1], p[2]);
      ++n;
    }
  EXPECT_GT(n, 10) << "region too small to measure: " << r.min.x << "," << r.min.y << " " << r.max.x << "," << r.max.y
                   << " pixels " << a.x << "," << a.y << " " << b.x << "," << b.y;
  return n ? glm::vec3(sum / double(n)) : glm::vec3(0.0f);
}

/// Mean colour of `r` is `expected` (0..1) within 3 levels in every channel.
void expect_region(const RgbaImage& image, const Camera& camera, Region r, glm::vec4 expected, const std::string& what) {
  const glm::vec3 m = mean_in(image, camera, r);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(m[c], expected[c] * 255.0f, 3.0f) << what << " channel " << c;
}

int count_differing(const RgbaImage& a, const RgbaImage& b, int tolerance) {
  int n = 0;
  for (uint32_t y = 0; y < a.height; ++y)
    for (uint32_t x = 0; x < a.width; ++x) n += enginetest::channel_difference(a.at(x, y), b.at(x, y)) > tolerance;
  return n;
}

class RenderStyles : public enginetest::EngineTest {
 protected:
  RgbaImage render(const Scene& scene, const Camera& camera, const RenderOptions& options,
                   VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_4_BIT, uint32_t size = 128) {
    OffscreenTarget target(context(), {.width = size, .height = size, .max_samples = samples});
    target.render(scene, camera, options);
    RgbaImage image = target.read_pixels();
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    write_png(testsupport::scratch_dir(std::string("styles-") + info->name() + "-" + std::to_string(shot_++)) /
                  (std::string(to_string(options.style)) + ".png"),
              image);
    return image;
  }
  int shot_ = 0;
};

TEST(RenderStyleNames, ParseWhatToStringWritesAndNothingElse) {
  for (RenderStyle s : {RenderStyle::standard, RenderStyle::back_to_front, RenderStyle::depth_darkening})
    EXPECT_EQ(parse_render_style(to_string(s)), s);
  EXPECT_EQ(to_string(RenderStyle::back_to_front), "back-to-front");
  for (const char* bad : {"", "Standard", "back_to_front", "depth", "standard "})
    EXPECT_FALSE(parse_render_style(bad).has_value()) << bad;
}

// Elements are ordered by their nearest vertex along the view direction, the items of one
// element together, undrawn items left out.
TEST_F(RenderStyles, ElementsAreOrderedByTheirNearestVertexFarthestFirst) {
  GpuMesh cube(context(), make_box(glm::vec3(-0.5f), glm::vec3(0.5f)));
  GpuMesh bar(context(), make_box(glm::vec3(-3.0f, -0.1f, -0.1f), glm::vec3(3.0f, 0.1f, 0.1f)));
  Scene scene = flat_scene();
  const glm::mat4 bar_model = glm::rotate(glm::translate(glm::mat4(1.0f), {0, 0, -2}), glm::radians(30.0f), {0, 1, 0});
  scene.items.push_back({.mesh = &cube, .element = 5});
  scene.items.push_back({.mesh = &bar, .model = bar_model, .element = 9});
  scene.items.push_back({.mesh = &cube, .model = glm::translate(glm::mat4(1.0f), {4, 0, -6}), .element = 5});
  scene.items.push_back({.mesh = &cube, .visible = false, .element = 7});
  Camera camera;
  camera.set_preset(ViewPreset::Front);
  camera.frame(scene.bounds(), 1.0f);
  const auto order = elements_back_to_front(scene, camera);
  ASSERT_EQ(order.size(), 2u);
  // The bar's nearest vertex: its end at x = -3, turned towards +z by 30 degrees.
  const float bar_front_z = -2.0f + 3.0f * std::sin(glm::radians(30.0f)) + 0.1f * std::cos(glm::radians(30.0f));
  const float eye_z = camera.eye().z;
  EXPECT_EQ(order[0].element, 9u);
  EXPECT_NEAR(order[0].nearest, eye_z - bar_front_z, 1e-3f);
  EXPECT_EQ(order[1].element, 5u);
  EXPECT_NEAR(order[1].nearest, eye_z - 0.5f, 1e-3f);
  EXPECT_EQ(order[1].items, (std::vector<std::size_t>{0, 2}));
}

// Vertices, not bounding boxes: seen diagonally, a ball's box corner is nearer than a small
// cube that is in front of the ball itself; the cube must still be drawn last.
TEST_F(RenderStyles, ElementOrderUsesTheSurfaceNotTheBoundingBox) {
  GpuMesh ball(context(), make_sphere(glm::vec3(0.0f), 1.0f, 48, 96));
  GpuMesh cube(context(), make_box(glm::vec3(-0.05f), glm::vec3(0.05f)));
  Camera camera;
  camera.set_preset(ViewPreset::Iso);
  camera.target = glm::vec3(0.0f);
  camera.distance = 10.0f;
  const glm::vec3 f = camera.forward();
  const float l1 = std::abs(f.x) + std::abs(f.y) + std::abs(f.z);  // nearest box corner of a unit half-size box
  const float ball_near = glm::dot(-camera.eye(), f) - 1.0f;
  // The cube's nearest point 0.3 in front of the ball's surface, yet behind the ball's box corner.
  const glm::vec3 cube_centre = -f * (1.3f - 0.05f * l1) + camera.right() * 3.0f;
  ASSERT_GT(ball_near - 0.3f, glm::dot(-camera.eye(), f) - l1) << "the box corner must be nearer than the cube";
  Scene scene = flat_scene();
  scene.items.push_back({.mesh = &cube, .model = glm::translate(glm::mat4(1.0f), cube_centre), .element = 1});
  scene.items.push_back({.mesh = &ball, .element = 2});
  const auto order = elements_back_to_front(scene, camera);
  ASSERT_EQ(order.size(), 2u);
  EXPECT_EQ(order[0].element, 2u);
  EXPECT_NEAR(order[0].nearest, ball_near, 0.01f);
  EXPECT_NEAR(order[1].nearest, ball_near - 0.3f, 1e-3f);
}

// A slab (blue) and a cube turned 45 degrees about y (red) that pierces it: the cube's front
// edge sticks out 0.5 in front of the slab, its flanks are inside. Standard shows red only
// where the wedge is in front (|x| < 0.5); back-to-front draws the cube, the nearer element,
// last and whole, so red covers its full footprint (|x| < 1) although the slab is nearer
// there.
TEST_F(RenderStyles, BackToFrontDrawsTheNearerElementWholeOverAnIntersectedOne) {
  GpuMesh slab(context(), make_box(glm::vec3(-2.0f, -2.0f, -1.0f), glm::vec3(2.0f, 2.0f, 0.0f)));
  const float h = std::sqrt(0.5f);  // half size; half diagonal = 1
  GpuMesh cube(context(), make_box(glm::vec3(-h), glm::vec3(h)));
  Scene scene = flat_scene();
  scene.items.push_back({.mesh = &slab, .colour = blue, .element = 1});
  scene.items.push_back({.mesh = &cube,
                         .model = glm::rotate(glm::translate(glm::mat4(1.0f), {0, 0, -0.5f}), glm::radians(45.0f), {0, 1, 0}),
                         .colour = red,
                         .element = 2});
  const Camera camera = front_ortho(scene);
  const Region wedge{{-0.35f, -0.5f}, {0.35f, 0.5f}};
  const Region left_flank{{-0.9f, -0.5f}, {-0.65f, 0.5f}}, right_flank{{0.65f, -0.5f}, {0.9f, 0.5f}};
  const Region slab_only{{1.2f, -1.5f}, {1.8f, 1.5f}}, background{{2.3f, -1.5f}, {2.6f, 1.5f}};
  for (VkSampleCountFlagBits samples : {VK_SAMPLE_COUNT_4_BIT, VK_SAMPLE_COUNT_1_BIT}) {
    SCOPED_TRACE("samples " + std::to_string(int(samples)));
    const RgbaImage standard = render(scene, camera, {}, samples);
    const RgbaImage painted = render(scene, camera, {.style = RenderStyle::back_to_front}, samples);
    for (const RgbaImage* image : {&standard, &painted}) {
      const bool b2f = image == &painted;
      expect_region(*image, camera, wedge, red, b2f ? "b2f wedge" : "standard wedge");
      expect_region(*image, camera, left_flank, b2f ? red : blue, b2f ? "b2f left flank" : "standard left flank");
      expect_region(*image, camera, right_flank, b2f ? red : blue, b2f ? "b2f right flank" : "standard right flank");
      expect_region(*image, camera, slab_only, blue, "slab");
      expect_region(*image, camera, background, grey, "background");
    }
  }
  // One element: the two are drawn together with the depth test, as in standard.
  scene.items[1].element = 1;
  const RgbaImage one_element = render(scene, camera, {.style = RenderStyle::back_to_front});
  expect_region(one_element, camera, left_flank, blue, "single element flank");
  expect_region(one_element, camera, wedge, red, "single element wedge");
}

// Element C (drawn after the slab, being nearer) is two boxes: a small green one in front,
// listed first, and a wide yellow plate behind it, inside the slab. Within C the depth test
// holds (green wins in the middle although yellow is drawn after it); between C and the slab
// it does not (yellow shows around green although the slab's face is nearer there).
TEST_F(RenderStyles, BackToFrontKeepsTheDepthTestWithinAnElement) {
  GpuMesh slab(context(), make_box(glm::vec3(-2.0f, -2.0f, -1.0f), glm::vec3(2.0f, 2.0f, 0.0f)));
  GpuMesh front(context(), make_box(glm::vec3(-0.5f, -0.5f, -0.8f), glm::vec3(0.5f, 0.5f, 0.3f)));
  GpuMesh plate(context(), make_box(glm::vec3(-1.0f, -1.0f, -0.9f), glm::vec3(1.0f, 1.0f, -0.85f)));
  Scene scene = flat_scene();
  scene.items.push_back({.mesh = &slab, .colour = blue, .element = 1});
  scene.items.push_back({.mesh = &front, .colour = green, .element = 2});
  scene.items.push_back({.mesh = &plate, .colour = yellow, .element = 2});
  const Camera camera = front_ortho(scene);
  const Region middle{{-0.4f, -0.4f}, {0.4f, 0.4f}}, ring{{0.6f, -0.4f}, {0.9f, 0.4f}};
  for (VkSampleCountFlagBits samples : {VK_SAMPLE_COUNT_4_BIT, VK_SAMPLE_COUNT_1_BIT}) {
    SCOPED_TRACE("samples " + std::to_string(int(samples)));
    const RgbaImage standard = render(scene, camera, {}, samples);
    expect_region(standard, camera, middle, green, "standard middle");
    expect_region(standard, camera, ring, blue, "standard ring");
    const RgbaImage painted = render(scene, camera, {.style = RenderStyle::back_to_front}, samples);
    expect_region(painted, camera, middle, green, "b2f middle");
    expect_region(painted, camera, ring, yellow, "b2f ring");
  }
}

// Lines and points go on top of every element in back-to-front (no depth relates them to
// the elements any more); the grid goes under all of them.
TEST_F(RenderStyles, BackToFrontDrawsLinesOnTopAndTheGridUnderneath) {
  GpuMesh slab(context(), make_box(glm::vec3(-2.0f, -2.0f, -1.0f), glm::vec3(2.0f, 2.0f, 0.0f)));
  Scene scene = flat_scene();
  scene.items.push_back({.mesh = &slab, .colour = blue});
  scene.lines = {{{-1.5f, 0.0f, -3.0f}, {1, 1, 0, 1}}, {{1.5f, 0.0f, -3.0f}, {1, 1, 0, 1}}};  // behind the slab
  scene.line_width = 3.0f;
  const Camera camera = front_ortho(scene);
  const RgbaImage standard = render(scene, camera, {});
  const RgbaImage painted = render(scene, camera, {.style = RenderStyle::back_to_front});
  const glm::vec2 viewport{128.0f, 128.0f};
  const float px = glm::length(camera.ray_from_pixel({1.0f, 0.0f}, viewport).origin -
                               camera.ray_from_pixel({0.0f, 0.0f}, viewport).origin);
  const Region on_line{{-1.0f, -px}, {1.0f, px}};  // the 3-pixel line's middle rows
  EXPECT_LT(mean_in(standard, camera, on_line).g, 20.0f) << "hidden behind the slab in standard";
  EXPECT_GT(mean_in(painted, camera, on_line).g, 120.0f) << "on top in back-to-front";
}

/// Front view of a 0.1 m thick wall (z -1..-0.9, grey) and a box in front of it
/// (z 0..1, orange), both facing the camera, so depth is piecewise constant.
struct WallAndBox {
  static constexpr glm::vec4 wall_colour{0.8f, 0.8f, 0.8f, 1.0f};
  static constexpr glm::vec4 box_colour{0.9f, 0.6f, 0.3f, 1.0f};
  static constexpr float half = 0.8f;  // of the box's front face
  GpuMesh wall, box;
  Scene scene = flat_scene();
  explicit WallAndBox(const Context& context)
      : wall(context, make_box(glm::vec3(-2.0f, -2.0f, -1.0f), glm::vec3(2.0f, 2.0f, -0.9f))),
        box(context, make_box(glm::vec3(-half, -half, 0.0f), glm::vec3(half, half, 1.0f))) {
    scene.items.push_back({.mesh = &wall, .colour = wall_colour, .element = 0});
    scene.items.push_back({.mesh = &box, .colour = box_colour, .element = 1});
  }
  /// Depth scaled as the style does (0 at the scene's nearest, z = 1; 1 at its farthest, z =
  /// -1, and for the background) at a world x/y on the front view.
  static float depth_at(glm::vec2 p) {
    if (std::abs(p.x) < half && std::abs(p.y) < half) return 0.0f;
    if (std::abs(p.x) < 2.0f && std::abs(p.y) < 2.0f) return (1.0f - -0.9f) / 2.0f;
    return 1.0f;
  }
};

/// Where in a pixel the style takes its depth: the centre, or with 4x MSAA sample 0, which it
/// resolves (the standard sample position; lavapipe and most devices use it).
glm::vec2 depth_sample_position(VkSampleCountFlagBits samples) {
  return samples == VK_SAMPLE_COUNT_4_BIT ? glm::vec2(0.375f, 0.125f) : glm::vec2(0.5f);
}

/// The darkening factor the style should apply at each pixel: Luft et al.'s formula on the
/// analytic depth, with the same truncated, clamped-to-edge Gaussian.
std::vector<float> expected_factors(const Camera& camera, uint32_t size, const DepthDarkeningSettings& s,
                                    glm::vec2 at) {
  const glm::vec2 viewport{float(size), float(size)};
  std::vector<float> depth(size * size), rows(size * size), factor(size * size);
  for (uint32_t y = 0; y < size; ++y)
    for (uint32_t x = 0; x < size; ++x)
      depth[y * size + x] = WallAndBox::depth_at(glm::vec2(camera.ray_from_pixel(glm::vec2(x, y) + at, viewport).origin));
  const int radius = std::clamp(int(std::lround(s.radius * float(size))), 1, 64);
  const float sigma = std::max(float(radius) / 3.0f, 0.5f);
  auto blur = [&](const std::vector<float>& in, std::vector<float>& out, int dx, int dy) {
    for (int y = 0; y < int(size); ++y)
      for (int x = 0; x < int(size); ++x) {
        double sum = 0, weights = 0;
        for (int i = -radius; i <= radius; ++i) {
          const int sx = std::clamp(x + i * dx, 0, int(size) - 1), sy = std::clamp(y + i * dy, 0, int(size) - 1);
          const double w = std::exp(-double(i * i) / (2.0 * sigma * sigma));
          sum += w * in[sy * size + sx];
          weights += w;
        }
        out[y * size + x] = float(sum / weights);
      }
  };
  std::vector<float> blurred(size * size);
  blur(depth, rows, 1, 0);
  blur(rows, blurred, 0, 1);
  for (std::size_t i = 0; i < factor.size(); ++i)
    factor[i] = depth[i] >= 1.0f && !s.darken_background
                    ? 1.0f
                    : 1.0f - std::min(s.strength * std::max(depth[i] - blurred[i], 0.0f), s.max_darkening);
  return factor;
}

// Depth-darkening darkens the wall just outside the box's silhouette (behind a nearer edge),
// by what the formula gives on the true depth, and leaves the box's flat face, the wall far
// from the box and the background far from the wall as they are in standard. The background
// beside the wall (behind its edge too) is darkened only when asked for.
TEST_F(RenderStyles, DepthDarkeningDarkensJustBehindASilhouetteAndNothingFlat) {
  WallAndBox setup(context());
  const Camera camera = front_ortho(setup.scene);
  const uint32_t size = 128;
  RenderOptions options{.style = RenderStyle::depth_darkening,
                        .depth_darkening = {.radius = 0.05f, .strength = 6.0f, .max_darkening = 0.75f}};
  const int radius_px = int(std::lround(options.depth_darkening.radius * size));
  const glm::vec2 viewport{float(size), float(size)};
  const float px = glm::length(glm::vec2(camera.ray_from_pixel({1.0f, 0.0f}, viewport).origin -
                                         camera.ray_from_pixel({0.0f, 0.0f}, viewport).origin));  // world per pixel
  const float reach = float(radius_px + 2) * px;  // beyond the kernel: untouched
  const float h = WallAndBox::half;
  const Region behind_edge{{h + 1.5f * px, -0.3f}, {h + 4.0f * px, 0.3f}};
  const Region box_face{{-h + reach, -h + reach}, {h - reach, h - reach}};
  const Region far_wall{{h + reach, -0.3f}, {2.0f - reach, 0.3f}};
  const Region far_background{{2.0f + reach, -0.3f}, {2.0f + reach + 4.0f * px, 0.3f}};
  const Region background_by_wall{{2.0f + 1.5f * px, -0.3f}, {2.0f + 4.0f * px, 0.3f}};
  ASSERT_LT(box_face.min.x + 4.0f * px, box_face.max.x);
  ASSERT_LT(far_wall.min.x + 4.0f * px, far_wall.max.x);
  ASSERT_LT(camera.project({far_background.max.x, 0.0f, 0.0f}, viewport).x, float(size)) << "background region off screen";

  for (auto [samples, halo] : {std::pair{VK_SAMPLE_COUNT_4_BIT, false}, {VK_SAMPLE_COUNT_1_BIT, false},
                               {VK_SAMPLE_COUNT_4_BIT, true}}) {
    SCOPED_TRACE("samples " + std::to_string(int(samples)) + (halo ? ", background darkened" : ""));
    options.depth_darkening.darken_background = halo;
    const glm::vec2 at = depth_sample_position(samples);
    const std::vector<float> expected = expected_factors(camera, size, options.depth_darkening, at);
    const RgbaImage standard = render(setup.scene, camera, {}, samples, size);
    const RgbaImage dark = render(setup.scene, camera, options, samples, size);
    const float lum_std = glm::dot(mean_in(standard, camera, behind_edge), glm::vec3(1.0f / 3));
    const float lum_dark = glm::dot(mean_in(dark, camera, behind_edge), glm::vec3(1.0f / 3));
    EXPECT_LT(lum_dark, 0.75f * lum_std) << "just behind the silhouette";
    const float bg_std = glm::dot(mean_in(standard, camera, background_by_wall), glm::vec3(1.0f / 3));
    const float bg_dark = glm::dot(mean_in(dark, camera, background_by_wall), glm::vec3(1.0f / 3));
    if (halo) EXPECT_LT(bg_dark, 0.97f * bg_std) << "background beside the wall";
    else EXPECT_NEAR(bg_dark, bg_std, 0.5f) << "background beside the wall";
    for (const auto& [region, name] : {std::pair{box_face, "box face"}, {far_wall, "wall far from the box"},
                                       {far_background, "background far from the wall"}}) {
      const glm::vec3 a = mean_in(standard, camera, region), b = mean_in(dark, camera, region);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 1.0f) << name << " channel " << c;
    }
    // Per pixel against the CPU model, two pixels or more from silhouettes (whose pixels mix
    // colours).
    int compared = 0, off = 0;
    for (uint32_t y = 1; y + 1 < size; ++y)
      for (uint32_t x = 1; x + 1 < size; ++x) {
        auto depth_of = [&](uint32_t qx, uint32_t qy) {
          return WallAndBox::depth_at(glm::vec2(camera.ray_from_pixel(glm::vec2(qx, qy) + at, viewport).origin));
        };
        const float d = depth_of(x, y);
        bool near_edge = false;
        for (int dy = -2; dy <= 2; ++dy)
          for (int dx = -2; dx <= 2; ++dx)
            near_edge = near_edge || depth_of(uint32_t(std::clamp(int(x) + dx, 0, int(size) - 1)),
                                              uint32_t(std::clamp(int(y) + dy, 0, int(size) - 1))) != d;
        if (near_edge) continue;
        const auto s = standard.at(x, y), k = dark.at(x, y);
        const float base = float(s[0] + s[1] + s[2]);
        if (base < 90.0f) continue;
        const float measured = float(k[0] + k[1] + k[2]) / base;
        ++compared;
        if (std::abs(measured - expected[y * size + x]) > 0.04f) ++off;
      }
    EXPECT_GT(compared, int(size * size) / 2);
    EXPECT_LE(off, compared / 100) << off << " of " << compared << " pixels differ from the model by more than 0.04";
  }
}

TEST_F(RenderStyles, BadDepthDarkeningSettingsAreRefusedAndTheTargetStillWorks) {
  WallAndBox setup(context());
  const Camera camera = front_ortho(setup.scene);
  OffscreenTarget target(context(), {.width = 64, .height = 64});
  for (DepthDarkeningSettings bad : {DepthDarkeningSettings{.strength = -1.0f}, DepthDarkeningSettings{.radius = NAN},
                                     DepthDarkeningSettings{.max_darkening = 2.0f}})
    EXPECT_THROW(target.render(setup.scene, camera, {.style = RenderStyle::depth_darkening, .depth_darkening = bad}),
                 std::invalid_argument);
  EXPECT_TRUE(target.render(setup.scene, camera, {.style = RenderStyle::depth_darkening}));
  EXPECT_GT(target.read_pixels().pixels.size(), 0u);
}

/// Intersecting elements of similar size seen from the iso view: a block pierced by a tower
/// and a beam, and a ball half sunk into it. The grid stays on (the styles draw it
/// differently). (A base slab under everything would, by its near corner, be drawn last and
/// hide the rest: ordering by nearest depth is the paper's rule, and suits collages of
/// comparable elements.)
struct Collage {
  GpuMesh block, tower, beam, ball;
  Scene scene;
  explicit Collage(const Context& context)
      : block(context, make_box(glm::vec3(-1.5f, 0.0f, -1.0f), glm::vec3(1.0f, 1.5f, 1.0f))),
        tower(context, make_box(glm::vec3(-0.3f, 0.0f, -0.3f), glm::vec3(0.3f, 3.0f, 0.3f))),
        beam(context, make_box(glm::vec3(-1.2f, -0.2f, -0.25f), glm::vec3(1.2f, 0.2f, 0.25f))),
        ball(context, make_sphere(glm::vec3(0.0f), 0.8f, 12, 18)) {
    scene.items.push_back({.mesh = &block, .colour = {0.85f, 0.45f, 0.3f, 1}, .element = 1});
    scene.items.push_back({.mesh = &tower,
                           .model = glm::rotate(glm::translate(glm::mat4(1.0f), {0.2f, 0.0f, 0.9f}), 0.4f, {0, 1, 0}),
                           .colour = {0.35f, 0.7f, 0.4f, 1},
                           .element = 2});
    scene.items.push_back({.mesh = &beam,
                           .model = glm::rotate(glm::translate(glm::mat4(1.0f), {-1.6f, 0.9f, 0.3f}), 0.5f, {0, 1, 0}),
                           .colour = {0.9f, 0.8f, 0.3f, 1},
                           .element = 3});
    scene.items.push_back({.mesh = &ball, .model = glm::translate(glm::mat4(1.0f), {1.1f, 1.3f, 0.2f}),
                           .colour = {0.3f, 0.5f, 0.9f, 1}, .element = 4});
  }
};

// Golden images of both styles. The tolerance is the helper's, but the fraction of pixels
// allowed to differ is derived from the least visible element: removing any one element must
// change at least four times as many pixels as may differ.
TEST_F(RenderStyles, GoldenCollageStyles) {
  Collage collage(context());
  Camera camera;
  camera.set_preset(ViewPreset::Iso);
  camera.frame(collage.scene.bounds(), 1.0f);
  constexpr int tolerance = 12;
  for (RenderStyle style : {RenderStyle::back_to_front, RenderStyle::depth_darkening}) {
    SCOPED_TRACE(std::string(to_string(style)));
    const RgbaImage image = render(collage.scene, camera, {.style = style});
    int least_change = int(image.width * image.height);
    for (std::size_t k = 0; k < collage.scene.items.size(); ++k) {
      Scene without = collage.scene;
      without.items[k].visible = false;
      least_change = std::min(least_change, count_differing(image, render(without, camera, {.style = style}), tolerance));
    }
    const double max_bad_fraction = std::min(0.01, double(least_change) / 4.0 / double(image.width * image.height));
    const int budget = int(max_bad_fraction * image.width * image.height);
    EXPECT_GE(least_change, 4 * budget);
    EXPECT_GE(budget, 20) << "every element must be visible enough for a stable budget (least change "
                          << least_change << " pixels)";
    enginetest::expect_matches_golden(image, "collage_" + std::string(style == RenderStyle::back_to_front
                                                                          ? "back_to_front"
                                                                          : "depth_darkening"),
                                      tolerance, max_bad_fraction);
  }
}

// The styles differ from standard where they should, and only there: back-to-front where
// elements intersect, depth-darkening only ever darker.
TEST_F(RenderStyles, CollageStylesDifferFromStandardAsExpected) {
  Collage collage(context());
  Camera camera;
  camera.set_preset(ViewPreset::Iso);
  camera.frame(collage.scene.bounds(), 1.0f);
  const RgbaImage standard = render(collage.scene, camera, {});
  const RgbaImage painted = render(collage.scene, camera, {.style = RenderStyle::back_to_front});
  const RgbaImage dark = render(collage.scene, camera, {.style = RenderStyle::depth_darkening});
  EXPECT_GT(count_differing(standard, painted, 12), 100);
  EXPECT_GT(count_differing(standard, dark, 12), 100);
  int brighter = 0;
  for (uint32_t y = 0; y < standard.height; ++y)
    for (uint32_t x = 0; x < standard.width; ++x)
      for (int c = 0; c < 3; ++c) brighter += dark.at(x, y)[c] > standard.at(x, y)[c] + 1;
  EXPECT_EQ(brighter, 0);
  // All in one element, back-to-front is standard but for the grid, which it draws first.
  Scene one = collage.scene;
  one.grid.visible = false;
  for (DrawItem& item : one.items) item.element = 0;
  EXPECT_EQ(count_differing(render(one, camera, {}), render(one, camera, {.style = RenderStyle::back_to_front}), 0), 0);
}

}  // namespace
