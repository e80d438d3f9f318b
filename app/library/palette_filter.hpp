// Finding components in the palette by what the user types.
#pragma once

#include <string_view>

#include "component_library.hpp"

namespace app {

/// Whether a palette entry matches a query: every word of it appears,
/// ignoring case, in the component's name or its source model's name (so
/// "temple top" finds "Colonnaded temple top"). An empty query matches all.
[[nodiscard]] bool palette_matches(const ComponentSummary& component, std::string_view query);

}  // namespace app
