#include "engine/scene.hpp"

#include "engine/mesh.hpp"

#include <cmath>

namespace engine {

bool drawable(const DrawItem& item) {
  if (!item.visible || !item.mesh) return false;
  // Every entry, not just the determinant's: a NaN translation leaves the
  // 3x3 part regular, and what the GPU makes of NaN positions is undefined.
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(item.model[c][r])) return false;
  const float det = glm::determinant(glm::mat3(item.model));
  return std::isfinite(det) && std::abs(det) > 1e-30f;
}

Bounds Scene::bounds() const {
  Bounds b;
  for (const DrawItem& item : items)
    if (drawable(item)) b.extend(item.mesh->bounds().transformed(item.model));
  for (const auto* list : {&lines, &points})
    for (const LineVertex& v : *list) b.extend(v.position);
  return b;
}

}  // namespace engine
