#include "engine/scene.hpp"

#include "engine/mesh.hpp"

#include <cmath>

namespace engine {

bool drawable(const DrawItem& item) {
  if (!item.visible || !item.mesh) return false;
  const float det = glm::determinant(glm::mat3(item.model));
  return std::isfinite(det) && std::abs(det) > 1e-30f;
}

Bounds Scene::bounds() const {
  Bounds b;
  for (const DrawItem& item : items)
    if (item.visible && item.mesh) b.extend(item.mesh->bounds().transformed(item.model));
  for (const auto* list : {&lines, &points})
    for (const LineVertex& v : *list) b.extend(v.position);
  return b;
}

}  // namespace engine
