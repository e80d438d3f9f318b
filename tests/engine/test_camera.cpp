// Camera math and mouse mapping; no Vulkan involved.
#include <engine/camera.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace engine;

namespace {

constexpr float eps = 1e-4f;
const glm::vec2 viewport{800.0f, 600.0f};

void expect_vec_near(glm::vec3 a, glm::vec3 b, float tol, const char* what) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
  EXPECT_NEAR(a.z, b.z, tol) << what;
}

Camera sample_camera() {
  Camera c;
  c.target = {1.0f, 2.0f, -3.0f};
  c.distance = 12.0f;
  c.yaw = 0.7f;
  c.pitch = 0.4f;
  c.scene_radius = 5.0f;
  return c;
}

TEST(Camera, BasisIsOrthonormalAndRightHandedForAllPresets) {
  for (ViewPreset p : {ViewPreset::Iso, ViewPreset::Front, ViewPreset::Back, ViewPreset::Left, ViewPreset::Right,
                       ViewPreset::Top, ViewPreset::Bottom}) {
    Camera c;
    c.set_preset(p);
    EXPECT_NEAR(glm::length(c.forward()), 1.0f, eps);
    EXPECT_NEAR(glm::length(c.right()), 1.0f, eps);
    EXPECT_NEAR(glm::length(c.up()), 1.0f, eps);
    EXPECT_NEAR(glm::dot(c.forward(), c.right()), 0.0f, eps);
    EXPECT_NEAR(glm::dot(c.forward(), c.up()), 0.0f, eps);
    expect_vec_near(glm::cross(c.right(), c.up()), -c.forward(), eps, "right x up = backwards");
  }
}

TEST(Camera, PresetsLookFromTheNamedSide) {
  Camera c;
  c.set_preset(ViewPreset::Front);
  expect_vec_near(c.forward(), {0, 0, -1}, eps, "front looks along -z");
  c.set_preset(ViewPreset::Back);
  expect_vec_near(c.forward(), {0, 0, 1}, eps, "back looks along +z");
  c.set_preset(ViewPreset::Right);
  expect_vec_near(c.forward(), {-1, 0, 0}, eps, "right looks along -x");
  c.set_preset(ViewPreset::Left);
  expect_vec_near(c.forward(), {1, 0, 0}, eps, "left looks along +x");
  c.set_preset(ViewPreset::Top);
  expect_vec_near(c.forward(), {0, -1, 0}, eps, "top looks down");
  c.set_preset(ViewPreset::Iso);
  // Isometric: the view direction makes equal angles with the three axes.
  const glm::vec3 f = glm::abs(c.forward());
  EXPECT_NEAR(f.x, f.y, eps);
  EXPECT_NEAR(f.y, f.z, eps);
  EXPECT_LT(c.forward().y, 0.0f);
}

TEST(Camera, WorldUpIsScreenUpAndTargetProjectsToTheCentre) {
  Camera c = sample_camera();
  const glm::vec3 centre = c.project(c.target, viewport);
  EXPECT_NEAR(centre.x, 400.0f, 1e-2f);
  EXPECT_NEAR(centre.y, 300.0f, 1e-2f);
  EXPECT_GT(centre.z, 0.0f);
  EXPECT_LT(centre.z, 1.0f);
  const glm::vec3 above = c.project(c.target + glm::vec3(0, 1, 0), viewport);
  EXPECT_LT(above.y, centre.y) << "pixel y grows downwards";
  const glm::vec3 to_right = c.project(c.target + c.right(), viewport);
  EXPECT_GT(to_right.x, centre.x);
  // Nearer points get smaller depth.
  EXPECT_LT(c.project(c.target - c.forward(), viewport).z, centre.z);
}

