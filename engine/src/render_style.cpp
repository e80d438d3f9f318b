#include "engine/render_style.hpp"

#include "engine/mesh.hpp"

#include <algorithm>
#include <limits>
#include <unordered_map>

namespace engine {

std::string_view to_string(RenderStyle style) {
  switch (style) {
    case RenderStyle::standard: return "standard";
    case RenderStyle::back_to_front: return "back-to-front";
    case RenderStyle::depth_darkening: return "depth-darkening";
  }
  return "standard";
}

std::optional<RenderStyle> parse_render_style(std::string_view text) {
  for (RenderStyle s : {RenderStyle::standard, RenderStyle::back_to_front, RenderStyle::depth_darkening})
    if (text == to_string(s)) return s;
  return std::nullopt;
}

std::vector<ElementDepth> elements_back_to_front(const Scene& scene, const Camera& camera) {
  const glm::vec3 eye = camera.eye();
  const glm::vec3 forward = camera.forward();
  std::vector<ElementDepth> elements;
  std::unordered_map<uint32_t, std::size_t> slot;
  for (std::size_t i = 0; i < scene.items.size(); ++i) {
    const DrawItem& item = scene.items[i];
    if (!drawable(item)) continue;
    // View depth of M*v is dot(M*v - eye, f) = dot(v, M3^T f) + dot(t - eye, f): one dot
    // product per vertex, for perspective and orthographic cameras alike.
    const glm::vec3 axis = glm::transpose(glm::mat3(item.model)) * forward;
    const float offset = glm::dot(glm::vec3(item.model[3]) - eye, forward);
    float nearest = std::numeric_limits<float>::max();
    for (const glm::vec3& p : item.mesh->positions()) nearest = std::min(nearest, glm::dot(p, axis));
    nearest += offset;
    auto [it, added] = slot.try_emplace(item.element, elements.size());
    if (added) elements.push_back({item.element, nearest, {}});
    ElementDepth& e = elements[it->second];
    e.nearest = std::min(e.nearest, nearest);
    e.items.push_back(i);
  }
  std::stable_sort(elements.begin(), elements.end(),
                   [](const ElementDepth& a, const ElementDepth& b) { return a.nearest > b.nearest; });
  return elements;
}

}  // namespace engine
