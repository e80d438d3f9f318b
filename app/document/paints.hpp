// Texture mode's paints (paper 3.3.4): the surface textures a whole component
// can be painted with, by name (content/paint_textures.hpp draws them).
// "cement" is the default surface of texture mode, as in the paper's Figure 13.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec4.hpp>

#include "content/paint_textures.hpp"
#include "tools/polygon_mesh.hpp"

namespace app {

using Paint = content::PaintTexture;

[[nodiscard]] const std::vector<Paint>& paints();
/// nullptr for a name not in paints().
[[nodiscard]] const Paint* find_paint(const std::string& name);
/// The paint's average colour; nullopt for a name not in paints().
[[nodiscard]] std::optional<glm::vec4> paint_colour(const std::string& name);

/// The paint's image (drawn once per program run, then kept).
[[nodiscard]] const content::PaintImage& paint_image(const Paint& paint);

/// `mesh` as painted: every face one white material named "paint <name>"
/// with `texture_path` (for files that reference the image; empty when the
/// caller binds the texture itself), texture coordinates box-projected in the
/// mesh's own frame (so the pattern moves with the part) at the paint's real
/// size, bounded so that a part shows between 1 and 64 copies across its
/// largest extent whatever its units (bricks neither a part's size nor dust).
[[nodiscard]] tools::PolygonMesh painted_mesh(const tools::PolygonMesh& mesh, const Paint& paint,
                                              const std::string& texture_path = {});

}  // namespace app
