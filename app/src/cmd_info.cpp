#include <chrono>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "tools/edge_topology.hpp"
#include "tools/mesh_io.hpp"
#include "tools/normal_table.hpp"
#include "tools/planar_regions.hpp"

namespace app {

const CommandSpec& info_spec() {
  static const CommandSpec spec{
      "info",
      "MODEL [--json]",
      "print counts, normals, planar regions and bounding box of a model",
      "Reads MODEL (any format Assimp reads: OBJ, glTF/GLB, PLY, STL, DAE, 3DS, FBX, ...)\n"
      "and prints its vertices (welded), faces (as the file's polygons, not triangulated),\n"
      "triangles, distinct face normals (0.5 degree tolerance), planar regions, boundary\n"
      "and non-manifold edges, and bounding box.",
      {{"json", "", "print JSON (keys vertices, faces, triangles, normals, planar_regions, boundary_edges, "
                    "non_manifold_edges, bbox{min,max})"}},
      1,
      1};
  return spec;
}

int run_info(const ParsedArgs& args) {
  const std::string path = args.positionals()[0];
  const auto start = std::chrono::steady_clock::now();
  const tools::ImportedModel model = tools::import_mesh(path);
  const tools::PolygonMesh& mesh = model.mesh;
  const auto topo = tools::build_edge_topology(mesh);
  const tools::NormalTable normals(mesh);
  const auto regions = tools::find_planar_regions(mesh, topo);
  const auto box = mesh.bounding_box();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  if (args.flag("json")) {
    nlohmann::json j = {
        {"file", path},
        {"vertices", mesh.vertex_count()},
        {"faces", mesh.face_count()},
        {"triangles", mesh.triangle_count()},
        {"normals", normals.distinct_count()},
        {"planar_regions", regions.size()},
        {"boundary_edges", topo.boundary_edge_count()},
        {"non_manifold_edges", topo.non_manifold_edge_count()},
        {"materials", mesh.materials().size()},
        {"bbox", {{"min", {box.min.x, box.min.y, box.min.z}}, {"max", {box.max.x, box.max.y, box.max.z}}}},
        {"import",
         {{"stored_faces", model.report.stored_faces},
          {"dropped_degenerate_faces", model.report.dropped_degenerate_faces},
          {"dropped_points", model.report.dropped_points},
          {"dropped_lines", model.report.dropped_lines},
          {"missing_textures", model.report.missing_textures},
          {"warnings", model.report.warnings}}},
        {"time_ms", ms},
    };
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << path << "\n"
            << "  vertices            " << mesh.vertex_count() << "\n"
            << "  faces               " << mesh.face_count() << "\n"
            << "  triangles           " << mesh.triangle_count() << "\n"
            << "  distinct normals    " << normals.distinct_count() << "\n"
            << "  planar regions      " << regions.size() << "\n"
            << "  boundary edges      " << topo.boundary_edge_count() << "\n"
            << "  non-manifold edges  " << topo.non_manifold_edge_count() << "\n"
            << "  materials           " << mesh.materials().size() << "\n"
            << std::setprecision(6) << "  bbox min            " << box.min.x << " " << box.min.y << " " << box.min.z << "\n"
            << "  bbox max            " << box.max.x << " " << box.max.y << " " << box.max.z << "\n";
  if (model.report.dropped_degenerate_faces)
    std::cout << "  note: " << model.report.dropped_degenerate_faces << " degenerate faces dropped on import\n";
  if (!model.report.missing_textures.empty())
    std::cout << "  note: " << model.report.missing_textures.size() << " texture files are missing\n";
  return 0;
}

}  // namespace app
