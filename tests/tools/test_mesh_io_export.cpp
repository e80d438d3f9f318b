// Export and round trips: export, import again, compare.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <string>

#include <glm/geometric.hpp>

#include "test_support.hpp"
#include "tools/edge_topology.hpp"
#include "tools/mesh_io.hpp"
#include "tools/triangulate.hpp"

namespace fs = std::filesystem;
using tools::PolygonMesh;
using tools::Vec2;
using tools::Vec3;

namespace {

// A closed house: 2 x 1 box of height 1 with a gable roof (ridge at 1.5).
// Five quads and two pentagons; volume 2 + 0.5.
struct House {
  PolygonMesh mesh;
  fs::path texture;
};

House make_house(const fs::path& dir) {
  House h;
  PolygonMesh& m = h.mesh;
  const Vec3 p[10] = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0},     {0, 0, 1},
                      {2, 0, 1}, {2, 1, 1}, {0, 1, 1}, {0, 0.5, 1.5}, {2, 0.5, 1.5}};
  for (const Vec3& v : p) m.add_vertex(v);
  fs::create_directories(dir / "tex");
  h.texture = dir / "tex" / "tiles.png";
  testsupport::write_bytes(h.texture, testsupport::png_bytes(2, 2));
  const auto plaster = m.add_material({"plaster", {0.9f, 0.8f, 0.7f, 1.0f}, ""});
  const auto tiles = m.add_material({"tiles", {0.6f, 0.2f, 0.1f, 1.0f}, h.texture.string()});
  m.add_face({0, 3, 2, 1}, plaster);     // bottom, facing -z
  m.add_face({0, 1, 5, 4}, plaster);     // wall y=0
  m.add_face({2, 3, 7, 6}, plaster);     // wall y=1
  m.add_face({4, 5, 9, 8}, tiles);       // roof, y<0.5 side
  m.add_face({6, 7, 8, 9}, tiles);       // roof, y>0.5 side
  m.add_face({0, 4, 8, 7, 3}, plaster);  // gable x=0
  m.add_face({1, 2, 6, 9, 5}, plaster);  // gable x=2
  // Per-face planar uvs, so the uvs differ between faces at shared vertices.
  std::vector<Vec2> uvs;
  for (PolygonMesh::Index f = 0; f < m.face_count(); ++f)
    for (auto v : m.face(f)) uvs.emplace_back(0.25 * p[v].x + 0.01 * f, 0.5 * p[v].y + p[v].z);
  m.set_corner_uvs(uvs);
  return h;
}

// Signed volume enclosed by the (closed) mesh: positive when faces wind
// counter-clockwise seen from outside, so it checks orientation too.
double signed_volume(const PolygonMesh& m) {
  const tools::Triangulation t = tools::triangulate(m);
  double v = 0;
  for (const auto& tri : t.triangles)
    v += glm::dot(m.position(tri[0]), glm::cross(m.position(tri[1]), m.position(tri[2]))) / 6.0;
  return v;
}

std::map<std::size_t, std::size_t> valence_histogram(const PolygonMesh& m) {
  std::map<std::size_t, std::size_t> h;
  for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) ++h[m.valence(f)];
  return h;
}

// Face of `m` whose centroid is at c, or -1.
int face_at(const PolygonMesh& m, const Vec3& c) {
  for (PolygonMesh::Index f = 0; f < m.face_count(); ++f)
    if (glm::length(m.face_centroid(f) - c) < 1e-5) return static_cast<int>(f);
  return -1;
}

void expect_same_positions(const PolygonMesh& a, const PolygonMesh& b) {
  ASSERT_EQ(a.vertex_count(), b.vertex_count());
  const tools::Aabb ba = a.bounding_box(), bb = b.bounding_box();
  const double eps = 1e-6 * std::max(1.0, ba.diagonal());  // float precision
  EXPECT_LT(glm::length(ba.min - bb.min), eps);
  EXPECT_LT(glm::length(ba.max - bb.max), eps);
  for (const Vec3& p : a.positions()) {
    bool found = false;
    for (const Vec3& q : b.positions()) found = found || glm::length(p - q) < eps;
    EXPECT_TRUE(found) << "vertex (" << p.x << ", " << p.y << ", " << p.z << ") lost";
  }
}

