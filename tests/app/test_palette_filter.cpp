// The palette's find box (palette_filter.hpp).
#include <gtest/gtest.h>

#include "palette_filter.hpp"

namespace {

app::ComponentSummary component(std::string name, std::string model) {
  app::ComponentSummary c;
  c.name = std::move(name);
  c.model_name = std::move(model);
  return c;
}

}  // namespace

TEST(PaletteFilter, EveryWordMustAppearInTheNameOrTheModel) {
  const auto temple_top = component("Colonnaded temple top", "Colonnaded temple");
  const auto garage = component("building-garage bottom", "building-garage");
  EXPECT_TRUE(app::palette_matches(temple_top, ""));
  EXPECT_TRUE(app::palette_matches(temple_top, "   "));
  EXPECT_TRUE(app::palette_matches(temple_top, "temple top"));
  EXPECT_TRUE(app::palette_matches(temple_top, "TOP  Temple"));  // any order, any case, any spacing
  EXPECT_FALSE(app::palette_matches(temple_top, "temple bottom"));
  EXPECT_TRUE(app::palette_matches(garage, "garage"));
  EXPECT_FALSE(app::palette_matches(garage, "church"));
  // The model's name counts too: a component named apart from its model is found by it.
  EXPECT_TRUE(app::palette_matches(component("Spire", "Clock tower"), "clock"));
  // A word must appear within one field: the name and the model are not run together.
  EXPECT_FALSE(app::palette_matches(component("Spire top", "Clock tower"), "topclock"));
}
