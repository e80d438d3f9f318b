// Collage render styles ("3D Collage", section 6 and Figure 10): how a scene's elements are
// composed into the image. Chosen per frame, for either render target.
#pragma once

#include "engine/camera.hpp"
#include "engine/scene.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace engine {

enum class RenderStyle {
  /// Hidden-surface removal with one depth test over the whole scene.
  standard,
  /// Each element (the items sharing a DrawItem::element id) drawn whole, farthest nearest
  /// depth first, with no depth test between elements and the usual one within an element:
  /// intersecting elements look stacked like paper cut-outs. The grid is drawn first, under
  /// everything; lines and points are drawn last, on top.
  back_to_front,
  /// Standard, then darkened where the depth lies behind a nearer edge (Luft, Colditz and
  /// Deussen 2006, unsharp masking of the depth buffer), so intersections read as cut out.
  depth_darkening,
};

/// Parameters of RenderStyle::depth_darkening. Depth is linearised and scaled to the scene's
/// depth range (0 at its nearest point, 1 at its farthest and for the background), so the
/// look does not depend on the scene's size.
struct DepthDarkeningSettings {
  /// Radius of the Gaussian (3 sigma) as a fraction of the image height; kept to 1..64 pixels.
  float radius = 0.025f;
  /// Darkening per unit of (blurred depth - depth) below 0.
  float strength = 12.0f;
  /// Most a pixel is darkened (0: never, 1: down to black).
  float max_darkening = 0.75f;
  /// Also darken the background (and the grid on it) around the scene's silhouette, the halo
  /// of Luft et al.'s figures. Off: only surfaces are darkened, where they pass behind nearer
  /// ones, which is what makes intersections read as cut out, and the outline stays clean.
  bool darken_background = false;
};

struct RenderOptions {
  RenderStyle style = RenderStyle::standard;
  DepthDarkeningSettings depth_darkening;
};

/// "standard", "back-to-front", "depth-darkening" (what the CLI and scripts write).
std::string_view to_string(RenderStyle style);
/// The inverse of to_string(); nullopt for anything else.
std::optional<RenderStyle> parse_render_style(std::string_view text);

/// Distance along the view direction from the eye to the element's nearest vertex: the key
/// RenderStyle::back_to_front sorts elements by.
struct ElementDepth {
  uint32_t element = 0;
  float nearest = 0.0f;
  std::vector<std::size_t> items;  ///< indices into Scene::items, in scene order
};

/// The drawable items of `scene` grouped by element, farthest nearest depth first (ties keep
/// the order in which elements first appear). Exact: takes the minimum over every vertex.
std::vector<ElementDepth> elements_back_to_front(const Scene& scene, const Camera& camera);

}  // namespace engine
