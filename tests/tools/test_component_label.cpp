#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mesh_corpus.hpp"
#include "tools/component_label.hpp"
#include "tools/cut_by_plane.hpp"

namespace {

using tools::ComponentLabel;
using tools::LabelCut;
using tools::Vec3;

TEST(ComponentLabel, StringsRoundTrip) {
  for (ComponentLabel l : {ComponentLabel::central, ComponentLabel::top, ComponentLabel::bottom, ComponentLabel::side})
    EXPECT_EQ(tools::component_label_from_string(tools::to_string(l)), l);
  EXPECT_EQ(tools::to_string(ComponentLabel::top), "top");
  EXPECT_FALSE(tools::component_label_from_string("Top").has_value());
  EXPECT_FALSE(tools::component_label_from_string("").has_value());
  EXPECT_FALSE(tools::component_label_from_string("roof").has_value());
}

TEST(ComponentLabel, HorizontalCutsGiveTopBottomCentral) {
  const Vec3 centre(0, 5, 0);
  const std::vector<LabelCut> above{{{0, 8, 0}, {0, 1, 0}, true}};
  const std::vector<LabelCut> below{{{0, 2, 0}, {0, 1, 0}, false}};
  // Normal pointing down: the component behind it is above the plane.
  const std::vector<LabelCut> above_flipped{{{0, 8, 0}, {0, -1, 0}, false}};
  const std::vector<LabelCut> between{{{0, 2, 0}, {0, 1, 0}, true}, {{0, 8, 0}, {0, 1, 0}, false}};
  EXPECT_EQ(tools::suggest_component_label(above, centre), ComponentLabel::top);
  EXPECT_EQ(tools::suggest_component_label(above_flipped, centre), ComponentLabel::top);
  EXPECT_EQ(tools::suggest_component_label(below, centre), ComponentLabel::bottom);
  EXPECT_EQ(tools::suggest_component_label(between, centre), ComponentLabel::central);
  EXPECT_EQ(tools::suggest_component_label({}, centre), ComponentLabel::central);
}

TEST(ComponentLabel, SideCutsAndTilt) {
  const Vec3 centre(0, 5, 0);
  // A wing cut off at x = 3: the piece at x > 3 is the side piece, the rest is not.
  const std::vector<LabelCut> wing{{{3, 0, 0}, {1, 0, 0}, true}};
  const std::vector<LabelCut> rest{{{3, 0, 0}, {1, 0, 0}, false}};
  EXPECT_EQ(tools::suggest_component_label(wing, centre), ComponentLabel::side);
  EXPECT_EQ(tools::suggest_component_label(rest, centre), ComponentLabel::central);
  // A roof cut tilted 20 degrees is still horizontal; at 50 degrees it is a side cut.
  const double t20 = 20.0 * 3.14159265358979 / 180.0, t50 = 50.0 * 3.14159265358979 / 180.0;
  const std::vector<LabelCut> tilted{{{0, 8, 0}, {std::sin(t20), std::cos(t20), 0}, true}};
  const std::vector<LabelCut> steep{{{4, 8, 0}, {std::sin(t50), std::cos(t50), 0}, true}};
  EXPECT_EQ(tools::suggest_component_label(tilted, centre), ComponentLabel::top);
  EXPECT_EQ(tools::suggest_component_label(steep, centre), ComponentLabel::side);
}

TEST(ComponentLabel, LabelsTheThreePiecesOfAGeneratedTower) {
  // Cut a tower twice horizontally and label the pieces from where they lie.
  const auto tower = testcorpus::voxel_mesh(testcorpus::tower_with_hole(4, 9));
  const Vec3 centre = tower.bounding_box().center();
  const tools::CutPlane low{{0, 3, 0}, {0, 1, 0}, std::nullopt}, high{{0, 6, 0}, {0, 1, 0}, std::nullopt};
  const auto first = tools::cut_by_plane(tower, low);
  const auto second = tools::cut_by_plane(first.front, high);
  ASSERT_GT(first.back.face_count(), 0u);
  ASSERT_GT(second.front.face_count(), 0u);
  ASSERT_GT(second.back.face_count(), 0u);
  EXPECT_EQ(tools::suggest_component_label(std::vector<LabelCut>{{low.point, low.normal, false}}, centre),
            ComponentLabel::bottom);
  EXPECT_EQ(tools::suggest_component_label(
                std::vector<LabelCut>{{low.point, low.normal, true}, {high.point, high.normal, false}}, centre),
            ComponentLabel::central);
  EXPECT_EQ(tools::suggest_component_label(
                std::vector<LabelCut>{{low.point, low.normal, true}, {high.point, high.normal, true}}, centre),
            ComponentLabel::top);
}

}  // namespace
