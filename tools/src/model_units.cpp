#include "tools/model_units.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace tools {

namespace {

struct NamedUnit {
  std::string_view symbol;
  std::string_view singular;
  std::string_view plural;
  double metres;
  bool named_back = true;  ///< describe_unit says it by name (few people think in decametres)
};

// Both spellings of metre: users write either.
constexpr std::array<NamedUnit, 9> kUnits{{
    {"m", "metre", "metres", 1.0},
    {"cm", "centimetre", "centimetres", 0.01},
    {"mm", "millimetre", "millimetres", 0.001},
    {"km", "kilometre", "kilometres", 1000.0},
    {"dm", "decimetre", "decimetres", 0.1, false},
    {"in", "inch", "inches", 0.0254},
    {"ft", "foot", "feet", 0.3048},
    {"yd", "yard", "yards", 0.9144},
    {"dam", "decametre", "decametres", 10.0, false},
}};

std::string american(std::string_view s) {
  std::string out(s);
  if (const auto at = out.find("metre"); at != std::string::npos) out.replace(at, 5, "meter");
  return out;
}

bool same_factor(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(std::abs(a), std::abs(b)); }

}  // namespace

double largest_extent(const Aabb& box) {
  const Vec3 size = box.size();
  return std::max({size.x, size.y, size.z});
}

ModelUnits choose_model_units(const Aabb& box, std::optional<double> stated_metres_per_unit) {
  if (box.empty()) throw std::invalid_argument("choose_model_units: the model has no vertices");
  const double extent = largest_extent(box);
  if (!std::isfinite(extent) || !(extent > 0.0))
    throw std::invalid_argument("choose_model_units: the model's bounding box is not finite or is a single point");
  const bool stated = stated_metres_per_unit && std::isfinite(*stated_metres_per_unit) && *stated_metres_per_unit > 0.0;
  const double base = stated ? *stated_metres_per_unit : 1.0;
  const double metres = extent * base;
  if (metres >= kMinBuildingMetres && metres <= kMaxBuildingMetres)
    return {base, stated ? UnitBasis::file : UnitBasis::assumed};
  const double k = std::round(std::log10(kTypicalBuildingMetres / metres));
  return {base * std::pow(10.0, k), UnitBasis::from_size};
}

double parse_metres_per_unit(std::string_view text) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const NamedUnit& u : kUnits)
    if (lower == u.symbol || lower == u.singular || lower == u.plural || lower == american(u.singular) ||
        lower == american(u.plural))
      return u.metres;
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec == std::errc() && ptr == end && std::isfinite(value) && value > 0.0) return value;
  throw std::invalid_argument("'" + std::string(text) +
                              "' is not a unit: use m, cm, mm, km, in, ft or yd, or the metres one unit is "
                              "(a positive number, such as 0.3048)");
}

std::string describe_unit(double metres_per_unit) {
  for (const NamedUnit& u : kUnits)
    if (u.named_back && same_factor(metres_per_unit, u.metres)) return std::string(u.singular);
  char buffer[32];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, metres_per_unit);
  return "1 unit = " + std::string(buffer, ec == std::errc() ? ptr : buffer) + " m";
}

}  // namespace tools
