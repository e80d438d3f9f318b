#include "tools/box_cut.hpp"

#include <stdexcept>

#include <glm/gtc/quaternion.hpp>
#include <glm/trigonometric.hpp>

#include "tools/transform.hpp"

namespace tools {

namespace {

// The two axes across `axis`, in x, y, z order.
std::array<int, 2> other_axes(int axis) {
  if (axis == 0) return {1, 2};
  if (axis == 1) return {0, 2};
  return {0, 1};
}

Vec3 unit(int axis) {
  Vec3 v(0.0);
  v[axis] = 1.0;
  return v;
}

}  // namespace

CutPlane box_cut_plane(const Aabb& box, const BoxCut& cut) {
  if (cut.axis < 0 || cut.axis > 2) throw std::invalid_argument("box cut: axis must be 0 (x), 1 (y) or 2 (z)");
  if (box.empty()) throw std::invalid_argument("box cut: the bounding box is empty");
  const Vec3 size = box.size();
  const std::array<int, 2> across = other_axes(cut.axis);
  CutPlane p;
  p.point = box.center();
  p.point[cut.axis] = box.min[cut.axis] + cut.position * size[cut.axis];
  const Quat lean = glm::angleAxis(glm::radians(cut.tilt_degrees), unit(across[0]));
  p.normal = lean * unit(cut.axis);
  if (cut.bounded) {
    for (int k = 0; k < 2; ++k) p.point[across[k]] = box.min[across[k]] + cut.centre[k] * size[across[k]];
    p.rectangle = CutRectangle{lean * unit(across[1]), cut.half_extent[0] * size[across[0]],
                               cut.half_extent[1] * size[across[1]]};
  }
  return p;
}

}  // namespace tools
