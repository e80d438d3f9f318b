// Ground grid line generation (pure geometry, no Vulkan).
#include <engine/grid.hpp>
#include <engine/mesh.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace engine;

namespace {

Camera camera_at(float distance, glm::vec3 target = glm::vec3(0.0f)) {
  Camera c;
  c.set_preset(ViewPreset::Iso);
  c.target = target;
  c.distance = distance;
  c.scene_radius = 1.0f;
  return c;
}

/// Distinct x positions of the lines running along z (constant x).
std::set<long long> line_positions_x(const std::vector<LineVertex>& v, float unit) {
  std::set<long long> xs;
  for (std::size_t i = 0; i + 1 < v.size(); i += 2)
    if (v[i].position.x == v[i + 1].position.x) xs.insert(std::llround(v[i].position.x / unit));
  return xs;
}

TEST(Grid, LiesOnTheGroundAsPairsAndFadesOutAtTheEdge) {
  GridSettings g;
  const std::vector<LineVertex> v = make_grid_lines(g, camera_at(10.0f), 720.0f);
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v.size() % 2, 0u);
  float centre_alpha = 0.0f, edge_alpha = 1.0f;
  const float extent = 30.0f;  // 3 camera distances
  for (const LineVertex& p : v) {
    EXPECT_EQ(p.position.y, 0.0f);
    EXPECT_LE(std::abs(p.position.x), extent + 1e-3f);
    EXPECT_LE(std::abs(p.position.z), extent + 1e-3f);
    const float r = std::hypot(p.position.x, p.position.z);
    if (r < 0.3f * extent) centre_alpha = std::max(centre_alpha, p.colour.a);
    if (r > 0.99f * extent) edge_alpha = std::min(edge_alpha, p.colour.a);
  }
  EXPECT_GT(centre_alpha, 0.4f);
  EXPECT_LT(edge_alpha, 0.05f);
}

TEST(Grid, SpacingCoarsensWithDistanceSoLinesStayApart) {
  GridSettings g;  // spacing 1, major every 10
  // Near: 1-unit lines are many pixels apart and are kept.
  EXPECT_TRUE(line_positions_x(make_grid_lines(g, camera_at(5.0f), 720.0f), 1.0f).count(1));
  // Far: 1-unit lines would be about a pixel apart; only multiples of 10 remain.
  const auto far = line_positions_x(make_grid_lines(g, camera_at(400.0f), 720.0f), 1.0f);
  ASSERT_FALSE(far.empty());
  for (long long x : far) EXPECT_EQ(x % 10, 0) << x;
  // Never more than the cap, whatever the extent.
  g.extent = 1e6f;
  EXPECT_LE(line_positions_x(make_grid_lines(g, camera_at(5.0f), 720.0f), 1.0f).size(), 201u);
}

TEST(Grid, AxesAreColouredAndMajorLinesStronger) {
  GridSettings g;
  const std::vector<LineVertex> v = make_grid_lines(g, camera_at(20.0f, {3.0f, 0.0f, -4.0f}), 720.0f);
  bool red_x_axis = false, blue_z_axis = false;
  float major_alpha = 0.0f, minor_alpha = 0.0f;
  for (std::size_t i = 0; i + 1 < v.size(); i += 2) {
    const LineVertex& a = v[i];
    const bool along_x = a.position.z == v[i + 1].position.z;
    const float offset = along_x ? a.position.z : a.position.x;
    if (std::abs(offset) < 1e-4f) {
      if (along_x) red_x_axis = red_x_axis || (a.colour.r > 0.5f && a.colour.b < 0.5f);
      else blue_z_axis = blue_z_axis || (a.colour.b > 0.5f && a.colour.r < 0.5f);
    } else if (std::abs(std::fmod(offset, 10.0f)) < 1e-3f) {
      major_alpha = std::max(major_alpha, a.colour.a);
    } else {
      minor_alpha = std::max(minor_alpha, a.colour.a);
    }
  }
  EXPECT_TRUE(red_x_axis);
  EXPECT_TRUE(blue_z_axis);
  EXPECT_GT(major_alpha, minor_alpha);
}

TEST(Grid, DegenerateSettingsGiveNoLines) {
  GridSettings g;
  g.spacing = 0.0f;
  EXPECT_TRUE(make_grid_lines(g, camera_at(10.0f), 720.0f).empty());
  g.spacing = std::nanf("");
  EXPECT_TRUE(make_grid_lines(g, camera_at(10.0f), 720.0f).empty());
  g.spacing = 1.0f;
  EXPECT_TRUE(make_grid_lines(g, camera_at(10.0f), 0.0f).empty());
}

TEST(NormalRepair, MissingNormalsBecomeFaceNormalsAndGoodOnesStay) {
  MeshData m;
  // A quad in the plane z = 2 (two triangles, counter-clockwise seen from +z), no normals.
  for (glm::vec3 p : {glm::vec3(0, 0, 2), glm::vec3(1, 0, 2), glm::vec3(1, 1, 2), glm::vec3(0, 1, 2)})
    m.vertices.push_back({p, glm::vec3(0.0f)});
  m.indices = {0, 1, 2, 0, 2, 3};
  std::vector<Vertex> fixed = with_usable_normals(m);
  ASSERT_EQ(fixed.size(), 4u);
  for (const Vertex& v : fixed) EXPECT_NEAR(glm::distance(v.normal, glm::vec3(0, 0, 1)), 0.0f, 1e-6f);

  m.vertices[1].normal = {1, 0, 0};  // a usable one is kept as it is
  m.vertices[3].normal = {std::nanf(""), 0, 0};
  fixed = with_usable_normals(m);
  EXPECT_EQ(fixed[1].normal, glm::vec3(1, 0, 0));
  EXPECT_NEAR(glm::distance(fixed[3].normal, glm::vec3(0, 0, 1)), 0.0f, 1e-6f);

  for (Vertex& v : m.vertices) v.normal = {0, 1, 0};
  EXPECT_TRUE(with_usable_normals(m).empty()) << "nothing to repair: no copy";
}

}  // namespace