TEST(Camera, RayFromPixelPassesThroughWhatProjectsThere) {
  for (bool ortho : {false, true}) {
    Camera c = sample_camera();
    c.orthographic = ortho;
    for (glm::vec3 p : {glm::vec3(0.0f), glm::vec3(3.0f, -1.0f, 2.0f), glm::vec3(-2.0f, 4.0f, -6.0f)}) {
      const glm::vec3 px = c.project(p, viewport);
      const Ray ray = c.ray_from_pixel({px.x, px.y}, viewport);
      EXPECT_NEAR(glm::length(ray.direction), 1.0f, eps);
      const glm::vec3 to_p = p - ray.origin;
      const float along = glm::dot(to_p, ray.direction);
      EXPECT_GT(along, 0.0f);
      EXPECT_NEAR(glm::length(to_p - along * ray.direction), 0.0f, 1e-3f) << "ortho " << ortho;
    }
    const Ray centre = c.ray_from_pixel(viewport * 0.5f, viewport);
    expect_vec_near(centre.direction, c.forward(), eps, "centre ray is the view direction");
  }
}

TEST(Camera, ZoomKeepsThePointUnderTheCursorFixed) {
  for (bool ortho : {false, true}) {
    Camera c = sample_camera();
    c.orthographic = ortho;
    const glm::vec2 cursor{620.0f, 150.0f};
    // The point under the cursor on the plane through the target.
    const Ray ray = c.ray_from_pixel(cursor, viewport);
    const float t = glm::dot(c.target - ray.origin, c.forward()) / glm::dot(ray.direction, c.forward());
    const glm::vec3 anchor = ray.origin + ray.direction * t;
    const float before = c.distance;
    c.zoom(2.0f, cursor, viewport);
    EXPECT_LT(c.distance, before);
    const glm::vec3 after = c.project(anchor, viewport);
    EXPECT_NEAR(after.x, cursor.x, 0.05f) << "ortho " << ortho;
    EXPECT_NEAR(after.y, cursor.y, 0.05f) << "ortho " << ortho;
    c.zoom(-2.0f, cursor, viewport);
    EXPECT_NEAR(c.distance, before, 1e-3f);
  }
}

TEST(Camera, PanMovesTheTargetPlaneByTheDraggedPixels) {
  Camera c = sample_camera();
  const glm::vec3 p = c.target + c.right() * 0.5f;
  const glm::vec3 before = c.project(p, viewport);
  c.pan({40.0f, -25.0f}, viewport);
  const glm::vec3 after = c.project(p, viewport);
  EXPECT_NEAR(after.x - before.x, 40.0f, 0.05f);
  EXPECT_NEAR(after.y - before.y, -25.0f, 0.05f);
}

TEST(Camera, OrbitKeepsTheTargetAndClampsPitch) {
  Camera c = sample_camera();
  const glm::vec3 target = c.target;
  c.orbit(0.3f, 10.0f);
  EXPECT_EQ(c.target, target);
  EXPECT_NEAR(c.pitch, 1.5707963f, 1e-5f);
  EXPECT_NEAR(glm::length(c.eye() - c.target), c.distance, 1e-3f);
  expect_vec_near(c.forward(), {0, -1, 0}, 1e-4f, "clamped at straight down");
  EXPECT_TRUE(std::isfinite(c.view()[0][0]));
}

TEST(Camera, FrameFitsEveryCornerOfTheBoundsForAnyAspect) {
  const Bounds box{{-3.0f, 0.0f, 10.0f}, {5.0f, 2.0f, 11.0f}};
  for (float aspect : {0.5f, 1.0f, 2.5f})
    for (bool ortho : {false, true})
      for (ViewPreset preset : {ViewPreset::Iso, ViewPreset::Front, ViewPreset::Top, ViewPreset::Left}) {
        Camera c;
        c.orthographic = ortho;
        c.set_preset(preset);
        c.frame(box, aspect);
        expect_vec_near(c.target, box.centre(), eps, "framing centres the box");
        const glm::vec2 vp{600.0f * aspect, 600.0f};
        for (int i = 0; i < 8; ++i) {
          const glm::vec3 corner{(i & 1) ? box.max.x : box.min.x, (i & 2) ? box.max.y : box.min.y,
                                 (i & 4) ? box.max.z : box.min.z};
          const glm::vec3 px = c.project(corner, vp);
          EXPECT_GE(px.x, 0.0f);
          EXPECT_LE(px.x, vp.x);
          EXPECT_GE(px.y, 0.0f);
          EXPECT_LE(px.y, vp.y);
          EXPECT_GT(px.z, 0.0f) << "corner inside the near plane";
          EXPECT_LT(px.z, 1.0f) << "corner inside the far plane";
        }
      }
}

