// Texture mode's paints (paper 3.3.4): what a whole component can be painted
// with, by name. "cement" is the default surface of texture mode, as in the
// paper's Figure 13.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

namespace app {

struct Paint {
  std::string name;
  glm::vec4 colour;
};

[[nodiscard]] const std::vector<Paint>& paints();
/// nullopt for a name not in paints().
[[nodiscard]] std::optional<glm::vec4> paint_colour(const std::string& name);

}  // namespace app
