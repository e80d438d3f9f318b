#include "engine/grid.hpp"

#include <algorithm>
#include <cmath>

namespace engine {

std::vector<LineVertex> make_grid_lines(const GridSettings& grid, const Camera& camera, float viewport_height,
                                        float min_pixel_spacing, int max_lines_per_axis) {
  std::vector<LineVertex> out;
  if (!(grid.spacing > 0.0f) || !std::isfinite(grid.spacing) || viewport_height <= 0.0f) return out;
  const int major = std::max(grid.major_every, 2);
  const float extent = grid.extent > 0.0f ? grid.extent : std::max(camera.distance * 3.0f, camera.scene_radius * 2.0f);
  if (!std::isfinite(extent) || extent <= 0.0f) return out;

  const float units_per_pixel = 2.0f * camera.distance * std::tan(camera.fov_y * 0.5f) / viewport_height;
  double spacing = grid.spacing;
  for (int guard = 0; guard < 64; ++guard) {
    const bool too_dense = spacing / units_per_pixel < min_pixel_spacing;
    const bool too_many = 2.0 * extent / spacing + 1.0 > max_lines_per_axis;
    if (!too_dense && !too_many) break;
    spacing *= major;
  }
  const double major_spacing = spacing * major;
  // Snap to major lines so the pattern does not slide when the camera moves.
  const double cx = std::round(camera.target.x / major_spacing) * major_spacing;
  const double cz = std::round(camera.target.z / major_spacing) * major_spacing;
  const int half = int(std::floor(extent / spacing));
  constexpr int segments = 16;  // per line, so alpha can fade along it

  auto fade = [&](double x, double z) {
    const double r = std::hypot(x - cx, z - cz) / extent;
    const double t = std::clamp((r - 0.6) / 0.4, 0.0, 1.0);
    return float(1.0 - t * t * (3.0 - 2.0 * t));
  };
  out.reserve(std::size_t(2 * half + 1) * 2 * segments * 2);
  for (int axis = 0; axis < 2; ++axis) {       // 0: lines along z (constant x), 1: along x
    for (int i = -half; i <= half; ++i) {
      const double offset = (axis == 0 ? cx : cz) + i * spacing;
      const long long index = std::llround(offset / spacing);
      glm::vec4 colour = (index % major == 0) ? grid.major_colour : grid.minor_colour;
      if (std::abs(offset) < spacing * 1e-3) colour = axis == 0 ? glm::vec4(0.2f, 0.3f, 0.8f, 0.9f)   // x = 0: z axis
                                                                : glm::vec4(0.75f, 0.2f, 0.2f, 0.9f);  // z = 0: x axis
      const double from = (axis == 0 ? cz : cx) - extent, step = 2.0 * extent / segments;
      for (int s = 0; s < segments; ++s) {
        for (double along : {from + s * step, from + (s + 1) * step}) {
          const double x = axis == 0 ? offset : along, z = axis == 0 ? along : offset;
          glm::vec4 c = colour;
          c.a *= fade(x, z);
          out.push_back({glm::vec3(float(x), 0.0f, float(z)), c});
        }
      }
    }
  }
  return out;
}

}  // namespace engine
