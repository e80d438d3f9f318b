#include "engine/camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace engine {
namespace {
constexpr float half_pi = 1.57079632679f;
constexpr float min_distance = 1e-4f;
}  // namespace

Bounds Bounds::transformed(const glm::mat4& transform) const {
  Bounds out;
  if (!valid()) return out;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner{(i & 1) ? max.x : min.x, (i & 2) ? max.y : min.y, (i & 4) ? max.z : min.z};
    out.extend(glm::vec3(transform * glm::vec4(corner, 1.0f)));
  }
  return out;
}

glm::vec3 Camera::eye() const { return target - forward() * distance; }

glm::vec3 Camera::forward() const {
  const float cp = std::cos(pitch);
  return -glm::vec3(cp * std::sin(yaw), std::sin(pitch), cp * std::cos(yaw));
}

// Right comes from yaw alone, so it stays well defined when looking straight down or up.
glm::vec3 Camera::right() const { return {std::cos(yaw), 0.0f, -std::sin(yaw)}; }

glm::vec3 Camera::up() const { return glm::cross(right(), forward()); }

float Camera::near_plane() const {
  if (orthographic) return distance - 2.0f * scene_radius;  // may be negative: nothing is behind an ortho eye
  return std::max(distance * 0.01f, distance - 2.0f * scene_radius);
}

// Far enough for the ground grid, which reaches 3 distances beyond the target.
float Camera::far_plane() const { return std::max(distance + 2.0f * scene_radius, 4.0f * distance); }

glm::mat4 Camera::view() const {
  const glm::vec3 e = eye();
  return glm::lookAtRH(e, e + forward(), up());
}

float Camera::half_height_at_target() const { return distance * std::tan(fov_y * 0.5f); }

glm::mat4 Camera::projection(float aspect) const {
  glm::mat4 p;
  if (orthographic) {
    const float hh = half_height_at_target();
    p = glm::orthoRH_ZO(-hh * aspect, hh * aspect, -hh, hh, near_plane(), far_plane());
  } else {
    p = glm::perspectiveRH_ZO(fov_y, aspect, near_plane(), far_plane());
  }
  p[1][1] *= -1.0f;  // Vulkan framebuffer y points down
  return p;
}

glm::vec3 Camera::project(glm::vec3 world, glm::vec2 viewport) const {
  const glm::vec4 clip = view_projection(viewport.x / viewport.y) * glm::vec4(world, 1.0f);
  const glm::vec3 ndc = glm::vec3(clip) / clip.w;
  return {(ndc.x + 1.0f) * 0.5f * viewport.x, (ndc.y + 1.0f) * 0.5f * viewport.y, ndc.z};
}

Ray Camera::ray_from_pixel(glm::vec2 pixel, glm::vec2 viewport) const {
  const float aspect = viewport.x / viewport.y;
  const float nx = 2.0f * pixel.x / viewport.x - 1.0f;
  const float ny = 1.0f - 2.0f * pixel.y / viewport.y;
  const float t = std::tan(fov_y * 0.5f);
  if (orthographic) {
    const float hh = half_height_at_target();
    return {eye() + right() * (nx * hh * aspect) + up() * (ny * hh), forward()};
  }
  return {eye(), glm::normalize(forward() + right() * (nx * t * aspect) + up() * (ny * t))};
}

void Camera::orbit(float dyaw, float dpitch) {
  yaw += dyaw;
  pitch = std::clamp(pitch + dpitch, -half_pi, half_pi);
}

void Camera::pan(glm::vec2 delta_pixels, glm::vec2 viewport) {
  const float units_per_pixel = 2.0f * half_height_at_target() / viewport.y;
  target += (-right() * delta_pixels.x + up() * delta_pixels.y) * units_per_pixel;
}

void Camera::zoom(float steps, glm::vec2 pixel, glm::vec2 viewport) {
  const float factor = std::pow(0.85f, steps);
  const float new_distance = std::max(distance * factor, min_distance);
  const float applied = new_distance / distance;
  // The point under the cursor on the focal plane stays under the cursor when the
  // target is scaled towards it by the same factor as the distance.
  const float aspect = viewport.x / viewport.y;
  const float nx = 2.0f * pixel.x / viewport.x - 1.0f;
  const float ny = 1.0f - 2.0f * pixel.y / viewport.y;
  const float hh = half_height_at_target();
  const glm::vec3 anchor = target + right() * (nx * hh * aspect) + up() * (ny * hh);
  target = anchor + (target - anchor) * applied;
  distance = new_distance;
}

void Camera::frame(const Bounds& bounds, float aspect) {
  if (!bounds.valid()) return;
  const float radius = std::max(bounds.radius(), 1e-3f);
  target = bounds.centre();
  scene_radius = radius;
  const float tan_half_y = std::tan(fov_y * 0.5f);
  const float tan_half_min = tan_half_y * std::min(1.0f, aspect);
  constexpr float margin = 1.05f;
  if (orthographic) {
    distance = margin * radius / tan_half_min;
  } else {
    const float half_min_angle = std::atan(tan_half_min);
    distance = margin * radius / std::sin(half_min_angle);
  }
}

void Camera::set_preset(ViewPreset preset) {
  switch (preset) {
    case ViewPreset::Iso:
      yaw = glm::radians(45.0f);
      pitch = std::atan(1.0f / std::sqrt(2.0f));  // the classic isometric elevation, 35.26 degrees
      break;
    case ViewPreset::Front: yaw = 0.0f; pitch = 0.0f; break;
    case ViewPreset::Back: yaw = glm::radians(180.0f); pitch = 0.0f; break;
    case ViewPreset::Left: yaw = glm::radians(-90.0f); pitch = 0.0f; break;
    case ViewPreset::Right: yaw = glm::radians(90.0f); pitch = 0.0f; break;
    case ViewPreset::Top: yaw = 0.0f; pitch = half_pi; break;
    case ViewPreset::Bottom: yaw = 0.0f; pitch = -half_pi; break;
  }
}

void CameraController::button(MouseButton button, bool pressed, bool shift, glm::vec2 cursor) {
  if (!pressed) {
    if (button != MouseButton::Left) mode_ = Mode::None;
    return;
  }
  last_ = cursor;
  if (button == MouseButton::Middle) mode_ = shift ? Mode::Pan : Mode::Orbit;
  else if (button == MouseButton::Right) mode_ = Mode::Pan;
}

bool CameraController::cursor_moved(Camera& camera, glm::vec2 cursor, glm::vec2 viewport) {
  const glm::vec2 delta = cursor - last_;
  last_ = cursor;
  if (mode_ == Mode::None || (delta.x == 0.0f && delta.y == 0.0f)) return false;
  // Grab metaphor: the scene follows the mouse.
  if (mode_ == Mode::Orbit) camera.orbit(-delta.x * orbit_radians_per_pixel, delta.y * orbit_radians_per_pixel);
  else camera.pan(delta, viewport);
  return true;
}

void CameraController::scroll(Camera& camera, float notches, glm::vec2 cursor, glm::vec2 viewport) {
  camera.zoom(notches * zoom_steps_per_notch, cursor, viewport);
}

}  // namespace engine