bool leftover_temporaries(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

class HouseRoundTrip : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(HouseRoundTrip, GeometryOrientationAndAttributesSurvive) {
  const std::string ext = GetParam();
  const auto dir = testsupport::scratch_dir("HouseRoundTrip_" + ext.substr(1));
  const House house = make_house(dir);
  const PolygonMesh& original = house.mesh;
  const auto path = dir / ("house" + ext);
  tools::export_mesh(original, path);
  ASSERT_TRUE(fs::exists(path));
  EXPECT_FALSE(leftover_temporaries(dir));

  const tools::ImportedModel back = tools::import_mesh(path);
  const PolygonMesh& m = back.mesh;
  expect_same_positions(original, m);
  EXPECT_NEAR(signed_volume(m), 2.5, 1e-5);
  const auto topo = tools::build_edge_topology(m);
  EXPECT_EQ(topo.boundary_edge_count(), 0u) << "welding should close the exported house again";

  const bool keeps_ngons = ext == ".obj" || ext == ".ply";
  if (keeps_ngons) {
    EXPECT_EQ(valence_histogram(m), valence_histogram(original));
  } else {
    EXPECT_EQ(m.face_count(), original.triangle_count());
    for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) EXPECT_EQ(m.valence(f), 3u);
  }

  // Uvs: every format here but STL stores them. Compare corner by corner.
  EXPECT_EQ(m.has_uvs(), ext != ".stl");
  if (keeps_ngons && m.has_uvs()) {
    for (PolygonMesh::Index f = 0; f < original.face_count(); ++f) {
      const int g = face_at(m, original.face_centroid(f));
      ASSERT_GE(g, 0) << "face " << f << " lost";
      for (std::size_t i = 0; i < original.valence(f); ++i) {
        const Vec3& p = original.position(original.face(f)[i]);
        const Vec2 uv = original.corner_uvs()[original.first_corner(f) + i];
        bool matched = false;
        for (std::size_t k = 0; k < m.valence(g); ++k)
          if (glm::length(m.position(m.face(g)[k]) - p) < 1e-6)
            matched = glm::length(m.corner_uvs()[m.first_corner(g) + k] - uv) < 1e-6;
        EXPECT_TRUE(matched) << "face " << f << " corner " << i;
      }
    }
  }

  // Materials: OBJ and glTF store them.
  if (ext == ".obj" || ext == ".gltf" || ext == ".glb") {
    for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) {
      const tools::Material& mat = m.materials()[m.face_material(f)];
      const bool roof = m.face_normal(f).z > 0.1 && m.face_centroid(f).z > 1.0;
      EXPECT_EQ(mat.name, roof ? "tiles" : "plaster") << "face " << f;
      EXPECT_NEAR(mat.base_color.r, roof ? 0.6f : 0.9f, 1e-6);
      if (roof) {
        // Read back as the image the importer carries, from the file the export names.
        const auto n = tools::embedded_texture_index(mat.texture_path);
        ASSERT_TRUE(n.has_value()) << mat.texture_path;
        EXPECT_EQ(fs::path(back.textures.at(*n).source_path), house.texture);
      } else {
        EXPECT_TRUE(mat.texture_path.empty());
      }
    }
  }
  EXPECT_EQ(fs::exists(dir / "house.mtl"), ext == ".obj");
  EXPECT_EQ(fs::exists(dir / "house.bin"), ext == ".gltf");
}

INSTANTIATE_TEST_SUITE_P(Formats, HouseRoundTrip, ::testing::Values(".obj", ".ply", ".stl", ".gltf", ".glb"),
                         [](const auto& info) { return info.param.substr(1); });

TEST(MeshExport, HugePolygonIsKeptInObjAndTriangulatedForPly) {
  PolygonMesh m;
  std::vector<PolygonMesh::Index> ring;
  for (int i = 0; i < 300; ++i) ring.push_back(m.add_vertex(Vec3(std::cos(i * 2 * M_PI / 300), std::sin(i * 2 * M_PI / 300), 0)));
  m.add_face(ring);
  const auto dir = testsupport::scratch_dir("MeshExport_HugePolygon");
  tools::export_mesh(m, dir / "disc.obj");
  tools::export_mesh(m, dir / "disc.ply");
  const auto obj = tools::import_mesh(dir / "disc.obj");
  ASSERT_EQ(obj.mesh.face_count(), 1u);
  EXPECT_EQ(obj.mesh.valence(0), 300u);
  // PLY stores a face's corner count in one byte.
  const auto ply = tools::import_mesh(dir / "disc.ply");
  EXPECT_EQ(ply.mesh.face_count(), 298u);
  double area = 0;
  for (PolygonMesh::Index f = 0; f < ply.mesh.face_count(); ++f) area += ply.mesh.face_area(f);
  EXPECT_NEAR(area, m.face_area(0), 1e-5);
}

