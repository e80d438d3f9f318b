#include "tools/component_label.hpp"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace tools {

std::string_view to_string(ComponentLabel label) {
  switch (label) {
    case ComponentLabel::central: return "central";
    case ComponentLabel::top: return "top";
    case ComponentLabel::bottom: return "bottom";
    case ComponentLabel::side: return "side";
  }
  return "central";
}

std::optional<ComponentLabel> component_label_from_string(std::string_view text) {
  for (ComponentLabel l : {ComponentLabel::central, ComponentLabel::top, ComponentLabel::bottom, ComponentLabel::side})
    if (text == to_string(l)) return l;
  return std::nullopt;
}

ComponentLabel suggest_component_label(std::span<const LabelCut> cuts, const Vec3& source_centre,
                                       double max_tilt_degrees) {
  const double min_vertical = std::cos(max_tilt_degrees * std::numbers::pi / 180.0);
  bool above = false, below = false;
  for (const LabelCut& cut : cuts) {
    const double len = glm::length(cut.normal);
    if (!(len > 0.0) || !std::isfinite(len)) continue;
    const Vec3 n = cut.normal / len;
    if (std::abs(n.y) >= min_vertical) {
      // The component is above the plane when it lies on the side of +y.
      (cut.component_in_front == (n.y > 0.0) ? above : below) = true;
      continue;
    }
    // A side cut: the piece on the far side from the model's centre is the one cut off.
    const bool centre_in_front = glm::dot(source_centre - cut.point, n) > 0.0;
    if (centre_in_front != cut.component_in_front) return ComponentLabel::side;
  }
  if (above && below) return ComponentLabel::central;
  if (above) return ComponentLabel::top;
  if (below) return ComponentLabel::bottom;
  return ComponentLabel::central;
}

}  // namespace tools
