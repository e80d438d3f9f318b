// Import: n-gons per format, node flattening, welding, materials, uvs.
// Inputs are written by each test into its scratch folder, or are the shared
// models (those tests skip when the folder is absent).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <glm/geometric.hpp>

#include "test_support.hpp"
#include "tools/atomic_file.hpp"
#include "tools/edge_topology.hpp"
#include "tools/mesh_io.hpp"

namespace fs = std::filesystem;
using tools::PolygonMesh;
using tools::Vec3;

namespace {

fs::path write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::map<std::size_t, std::size_t> valence_histogram(const PolygonMesh& m) {
  std::map<std::size_t, std::size_t> h;
  for (PolygonMesh::Index f = 0; f < m.face_count(); ++f) ++h[m.valence(f)];
  return h;
}

// A regular pentagon in the z=0 plane, counter-clockwise seen from +z.
std::vector<Vec3> pentagon() {
  std::vector<Vec3> p;
  for (int i = 0; i < 5; ++i) p.emplace_back(std::cos(i * 2 * M_PI / 5), std::sin(i * 2 * M_PI / 5), 0.0);
  return p;
}

void expect_single_pentagon(const tools::ImportedModel& model) {
  const PolygonMesh& m = model.mesh;
  ASSERT_EQ(m.face_count(), 1u);
  EXPECT_EQ(m.valence(0), 5u);
  EXPECT_EQ(m.vertex_count(), 5u);
  // Area of the regular pentagon with circumradius 1.
  EXPECT_NEAR(m.face_area(0), 2.5 * std::sin(2 * M_PI / 5), 1e-5);
}

}  // namespace

// --- n-gons survive in every format that can store them -----------------------

TEST(MeshImportNgons, ObjPentagonStaysOneFace) {
  std::string obj;
  for (const Vec3& p : pentagon()) obj += "v " + std::to_string(p.x) + " " + std::to_string(p.y) + " 0\n";
  obj += "f 1 2 3 4 5\n";
  const auto dir = testsupport::scratch_dir("MeshImportNgons_Obj");
  expect_single_pentagon(tools::import_mesh(write_text(dir / "pentagon.obj", obj)));
}

TEST(MeshImportNgons, PlyPentagonStaysOneFace) {
  std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& p : pentagon()) ply += std::to_string(p.x) + " " + std::to_string(p.y) + " 0\n";
  ply += "5 0 1 2 3 4\n";
  const auto dir = testsupport::scratch_dir("MeshImportNgons_Ply");
  expect_single_pentagon(tools::import_mesh(write_text(dir / "pentagon.ply", ply)));
}

TEST(MeshImportNgons, OffPentagonStaysOneFace) {
  std::string off = "OFF\n5 1 0\n";
  for (const Vec3& p : pentagon()) off += std::to_string(p.x) + " " + std::to_string(p.y) + " 0\n";
  off += "5 0 1 2 3 4\n";
  const auto dir = testsupport::scratch_dir("MeshImportNgons_Off");
  expect_single_pentagon(tools::import_mesh(write_text(dir / "pentagon.off", off)));
}

TEST(MeshImportNgons, ColladaPolylistPentagonStaysOneFace) {
  std::string floats;
  for (const Vec3& p : pentagon()) floats += std::to_string(p.x) + " " + std::to_string(p.y) + " 0 ";
  const std::string dae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="pent" name="pent"><mesh>
      <source id="pent-pos"><float_array id="pent-pos-array" count="15">)" +
                          floats + R"(</float_array>
        <technique_common><accessor source="#pent-pos-array" count="5" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="pent-vtx"><input semantic="POSITION" source="#pent-pos"/></vertices>
      <polylist count="1"><input semantic="VERTEX" source="#pent-vtx" offset="0"/>
        <vcount>5</vcount><p>0 1 2 3 4</p></polylist>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="scene">
    <node id="n"><instance_geometry url="#pent"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
  const auto dir = testsupport::scratch_dir("MeshImportNgons_Dae");
  expect_single_pentagon(tools::import_mesh(write_text(dir / "pentagon.dae", dae)));
}