// Two materials of one name (two kits' "colormap", each its own colour) stay
// two: the writer tells them apart by name, as MTL readers do.
TEST(MeshExport, MaterialsSharingANameStayApart) {
  PolygonMesh m;
  for (int k = 0; k < 2; ++k) {
    tools::Material mat;
    mat.name = "colormap";
    mat.base_color = k == 0 ? glm::vec4(1, 0, 0, 1) : glm::vec4(0, 0, 1, 1);
    const auto material = m.add_material(mat);
    const auto a = m.add_vertex(Vec3(3.0 * k, 0, 0)), b = m.add_vertex(Vec3(3.0 * k + 1, 0, 0)),
               c = m.add_vertex(Vec3(3.0 * k, 1, 0));
    m.add_face({a, b, c}, material);
  }
  const auto dir = testsupport::scratch_dir("MeshExport_SameNames");
  for (const char* name : {"two.obj", "two.glb"}) {
    SCOPED_TRACE(name);
    tools::export_mesh(m, dir / name);
    const PolygonMesh back = tools::import_mesh(dir / name).mesh;
    ASSERT_EQ(back.face_count(), 2u);
    std::map<double, glm::vec4> colour_by_x;  // each face's colour, by where it is
    for (PolygonMesh::Index f = 0; f < 2; ++f)
      colour_by_x[back.position(back.face(f)[0]).x] = back.materials()[back.face_material(f)].base_color;
    ASSERT_EQ(colour_by_x.size(), 2u);
    EXPECT_NE(back.face_material(0), back.face_material(1));
    EXPECT_GT(colour_by_x.begin()->second.r, 0.9f);
    EXPECT_GT(colour_by_x.rbegin()->second.b, 0.9f);
  }
}

TEST(MeshExport, OverwritesAtomicallyAndLeavesNoTemporaries) {
  const auto dir = testsupport::scratch_dir("MeshExport_Overwrite");
  const House house = make_house(dir);
  const auto path = dir / "house.ply";
  std::ofstream(path) << "old contents";
  tools::export_mesh(house.mesh, path);
  EXPECT_EQ(tools::import_mesh(path).mesh.face_count(), house.mesh.face_count());
  EXPECT_FALSE(leftover_temporaries(dir));
}

TEST(MeshExport, FailuresNameTheFileAndLeaveExistingFilesAlone) {
  const auto dir = testsupport::scratch_dir("MeshExport_Failures");
  const House house = make_house(dir);
  const auto path = dir / "keep.obj";
  std::ofstream(path) << "previous";

  PolygonMesh bad = house.mesh;
  bad.position(0).x = std::nan("");
  EXPECT_THROW(tools::export_mesh(bad, path), tools::MeshIoError);
  EXPECT_THROW(tools::export_mesh(PolygonMesh{}, path), tools::MeshIoError);
  std::ifstream in(path);
  std::string contents((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(contents, "previous");

  try {
    tools::export_mesh(house.mesh, dir / "house.xyz");
    ADD_FAILURE() << "unknown extension accepted";
  } catch (const tools::MeshIoError& e) {
    EXPECT_NE(std::string(e.what()).find("house.xyz: cannot write '.xyz'"), std::string::npos) << e.what();
  }
  try {
    tools::export_mesh(house.mesh, dir / "no" / "such" / "folder" / "house.obj");
    ADD_FAILURE() << "missing folder accepted";
  } catch (const tools::MeshIoError& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(leftover_temporaries(dir));
}

TEST(MeshExport, RealModelsRoundTrip) {
  REQUIRE_MODELS();
  const auto dir = testsupport::scratch_dir("MeshExport_RealModels");
  for (const char* rel : {"quaternius-pantheon/Pantheon.fbx", "drummyfish-house2/house2_baked.obj",
                          "quaternius-mayan-temple-ply/MayanTemple.ply"}) {
    SCOPED_TRACE(rel);
    const auto original = tools::import_mesh(testsupport::model_path(rel));
    for (const char* ext : {".obj", ".ply"}) {
      const auto out = dir / (fs::path(rel).stem().string() + ext);
      tools::export_mesh(original.mesh, out);
      const auto back = tools::import_mesh(out);
      EXPECT_EQ(valence_histogram(back.mesh), valence_histogram(original.mesh)) << ext;
      EXPECT_EQ(back.mesh.vertex_count(), original.mesh.vertex_count()) << ext;
      EXPECT_EQ(back.mesh.has_uvs(), original.mesh.has_uvs()) << ext;
      const tools::Aabb a = original.mesh.bounding_box(), b = back.mesh.bounding_box();
      EXPECT_LT(glm::length(a.min - b.min), 1e-6 * a.diagonal()) << ext;
      EXPECT_LT(glm::length(a.max - b.max), 1e-6 * a.diagonal()) << ext;
    }
  }
}

TEST(MeshExport, ExtensionsAreListed) {
  const auto exts = tools::export_extensions();
  for (const char* e : {".obj", ".ply", ".stl", ".gltf", ".glb"})
    EXPECT_NE(std::find(exts.begin(), exts.end(), e), exts.end()) << e;
}
