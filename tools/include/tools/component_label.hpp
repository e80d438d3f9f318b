// The four kinds of component (paper, section 3.2.1): where a piece sat in
// the model it was cut from. The collage browser shows one kind at a time and
// matches tops with bottoms, so a good first guess saves the user clicks; the
// guess is only a suggestion, and the app stores whatever the user picks.
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "tools/polygon_mesh.hpp"

namespace tools {

enum class ComponentLabel { central, top, bottom, side };

/// "central", "top", "bottom", "side".
[[nodiscard]] std::string_view to_string(ComponentLabel label);
/// Inverse of to_string (exact, lower case); empty for anything else.
[[nodiscard]] std::optional<ComponentLabel> component_label_from_string(std::string_view text);

/// One cut that made a component: the plane, and on which side of it the
/// component lies.
struct LabelCut {
  Vec3 point{0.0};
  Vec3 normal{0.0, 1.0, 0.0};
  bool component_in_front = true;  ///< the component is on the side the normal points to
};

/// Suggests a label from the cuts that made a component, in a y-up world.
///
/// A cut counts as horizontal when its normal is within `max_tilt_degrees` of
/// the y axis, otherwise as vertical (a side cut).
/// - Cut off by a vertical plane, on the side away from the source model's
///   centre: side.
/// - Above some horizontal cut and below another: central.
/// - Only above horizontal cuts: top; only below: bottom.
/// - No cut decides (none, or only vertical cuts keeping the centre): central.
/// \param source_centre centre of the model the component came from (e.g. its
///        bounding-box centre), to tell the piece cut off from the rest.
/// \pre plane normals non-zero (a zero normal is ignored).
[[nodiscard]] ComponentLabel suggest_component_label(std::span<const LabelCut> cuts, const Vec3& source_centre,
                                                     double max_tilt_degrees = 30.0);

}  // namespace tools