TEST(MeshImportNgons, RealObjKeepsItsPolygonHistogram) {
  REQUIRE_MODELS();
  // models/README.md: 119 triangles, 478 quads, 1 hexagon.
  const auto model = tools::import_mesh(testsupport::model_path("drummyfish-house2/house2_baked.obj"));
  const std::map<std::size_t, std::size_t> expected{{3, 119}, {4, 478}, {6, 1}};
  EXPECT_EQ(valence_histogram(model.mesh), expected);
}

// --- node tree ------------------------------------------------------------------

namespace {

// One triangle (0,0,0) (1,0,0) (0,1,0), facing +z, used by three nodes: a
// translated parent with a scaled child, and a mirrored sibling.
fs::path write_instanced_gltf(const fs::path& dir) {
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::uint16_t indices[4] = {0, 1, 2, 0};  // padded to 4-byte multiple
  {
    std::ofstream bin(dir / "tri.bin", std::ios::binary);
    bin.write(reinterpret_cast<const char*>(positions), sizeof positions);
    bin.write(reinterpret_cast<const char*>(indices), sizeof indices);
  }
  return write_text(dir / "tri.gltf", R"({
  "asset": {"version": "2.0"},
  "scene": 0,
  "scenes": [{"nodes": [0, 2]}],
  "nodes": [
    {"name": "parent", "translation": [10, 0, 0], "children": [1]},
    {"name": "child", "mesh": 0, "scale": [2, 2, 2]},
    {"name": "mirror", "mesh": 0, "scale": [-1, 1, 1]}
  ],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
  "buffers": [{"byteLength": 44, "uri": "tri.bin"}],
  "bufferViews": [
    {"buffer": 0, "byteOffset": 0, "byteLength": 36},
    {"buffer": 0, "byteOffset": 36, "byteLength": 6}
  ],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
    {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}
  ]
})");
}

bool has_vertex(const PolygonMesh& m, const Vec3& p) {
  return std::any_of(m.positions().begin(), m.positions().end(),
                     [&](const Vec3& q) { return glm::length(q - p) < 1e-6; });
}

}  // namespace

TEST(MeshImportNodes, TransformsAccumulateAndMirrorsFlipWinding) {
  const auto dir = testsupport::scratch_dir("MeshImportNodes_Transforms");
  const auto model = tools::import_mesh(write_instanced_gltf(dir));
  const PolygonMesh& m = model.mesh;
  ASSERT_EQ(m.face_count(), 2u);
  EXPECT_EQ(model.report.stored_faces, 1u);
  EXPECT_EQ(model.report.instanced_faces, 2u);
  EXPECT_EQ(model.report.mirrored_instances, 1u);
  EXPECT_EQ(m.vertex_count(), 6u);

  // child: parent translation then child scale.
  EXPECT_TRUE(has_vertex(m, Vec3(10, 0, 0)));
  EXPECT_TRUE(has_vertex(m, Vec3(12, 0, 0)));
  EXPECT_TRUE(has_vertex(m, Vec3(10, 2, 0)));
  // mirror: x negated.
  EXPECT_TRUE(has_vertex(m, Vec3(0, 0, 0)));
  EXPECT_TRUE(has_vertex(m, Vec3(-1, 0, 0)));
  EXPECT_TRUE(has_vertex(m, Vec3(0, 1, 0)));

  // Both copies still face +z: the mirrored one had its winding reversed.
  for (PolygonMesh::Index f = 0; f < 2; ++f) EXPECT_NEAR(m.face_normal(f).z, 1.0, 1e-12) << "face " << f;
  EXPECT_NEAR(m.face_area(0) + m.face_area(1), 0.5 * 4 + 0.5, 1e-9);
}

// --- welding ----------------------------------------------------------------------

