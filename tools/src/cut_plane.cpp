#include "tools/cut_plane.hpp"

#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace tools {

PlaneAxes plane_axes(const CutPlane& plane) {
  const double len = glm::length(plane.normal);
  if (!(len > 0.0) || !std::isfinite(len)) throw std::invalid_argument("cut plane normal must be non-zero and finite");
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(plane.point[i])) throw std::invalid_argument("cut plane point must be finite");
  PlaneAxes axes;
  axes.origin = plane.point;
  axes.normal = plane.normal / len;
  Vec3 up = default_plane_up(axes.normal);
  if (plane.rectangle) {
    const CutRectangle& r = *plane.rectangle;
    if (!(r.half_width > 0.0) || !(r.half_height > 0.0) || !std::isfinite(r.half_width) || !std::isfinite(r.half_height))
      throw std::invalid_argument("cut rectangle half extents must be positive and finite");
    up = r.up;
  }
  Vec3 across = up - glm::dot(up, axes.normal) * axes.normal;
  const double across_len = glm::length(across);
  if (!(across_len > 1e-9 * glm::length(up)) || !std::isfinite(across_len))
    throw std::invalid_argument("cut rectangle up direction must not be parallel to the plane normal");
  axes.up = across / across_len;
  axes.right = glm::cross(axes.up, axes.normal);
  return axes;
}

}  // namespace tools