TEST(Camera, FramingAnEmptyBoundsChangesNothing) {
  Camera c = sample_camera();
  const Camera before = c;
  c.frame(Bounds{}, 1.0f);
  EXPECT_EQ(c.target, before.target);
  EXPECT_EQ(c.distance, before.distance);
}

TEST(Bounds, TransformedCoversTheRotatedBox) {
  const Bounds unit{{-1, -1, -1}, {1, 1, 1}};
  glm::mat4 m(1.0f);
  m = glm::mat4(glm::vec4(std::cos(0.785398f), 0, -std::sin(0.785398f), 0), glm::vec4(0, 1, 0, 0),
                glm::vec4(std::sin(0.785398f), 0, std::cos(0.785398f), 0), glm::vec4(10, 0, 0, 1));
  const Bounds b = unit.transformed(m);
  EXPECT_NEAR(b.max.x - 10.0f, std::sqrt(2.0f), 1e-4f);
  EXPECT_NEAR(b.min.z, -std::sqrt(2.0f), 1e-4f);
  EXPECT_NEAR(b.max.y, 1.0f, 1e-5f);
  EXPECT_FALSE(Bounds{}.valid());
  Bounds with_nan = unit;
  with_nan.extend(glm::vec3(std::nanf(""), 5.0f, 5.0f));
  EXPECT_EQ(with_nan.max, unit.max) << "non-finite points are ignored";
  EXPECT_FALSE(Bounds{}.transformed(m).valid());
}

TEST(CameraController, MiddleOrbitsShiftMiddleAndRightPanLeftIsIgnored) {
  Camera c = sample_camera();
  CameraController ctl;
  const Camera start = c;

  ctl.button(MouseButton::Middle, true, false, {100, 100});
  EXPECT_TRUE(ctl.cursor_moved(c, {150, 100}, viewport));
  EXPECT_LT(c.yaw, start.yaw) << "dragging right turns the scene right (eye moves left)";
  EXPECT_EQ(c.target, start.target);
  EXPECT_TRUE(ctl.cursor_moved(c, {150, 140}, viewport));
  EXPECT_GT(c.pitch, start.pitch) << "dragging down shows more of the top";
  ctl.button(MouseButton::Middle, false, false, {150, 140});
  EXPECT_FALSE(ctl.dragging());

  for (bool shift_middle : {true, false}) {
    Camera p = start;
    if (shift_middle) ctl.button(MouseButton::Middle, true, true, {0, 0});
    else ctl.button(MouseButton::Right, true, false, {0, 0});
    EXPECT_TRUE(ctl.cursor_moved(p, {30, 0}, viewport));
    EXPECT_EQ(p.yaw, start.yaw);
    EXPECT_NE(p.target, start.target) << (shift_middle ? "shift+middle pans" : "right pans");
    ctl.button(shift_middle ? MouseButton::Middle : MouseButton::Right, false, false, {30, 0});
  }

  Camera l = start;
  ctl.button(MouseButton::Left, true, false, {0, 0});
  EXPECT_FALSE(ctl.cursor_moved(l, {50, 50}, viewport));
  EXPECT_EQ(l.target, start.target);
  EXPECT_EQ(l.yaw, start.yaw);

  Camera z = start;
  ctl.scroll(z, 1.0f, viewport * 0.5f, viewport);
  EXPECT_LT(z.distance, start.distance) << "wheel up zooms in";
}

}  // namespace
