// GpuMesh input checks and the generated meshes.
#include "engine_test_support.hpp"

#include <cmath>
#include <limits>

using namespace engine;

namespace {

class Mesh : public enginetest::EngineTest {};

TEST_F(Mesh, BoxAndSphereHaveConsistentTopologyAndBounds) {
  const MeshData box = make_box(glm::vec3(-1, 0, 2), glm::vec3(3, 1, 4));
  EXPECT_EQ(box.vertices.size(), 24u);
  EXPECT_EQ(box.indices.size(), 36u);
  EXPECT_EQ(box.edge_indices.size(), 48u);
  // Every box triangle's winding agrees with its face normal (counter-clockwise from outside).
  for (std::size_t t = 0; t < box.indices.size(); t += 3) {
    const Vertex& a = box.vertices[box.indices[t]];
    const Vertex& b = box.vertices[box.indices[t + 1]];
    const Vertex& c = box.vertices[box.indices[t + 2]];
    EXPECT_GT(glm::dot(glm::cross(b.position - a.position, c.position - a.position), a.normal), 0.0f);
  }
  GpuMesh gpu(context(), box);
  EXPECT_EQ(gpu.triangle_count(), 12u);
  EXPECT_EQ(gpu.bounds().min, glm::vec3(-1, 0, 2));
  EXPECT_EQ(gpu.bounds().max, glm::vec3(3, 1, 4));

  const MeshData sphere = make_sphere(glm::vec3(1.0f), 2.0f, 8, 12);
  EXPECT_EQ(sphere.indices.size(), 8u * 12u * 6u);
  for (const Vertex& v : sphere.vertices) EXPECT_NEAR(glm::length(v.position - glm::vec3(1.0f)), 2.0f, 1e-5f);
}

TEST_F(Mesh, BadInputIsRejectedWithAReason) {
  MeshData data = make_box(glm::vec3(0), glm::vec3(1));
  MeshData empty;
  EXPECT_THROW(GpuMesh(context(), empty), std::invalid_argument);

  MeshData bad_index = data;
  bad_index.indices[5] = 999;
  try {
    GpuMesh mesh(context(), bad_index);
    ADD_FAILURE() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("999"), std::string::npos) << e.what();
  }

  MeshData nan = data;
  nan.vertices[3].position.y = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(GpuMesh(context(), nan), std::invalid_argument);

  MeshData partial = data;
  partial.indices.pop_back();
  EXPECT_THROW(GpuMesh(context(), partial), std::invalid_argument);

  MeshData odd_edges = data;
  odd_edges.edge_indices.pop_back();
  EXPECT_THROW(GpuMesh(context(), odd_edges), std::invalid_argument);

  EXPECT_THROW(make_sphere(glm::vec3(0), 1.0f, 1, 2), std::invalid_argument);
  EXPECT_THROW(Texture(context(), 2, 2, std::vector<uint8_t>(3)), std::invalid_argument);
}

}  // namespace
