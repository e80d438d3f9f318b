// Every shared real model imports with the face count Assimp stores for it.
//
// The expected counts are the "stored faces" column of models/README.md,
// re-checked with `assimp info -r FILE` (Assimp 5.2.5): what Assimp reads
// without post-processing, each mesh counted once.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include "test_support.hpp"
#include "tools/edge_topology.hpp"
#include "tools/mesh_io.hpp"
#include "tools/triangulate.hpp"

namespace {

struct ModelCase {
  const char* file;
  std::size_t stored_faces;   // `assimp info -r` "Faces"
  std::size_t file_polygons;  // polygons after node instancing (COLLADA instances meshes)
  // README "degen." column: degenerate triangles after triangulation and
  // welding at 1e-6 of the diagonal. Every face our exact welding collapses
  // yields at least one of those, so it bounds the faces we drop.
  std::size_t degenerate_triangles;
  std::size_t unique_positions;  // README, after welding at 1e-6 of the diagonal
  bool has_uvs;               // the format and file carry texture coordinates
};

// UVs as the files store them: Kenney's FBX have a LayerElementUV, the
// drummyfish DAE has TEXCOORD inputs; Building1_Large.gltf has no TEXCOORD
// attribute, the Quaternius FBX no UV layer, STL and this PLY none at all.
const ModelCase kModels[] = {
    {"kenney-city-builder/building-small-a.glb", 452, 452, 12, 266, true},
    {"kenney-city-builder/building-small-c.glb", 834, 834, 17, 452, true},
    {"kenney-city-builder/building-garage.glb", 196, 196, 1, 127, true},
    {"kenney-castle-kit/towerSquareBase.fbx", 32, 32, 0, 16, true},
    {"kenney-castle-kit/towerSquareMidWindows.fbx", 760, 760, 16, 192, true},
    {"kenney-castle-kit/towerSquareRoof.fbx", 146, 146, 1, 72, true},
    {"kenney-castle-kit/wall.fbx", 148, 148, 0, 76, true},
    {"kenney-castle-kit/wallDoor.fbx", 888, 888, 4, 228, true},
    {"quaternius-pantheon/Pantheon.fbx", 2242, 2242, 13, 2408, false},
    {"quaternius-japanese-temple/JapaneseTemple.fbx", 2466, 2466, 0, 2578, false},
    {"quaternius-house1/House1.fbx", 14188, 14188, 0, 14801, false},
    {"drummyfish-houses/houses.3ds", 7846, 7846, 0, 4850, true},
    {"drummyfish-houses/houses.dae", 5256, 7846, 0, 4850, true},
    {"drummyfish-house2/house2_baked.obj", 598, 598, 2, 668, true},
    {"rauma-town-hall/rauma_town_hall.glb", 3908, 3908, 0, 2291, true},
    {"castle-village/medieval_castle_with_village.glb", 49704, 49704, 62, 30264, true},
    {"sauerbraten-pandora/pandora.obj", 60810, 60810, 116, 35780, true},
    {"quaternius-egyptian-temple-stl/EgyptianTemple.stl", 1582, 1582, 17, 792, false},
    {"quaternius-mayan-temple-ply/MayanTemple.ply", 508, 508, 0, 480, false},
    {"quaternius-building1-large-gltf/Building1_Large.gltf", 41788, 41788, 28, 21967, false},
};

void PrintTo(const ModelCase& c, std::ostream* os) { *os << c.file; }

class RealModel : public ::testing::TestWithParam<ModelCase> {};

TEST_P(RealModel, ImportsWithStoredFaceCountAndSaneGeometry) {
  REQUIRE_MODELS();
  const ModelCase& c = GetParam();
  const auto path = testsupport::model_path(c.file);
  const tools::ImportedModel model = tools::import_mesh(path);
  const tools::ImportReport& r = model.report;
  const tools::PolygonMesh& mesh = model.mesh;

  EXPECT_EQ(r.stored_faces, c.stored_faces);
  EXPECT_EQ(r.instanced_faces, c.file_polygons);
  // Faces are only ever dropped for collapsing under welding, and counted.
  // (pandora.obj drops 116, EgyptianTemple.stl 8, Building1_Large.gltf 16:
  // triangles with a repeated position; the mesh's face count is then the
  // stored count minus those, and instanced_faces keeps the stored count.)
  EXPECT_EQ(mesh.face_count() + r.dropped_degenerate_faces, r.instanced_faces);
  EXPECT_LE(r.dropped_degenerate_faces, c.degenerate_triangles);

  // Welding only merges: never more vertices than Assimp gave.
  EXPECT_LE(mesh.vertex_count(), r.vertices_before_weld);
  EXPECT_GT(mesh.vertex_count(), 3u);

  for (const tools::Vec3& p : mesh.positions())
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
  const tools::Aabb box = mesh.bounding_box();
  ASSERT_FALSE(box.empty());
  EXPECT_GT(box.diagonal(), 0.0);
  EXPECT_LT(box.diagonal(), 1e6);
  // A building has extent in at least two directions.
  const tools::Vec3 size = box.size();
  int extended = (size.x > 1e-3 * box.diagonal()) + (size.y > 1e-3 * box.diagonal()) + (size.z > 1e-3 * box.diagonal());
  EXPECT_GE(extended, 2);

  EXPECT_EQ(mesh.has_uvs(), c.has_uvs);
  if (mesh.has_uvs()) {
    EXPECT_EQ(mesh.corner_uvs().size(), mesh.corner_count());
    for (const tools::Vec2& uv : mesh.corner_uvs()) ASSERT_TRUE(std::isfinite(uv.x) && std::isfinite(uv.y));
  }
  for (tools::PolygonMesh::Index f = 0; f < mesh.face_count(); ++f) ASSERT_LT(mesh.face_material(f), mesh.materials().size());

  // Triangulation yields valence-2 triangles per face.
  const tools::Triangulation tri = tools::triangulate(mesh);
  EXPECT_EQ(tri.triangles.size(), mesh.triangle_count());
}

TEST_P(RealModel, ToleranceWeldingMatchesTheReadmeUniquePositions) {
  REQUIRE_MODELS();
  const ModelCase& c = GetParam();
  const auto path = testsupport::model_path(c.file);
  const tools::ImportedModel exact = tools::import_mesh(path);
  tools::ImportOptions options;
  options.weld_tolerance = 1e-6;
  const tools::ImportedModel welded = tools::import_mesh(path, options);
  // Exact welding never merges more than tolerant welding.
  EXPECT_LE(welded.mesh.vertex_count(), exact.mesh.vertex_count());
  EXPECT_GE(exact.mesh.vertex_count(), c.unique_positions);
  // The README's count used its own clustering; which of several nearby
  // vertices represents a cluster may differ, so allow 2%.
  const double diff = std::abs(double(welded.mesh.vertex_count()) - double(c.unique_positions));
  EXPECT_LE(diff, 0.02 * double(c.unique_positions)) << welded.mesh.vertex_count() << " vs " << c.unique_positions;
  EXPECT_LE(tools::build_edge_topology(welded.mesh).boundary_edge_count(),
            tools::build_edge_topology(exact.mesh).boundary_edge_count());
}

std::string model_name(const ::testing::TestParamInfo<ModelCase>& info) {
  std::string name = std::filesystem::path(info.param.file).stem().string();
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name + "_" + std::filesystem::path(info.param.file).extension().string().substr(1);
}

INSTANTIATE_TEST_SUITE_P(SharedModels, RealModel, ::testing::ValuesIn(kModels), model_name);

TEST(RealModels, EveryModelInTheFolderIsCovered) {
  REQUIRE_MODELS();
  std::set<std::string> listed;
  for (const ModelCase& c : kModels) listed.insert(c.file);
  for (const auto& file : testsupport::model_files()) {
    const std::string rel = std::filesystem::relative(file, testsupport::models_dir()).generic_string();
    EXPECT_TRUE(listed.count(rel)) << rel << " is in the models folder but not tested";
  }
}

}  // namespace
