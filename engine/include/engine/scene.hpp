// What to draw: mesh instances, lines, points, ground grid and lighting. Plain data that
// the app rebuilds or edits freely between frames; the renderer reads it each frame.
#pragma once

#include "engine/camera.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace engine {

class GpuMesh;
class Texture;

struct DrawItem {
  const GpuMesh* mesh = nullptr;  ///< must outlive the frames that draw it
  glm::mat4 model{1.0f};  ///< items with a singular or non-finite matrix are not drawn
  glm::vec4 colour{0.8f, 0.8f, 0.8f, 1.0f};  ///< multiplied with vertex colour and texture (opaque: alpha unused)
  const Texture* texture = nullptr;          ///< optional base-colour texture (vertex uv)
  bool visible = true;
  bool wireframe = false;  ///< overlay the mesh's edges (its edge list, else its triangle edges)
  glm::vec4 wireframe_colour{0.05f, 0.05f, 0.05f, 1.0f};
  /// Items with the same id are one element (one object of a collage, however many
  /// materials it is drawn with): RenderStyle::back_to_front orders and draws whole elements.
  uint32_t element = 0;
};

/// Whether the renderer draws `item`: visible, with a mesh, and a model matrix that can be
/// inverted for lighting (a singular or non-finite one, scale 0 or NaN from upstream, is skipped).
bool drawable(const DrawItem& item);

struct LineVertex {
  glm::vec3 position{0.0f};
  glm::vec4 colour{0.0f, 0.0f, 0.0f, 1.0f};
};

struct GridSettings {
  bool visible = true;
  float spacing = 1.0f;  ///< world units between minor lines (coarsened by major_every when too dense)
  int major_every = 10;  ///< every n-th line is drawn stronger
  float extent = 0.0f;   ///< half size of the grid square; 0: 3 camera distances (what the far plane allows)
  glm::vec4 minor_colour{0.4f, 0.4f, 0.43f, 0.45f};
  glm::vec4 major_colour{0.3f, 0.3f, 0.33f, 0.8f};
};

/// Directional light plus hemisphere ambient (sky colour from above, ground colour from below).
struct Lighting {
  glm::vec3 direction_to_light = glm::normalize(glm::vec3(0.4f, 1.0f, 0.6f));
  glm::vec3 light_colour{0.75f};
  glm::vec3 sky_colour{0.45f, 0.47f, 0.5f};
  glm::vec3 ground_colour{0.2f, 0.19f, 0.18f};
};

struct Scene {
  std::vector<DrawItem> items;
  std::vector<LineVertex> lines;   ///< pairs of endpoints (line list)
  std::vector<LineVertex> points;  ///< drawn as screen-space squares
  float line_width = 2.0f;         ///< pixels (clamped to the device limit)
  float point_size = 8.0f;         ///< pixels
  bool lines_on_top = false;       ///< lines/points ignore depth (e.g. control points)
  GridSettings grid;
  Lighting lighting;
  glm::vec4 background{0.62f, 0.64f, 0.67f, 1.0f};

  /// Bounds of the visible items, lines and points in world space (invalid when there are none).
  Bounds bounds() const;
};

}  // namespace engine
