// The length unit of a model file. Downloaded buildings come in metres,
// centimetres, millimetres, inches or a game's own unit, and most formats do
// not say which (OBJ, STL, PLY, 3DS); a collage of parts from two of them at
// their file sizes can put a spire a hundredth of a roof's width on it. The
// library brings every model to metres once, when it is added, so parts of
// any two buildings arrive in proportion, and paints are laid at real size.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "tools/polygon_mesh.hpp"

namespace tools {

/// How a model's unit was decided, for telling the user.
enum class UnitBasis {
  given,      ///< the user named it
  file,       ///< the file states it (glTF is metres; FBX says its unit)
  assumed,    ///< the file states none: taken as metres, which gives a building's size
  from_size,  ///< what the file states (or metres) gives no building's size: a power of ten that does
};

struct ModelUnits {
  double metres_per_unit = 1.0;
  UnitBasis basis = UnitBasis::assumed;
};

/// A building's size, in metres, across its largest bounding-box extent:
/// what choose_model_units accepts as stated. Outside it a file's unit is
/// taken to be wrong (a 4 km town hall, a garage of 55 cm).
inline constexpr double kMinBuildingMetres = 2.0;
inline constexpr double kMaxBuildingMetres = 500.0;
/// The size a guessed unit brings a model nearest to (in ratio).
inline constexpr double kTypicalBuildingMetres = 30.0;

/// The largest of the box's three extents (0 for an empty box): the size
/// the unit is judged by.
[[nodiscard]] double largest_extent(const Aabb& box);

/// Decides the unit of a model of bounding box `box`.
///
/// The stated unit (else metres) is kept when it makes the model's largest
/// extent between kMinBuildingMetres and kMaxBuildingMetres; otherwise the
/// power of ten times it that brings that extent nearest to
/// kTypicalBuildingMetres (a model 4000 units across, stated or taken as
/// metres, becomes centimetres: 40 m).
/// \pre `box` is finite and not empty; `stated_metres_per_unit`, if given, is
///      finite and positive (anything else counts as not stated).
/// \throw std::invalid_argument when the box is empty, not finite or a point.
[[nodiscard]] ModelUnits choose_model_units(const Aabb& box, std::optional<double> stated_metres_per_unit);

/// Parses a unit a user names: "m", "cm", "mm", "km", "in", "ft", "yd" (also
/// spelled out: "metre", "meter", "centimetres", "inch", "feet", ...), or a
/// positive number of metres per unit ("0.3048").
/// \throw std::invalid_argument naming the text and what is accepted.
[[nodiscard]] double parse_metres_per_unit(std::string_view text);

/// The unit in words: "metre", "centimetre", "millimetre", "kilometre",
/// "inch", "foot", "yard", or "1 unit = 0.1 m" for any other factor.
[[nodiscard]] std::string describe_unit(double metres_per_unit);

}  // namespace tools
