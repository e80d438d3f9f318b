#include "paints.hpp"

namespace app {

const std::vector<Paint>& paints() {
  static const std::vector<Paint> all = {
      {"cement", {0.62f, 0.61f, 0.58f, 1.0f}},     {"brick", {0.66f, 0.33f, 0.25f, 1.0f}},
      {"stone", {0.78f, 0.75f, 0.68f, 1.0f}},      {"sandstone", {0.84f, 0.72f, 0.52f, 1.0f}},
      {"marble", {0.93f, 0.92f, 0.90f, 1.0f}},     {"plaster", {0.93f, 0.90f, 0.82f, 1.0f}},
      {"wood", {0.50f, 0.34f, 0.20f, 1.0f}},       {"roof-tile", {0.55f, 0.22f, 0.16f, 1.0f}},
      {"slate", {0.30f, 0.32f, 0.36f, 1.0f}},      {"copper", {0.42f, 0.66f, 0.58f, 1.0f}},
      {"steel", {0.45f, 0.47f, 0.50f, 1.0f}},      {"glass", {0.45f, 0.62f, 0.72f, 1.0f}},
  };
  return all;
}

std::optional<glm::vec4> paint_colour(const std::string& name) {
  for (const Paint& p : paints())
    if (p.name == name) return p.colour;
  return std::nullopt;
}

}  // namespace app
