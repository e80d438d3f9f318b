#include "engine/scene.hpp"

#include "engine/mesh.hpp"

namespace engine {

Bounds Scene::bounds() const {
  Bounds b;
  for (const DrawItem& item : items)
    if (item.visible && item.mesh) b.extend(item.mesh->bounds().transformed(item.model));
  for (const auto* list : {&lines, &points})
    for (const LineVertex& v : *list) b.extend(v.position);
  return b;
}

}  // namespace engine