TEST(MeshImportWeld, StlSoupIsWeldedIntoAClosedTetrahedron) {
  const Vec3 v[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  std::string stl = "solid tet\n";
  for (const auto& f : faces) {
    stl += "facet normal 0 0 0\nouter loop\n";
    for (int k : f) stl += "vertex " + std::to_string(v[k].x) + " " + std::to_string(v[k].y) + " " + std::to_string(v[k].z) + "\n";
    stl += "endloop\nendfacet\n";
  }
  stl += "endsolid tet\n";
  const auto dir = testsupport::scratch_dir("MeshImportWeld_Stl");
  const auto model = tools::import_mesh(write_text(dir / "tet.stl", stl));
  EXPECT_EQ(model.report.vertices_before_weld, 12u);
  EXPECT_EQ(model.mesh.vertex_count(), 4u);
  const auto topo = tools::build_edge_topology(model.mesh);
  EXPECT_EQ(topo.edge_count(), 6u);
  EXPECT_EQ(topo.boundary_edge_count(), 0u);
  EXPECT_EQ(topo.non_manifold_edge_count(), 0u);
}

TEST(MeshImportWeld, UvSeamKeepsUvsPerCornerButSharesTheEdge) {
  // Two triangles of a unit square; the diagonal's vertices are repeated with
  // different uvs (a seam), as exporters write them.
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 0 0\nv 1 1 0\nv 0 1 0\n"
      "vt 0 0\nvt 1 0\nvt 1 1\nvt 0.5 0.5\nvt 0.6 0.6\nvt 0 1\n"
      "f 1/1 2/2 3/3\nf 4/4 5/5 6/6\n";
  const auto dir = testsupport::scratch_dir("MeshImportWeld_Seam");
  const auto model = tools::import_mesh(write_text(dir / "seam.obj", obj));
  const PolygonMesh& m = model.mesh;
  ASSERT_EQ(m.face_count(), 2u);
  EXPECT_EQ(m.vertex_count(), 4u);
  const auto topo = tools::build_edge_topology(m);
  EXPECT_EQ(topo.edge_count(), 5u);
  EXPECT_EQ(topo.boundary_edge_count(), 4u);
  ASSERT_TRUE(m.has_uvs());
  ASSERT_EQ(m.corner_uvs().size(), 6u);
  // The second face's first corner keeps its own uv, not the first face's.
  EXPECT_NEAR(m.corner_uvs()[m.first_corner(1)].x, 0.5, 1e-6);
  EXPECT_NEAR(m.corner_uvs()[m.first_corner(0) + 2].x, 1.0, 1e-6);
}

TEST(MeshImportWeld, ExactByDefaultToleranceOnRequest) {
  // Two triangles meeting along an edge whose copies differ by 1e-6 (Assimp
  // reads float, so the difference must survive float rounding).
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
      "v 1.000001 0 0\nv 0 1.000001 0\nv 1 1 0\n"
      "f 1 2 3\nf 4 6 5\n";
  const auto dir = testsupport::scratch_dir("MeshImportWeld_Tolerance");
  const auto path = write_text(dir / "crack.obj", obj);
  EXPECT_EQ(tools::import_mesh(path).mesh.vertex_count(), 6u);
  tools::ImportOptions options;
  options.weld_tolerance = 1e-5;  // of the 1.41 diagonal: 1.4e-5 > 1e-6
  const auto welded = tools::import_mesh(path, options);
  EXPECT_EQ(welded.mesh.vertex_count(), 4u);
  EXPECT_EQ(tools::build_edge_topology(welded.mesh).boundary_edge_count(), 4u);
}

TEST(MeshImportWeld, FacesCollapsedByWeldingAreDroppedAndCounted) {
  // The second triangle uses two different v lines at the same position.
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 0 0\nf 1 2 3\nf 1 2 4\n";
  const auto dir = testsupport::scratch_dir("MeshImportWeld_Degenerate");
  const auto model = tools::import_mesh(write_text(dir / "degenerate.obj", obj));
  EXPECT_EQ(model.mesh.face_count(), 1u);
  EXPECT_EQ(model.report.instanced_faces, 2u);
  EXPECT_EQ(model.report.dropped_degenerate_faces, 1u);
}

TEST(MeshImportWeld, PointsAndLinesAreDroppedAndCounted) {
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 5 5\nf 1 2 3\nl 1 4\np 4\n";
  const auto dir = testsupport::scratch_dir("MeshImportWeld_PointsLines");
  const auto model = tools::import_mesh(write_text(dir / "mixed.obj", obj));
  EXPECT_EQ(model.mesh.face_count(), 1u);
  EXPECT_EQ(model.report.dropped_lines, 1u);
  EXPECT_EQ(model.report.dropped_points, 1u);
  EXPECT_EQ(model.report.stored_faces, 3u);
}

// --- materials and textures ----------------------------------------------------------

TEST(MeshImportMaterials, ObjMaterialsColoursAndTexturePaths) {
  const auto dir = testsupport::scratch_dir("MeshImportMaterials_Obj");
  fs::create_directories(dir / "tex");
  const auto brick_png = testsupport::png_bytes(4, 2);
  testsupport::write_bytes(dir / "tex" / "brick.png", brick_png);
  write_text(dir / "house.mtl",
             "newmtl brick\nKd 0.5 0.25 0.125\nd 0.5\nmap_Kd tex/brick.png\n"
             "newmtl glass\nKd 0 0 1\nmap_Kd missing.png\n");
  const auto path = write_text(dir / "house.obj",
                               "mtllib house.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\n"
                               "usemtl brick\nf 1 2 3 4\nusemtl glass\nf 1 2 5\n");
  const auto model = tools::import_mesh(path);
  const PolygonMesh& m = model.mesh;
  ASSERT_EQ(m.face_count(), 2u);
  const tools::Material& brick = m.materials()[m.face_material(0)];
  const tools::Material& glass = m.materials()[m.face_material(1)];
  EXPECT_EQ(brick.name, "brick");
  EXPECT_EQ(glass.name, "glass");
  EXPECT_NEAR(brick.base_color.r, 0.5f, 1e-6);
  EXPECT_NEAR(brick.base_color.g, 0.25f, 1e-6);
  EXPECT_NEAR(brick.base_color.b, 0.125f, 1e-6);
  EXPECT_NEAR(brick.base_color.a, 0.5f, 1e-6);
  // The file is read at import and carried as an embedded texture.
  ASSERT_EQ(brick.texture_path, "*0");
  ASSERT_EQ(model.textures.size(), 1u);
  EXPECT_EQ(model.textures[0].bytes, std::vector<std::uint8_t>(brick_png.begin(), brick_png.end()));
  EXPECT_EQ(model.textures[0].name, "brick.png");
  EXPECT_EQ(model.textures[0].format_hint, "png");
  ASSERT_EQ(model.report.missing_textures.size(), 1u);
  EXPECT_EQ(fs::path(model.report.missing_textures[0]).filename(), "missing.png");
  EXPECT_EQ(glass.texture_path, "") << "a missing texture leaves the material its colour";
}

TEST(MeshImportMaterials, GlbEmbeddedTexturesAreReachable) {
  REQUIRE_MODELS();
  // README: one mesh, 2 embedded PNG textures.
  const auto model = tools::import_mesh(testsupport::model_path("rauma-town-hall/rauma_town_hall.glb"));
  ASSERT_EQ(model.textures.size(), 2u);
  const unsigned char png_signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  for (const tools::EmbeddedTexture& t : model.textures) {
    EXPECT_TRUE(t.compressed());
    ASSERT_GT(t.bytes.size(), 8u);
    EXPECT_EQ(std::memcmp(t.bytes.data(), png_signature, 8), 0);
  }
  bool any_embedded = false;
  for (const tools::Material& mat : model.mesh.materials()) {
    if (mat.texture_path.empty() || mat.texture_path[0] != '*') continue;
    any_embedded = true;
    EXPECT_LT(std::stoul(mat.texture_path.substr(1)), model.textures.size());
  }
  EXPECT_TRUE(any_embedded);
}

TEST(MeshImportMaterials, ExternalGltfTextureResolvedAgainstModelFolder) {
  REQUIRE_MODELS();
  const auto model = tools::import_mesh(testsupport::model_path("kenney-city-builder/building-garage.glb"));
  bool found = false;
  for (const tools::Material& mat : model.mesh.materials())
    if (!mat.texture_path.empty()) {
      found = true;
      // Textures/colormap.png, below the model's folder: read and carried.
      const auto n = tools::embedded_texture_index(mat.texture_path);
      ASSERT_TRUE(n.has_value()) << mat.texture_path;
      ASSERT_LT(*n, model.textures.size());
      const std::string file = tools::read_file(testsupport::model_path("kenney-city-builder/Textures/colormap.png"));
      EXPECT_EQ(model.textures[*n].bytes, std::vector<std::uint8_t>(file.begin(), file.end()));
    }
  EXPECT_TRUE(found);
  EXPECT_TRUE(model.report.missing_textures.empty());
}

TEST(MeshImportMaterials, MissingTexturesAreReportedNotFatal) {
  REQUIRE_MODELS();
  // README: the MTL references game textures that are not distributed.
  const auto model = tools::import_mesh(testsupport::model_path("sauerbraten-pandora/pandora.obj"));
  EXPECT_FALSE(model.report.missing_textures.empty());
  for (const std::string& t : model.report.missing_textures) EXPECT_FALSE(fs::exists(t)) << t;
}

TEST(MeshImportReport, AssimpWarningsAreCollected) {
  REQUIRE_MODELS();
  // README: Assimp logs "failed to resolve vertex layer element" for Kenney's FBX.
  const auto model = tools::import_mesh(testsupport::model_path("kenney-castle-kit/wall.fbx"));
  ASSERT_FALSE(model.report.warnings.empty());
  EXPECT_NE(model.report.warnings[0].find("failed to resolve vertex layer element"), std::string::npos)
      << model.report.warnings[0];
  // Kenney's castle kit states UnitScaleFactor 100: a unit is a metre.
  ASSERT_TRUE(model.report.stated_metres_per_unit.has_value());
  EXPECT_DOUBLE_EQ(*model.report.stated_metres_per_unit, 1.0);
  // And a clean file reports nothing.
  const auto clean = tools::import_mesh(testsupport::model_path("kenney-city-builder/building-garage.glb"));
  EXPECT_TRUE(clean.report.warnings.empty());
}

TEST(MeshImportReport, ConcurrentImportsKeepTheirWarningsApart) {
  REQUIRE_MODELS();
  // Assimp has one process-wide logger; each import must still see only its own messages.
  const auto noisy = testsupport::model_path("kenney-castle-kit/wall.fbx");
  const auto clean = testsupport::model_path("kenney-city-builder/building-garage.glb");
  const std::size_t noisy_count = tools::import_mesh(noisy).report.warnings.size();
  ASSERT_GT(noisy_count, 0u);
  std::atomic<int> wrong{0};
  auto worker = [&](const fs::path& path, std::size_t expected) {
    for (int i = 0; i < 20; ++i)
      if (tools::import_mesh(path).report.warnings.size() != expected) ++wrong;
  };
  std::thread a(worker, noisy, noisy_count), b(worker, clean, std::size_t(0));
  a.join();
  b.join();
  EXPECT_EQ(wrong.load(), 0);
}

// Materials name embedded textures "*N"; anything else is a file path.
TEST(MeshImportMaterials, EmbeddedTexturePathsRoundTripAndFilesReadAsTextures) {
  EXPECT_EQ(tools::embedded_texture_path(0), "*0");
  EXPECT_EQ(tools::embedded_texture_path(12), "*12");
  EXPECT_EQ(tools::embedded_texture_index("*12"), std::optional<std::size_t>(12));
  EXPECT_EQ(tools::embedded_texture_index(tools::embedded_texture_path(7)), std::optional<std::size_t>(7));
  for (const char* not_embedded : {"", "*", "*x", "*1a", "textures/wood.png", "/abs/*3"})
    EXPECT_FALSE(tools::embedded_texture_index(not_embedded).has_value()) << not_embedded;

}

TEST(MeshImport, ExtensionsAreListedSortedAndLowerCase) {
  const auto exts = tools::import_extensions();
  // Every format of the shared models, and what export writes (a round trip).
  for (const char* e : {".obj", ".ply", ".stl", ".gltf", ".glb", ".fbx", ".dae", ".3ds"})
    EXPECT_TRUE(std::binary_search(exts.begin(), exts.end(), std::string(e))) << e;
  EXPECT_TRUE(std::is_sorted(exts.begin(), exts.end()));
  for (const std::string& e : exts) {
    ASSERT_GE(e.size(), 2u);
    EXPECT_EQ(e[0], '.') << e;
    EXPECT_EQ(e.find_first_of("ABCDEFGHIJKLMNOPQRSTUVWXYZ*;"), std::string::npos) << e;
  }
  EXPECT_FALSE(std::binary_search(exts.begin(), exts.end(), std::string(".archcollage")));
}
