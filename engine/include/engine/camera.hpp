// Orbit camera (pure math, no Vulkan): view/projection for Vulkan clip space, y-up world,
// mouse navigation in SketchUp/Blender style, framing, preset views and picking rays.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <limits>

namespace engine {

struct Bounds {
  glm::vec3 min{std::numeric_limits<float>::max()};
  glm::vec3 max{std::numeric_limits<float>::lowest()};

  bool valid() const { return min.x <= max.x && min.y <= max.y && min.z <= max.z; }
  /// Non-finite points are ignored, so one bad vertex cannot poison framing.
  void extend(glm::vec3 p) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return;
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  void extend(const Bounds& b) {
    if (b.valid()) {
      extend(b.min);
      extend(b.max);
    }
  }
  glm::vec3 centre() const { return (min + max) * 0.5f; }
  float radius() const { return glm::length(max - min) * 0.5f; }
  /// Bounds of this box after `transform` (all 8 corners).
  Bounds transformed(const glm::mat4& transform) const;
};

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  ///< unit length
};

/// Standard views; the camera looks at the target from the named side (front = from +z).
enum class ViewPreset { Iso, Front, Back, Left, Right, Top, Bottom };

/// Orbits `target` at `distance`; yaw turns about world y (0 = looking from +z towards -z),
/// pitch lifts the eye above the ground plane (+pi/2 = looking straight down).
class Camera {
 public:
  glm::vec3 target{0.0f};
  float distance = 10.0f;
  float yaw = 0.0f;    ///< radians
  float pitch = 0.0f;  ///< radians, clamped to [-pi/2, pi/2]
  float fov_y = glm::radians(45.0f);
  bool orthographic = false;  ///< ortho height = the perspective view height at the target
  /// Size of the scene, for the near/far planes; set by frame().
  float scene_radius = 10.0f;

  glm::vec3 eye() const;
  glm::vec3 forward() const;  ///< unit, from eye to target
  glm::vec3 right() const;    ///< unit, screen +x
  glm::vec3 up() const;       ///< unit, screen +y
  float near_plane() const;
  float far_plane() const;

  glm::mat4 view() const;
  /// Vulkan clip space: depth 0..1, y pointing down in the framebuffer (world up is screen up).
  glm::mat4 projection(float aspect) const;
  glm::mat4 view_projection(float aspect) const { return projection(aspect) * view(); }

  /// World point -> pixel (x right, y down, origin at the top-left corner) and depth 0..1.
  glm::vec3 project(glm::vec3 world, glm::vec2 viewport) const;
  /// Ray through pixel coordinates `pixel` (same convention as project()).
  Ray ray_from_pixel(glm::vec2 pixel, glm::vec2 viewport) const;

  /// Orbit about the target by angles in radians (positive dyaw turns the eye to the left).
  void orbit(float dyaw, float dpitch);
  /// Moves the target so the scene follows a mouse drag of `delta_pixels`.
  void pan(glm::vec2 delta_pixels, glm::vec2 viewport);
  /// Zooms by `steps` wheel notches (positive: closer), keeping the point under `pixel` fixed.
  void zoom(float steps, glm::vec2 pixel, glm::vec2 viewport);
  /// Centres `bounds` and sets the distance so its bounding sphere fits the view (keeps yaw/pitch).
  void frame(const Bounds& bounds, float aspect);
  void set_preset(ViewPreset preset);

 private:
  float half_height_at_target() const;
};

enum class MouseButton { Left, Middle, Right };

/// Maps mouse input to camera moves: middle-drag orbits, shift+middle-drag and right-drag
/// pan, the wheel zooms towards the cursor. Left is left to the app (selection).
class CameraController {
 public:
  float orbit_radians_per_pixel = 0.008f;
  float zoom_steps_per_notch = 1.0f;

  void button(MouseButton button, bool pressed, bool shift, glm::vec2 cursor);
  /// Returns true when the camera moved.
  bool cursor_moved(Camera& camera, glm::vec2 cursor, glm::vec2 viewport);
  void scroll(Camera& camera, float notches, glm::vec2 cursor, glm::vec2 viewport);
  bool dragging() const { return mode_ != Mode::None; }

 private:
  enum class Mode { None, Orbit, Pan };
  Mode mode_ = Mode::None;
  glm::vec2 last_{0.0f};
};

}  // namespace engine
