#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "component_source.hpp"
#include "composition.hpp"
#include "composition_geometry.hpp"
#include "tools/edge_topology.hpp"
#include "library_ingest.hpp"
#include "tools/mesh_io.hpp"
#include "tools/model_units.hpp"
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
      "and non-manifold edges, bounding box, and the unit the file states (and the one\n"
      "`library add` would take, when that gives no building's size). For a .archcollage composition: its\n"
      "parts (JSON key instances), then the same counts for all of them together, in place.",
      {{"json", "", "print JSON (keys vertices, faces, triangles, normals, planar_regions, boundary_edges, "
                    "non_manifold_edges, bbox{min,max}, units{stated_metres_per_unit, library_metres_per_unit, "
                    "library_basis})"}},
      1,
      1};
  return spec;
}

namespace {

// File names are bytes, not necessarily UTF-8, and JSON must be: a name
// that is not prints with U+FFFD where its stray bytes were.
std::string printable_json(const nlohmann::json& j) {
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

// The counts `info` prints for a mesh, as JSON (the keys --json documents).
nlohmann::json mesh_facts(const tools::PolygonMesh& mesh) {
  const auto topo = tools::build_edge_topology(mesh);
  const tools::NormalTable normals(mesh);
  const auto regions = tools::find_planar_regions(mesh, topo);
  const auto box = mesh.bounding_box();
  return {
      {"vertices", mesh.vertex_count()},
      {"faces", mesh.face_count()},
      {"triangles", mesh.triangle_count()},
      {"normals", normals.distinct_count()},
      {"planar_regions", regions.size()},
      {"boundary_edges", topo.boundary_edge_count()},
      {"non_manifold_edges", topo.non_manifold_edge_count()},
      {"materials", mesh.materials().size()},
      {"bbox", {{"min", {box.min.x, box.min.y, box.min.z}}, {"max", {box.max.x, box.max.y, box.max.z}}}},
  };
}

void print_facts(const nlohmann::json& j) {
  const auto& mn = j["bbox"]["min"];
  const auto& mx = j["bbox"]["max"];
  std::cout << "  vertices            " << j["vertices"] << "\n"
            << "  faces               " << j["faces"] << "\n"
            << "  triangles           " << j["triangles"] << "\n"
            << "  distinct normals    " << j["normals"] << "\n"
            << "  planar regions      " << j["planar_regions"] << "\n"
            << "  boundary edges      " << j["boundary_edges"] << "\n"
            << "  non-manifold edges  " << j["non_manifold_edges"] << "\n"
            << "  materials           " << j["materials"] << "\n"
            << std::setprecision(6) << "  bbox min            " << mn[0].get<double>() << " " << mn[1].get<double>()
            << " " << mn[2].get<double>() << "\n"
            << "  bbox max            " << mx[0].get<double>() << " " << mx[1].get<double>() << " "
            << mx[2].get<double>() << "\n";
}

// A composition: its parts, and the counts of all of them together, in place.
int info_composition(const std::string& path, bool json) {
  const Composition doc = load_composition(path);
  tools::PolygonMesh all;
  nlohmann::json parts = nlohmann::json::array();
  for (const Instance& i : doc.instances()) {
    const tools::PolygonMesh part = instance_world_mesh(doc, i.id);
    all.append(part);
    parts.push_back({{"id", i.id},
                     {"name", i.name},
                     {"master", i.master ? nlohmann::json(*i.master) : nlohmann::json()},
                     {"faces", part.face_count()},
                     {"deformations", i.deformations.size()},
                     {"texture", i.texture}});
  }
  nlohmann::json j = mesh_facts(all);
  j["file"] = path;
  j["instances"] = parts;
  if (json) {
    std::cout << printable_json(j) << "\n";
    return 0;
  }
  std::cout << path << "\n  a composition of " << parts.size() << (parts.size() == 1 ? " part" : " parts") << "\n";
  for (const auto& p : parts) {
    std::cout << "    " << p["id"] << "  " << p["name"].get<std::string>() << "  (" << p["faces"] << " faces";
    if (!p["master"].is_null()) std::cout << ", on " << p["master"];
    if (!p["texture"].get<std::string>().empty()) std::cout << ", painted " << p["texture"].get<std::string>();
    if (p["deformations"].get<std::size_t>() > 0) std::cout << ", " << p["deformations"] << " deformed faces";
    std::cout << ")\n";
  }
  std::cout << "  all parts together, in place:\n";
  print_facts(j);
  return 0;
}

}  // namespace

int run_info(const ParsedArgs& args) {
  const std::string path = args.positionals()[0];
  if (is_composition_file(path)) return info_composition(path, args.flag("json"));
  const auto start = std::chrono::steady_clock::now();
  const tools::ImportedModel model = import_model_file(path);
  nlohmann::json j = mesh_facts(model.mesh);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  // What `library add` would take the unit to be (the file's own, if any, is not applied here).
  const std::optional<double> stated = model.report.stated_metres_per_unit;
  const tools::ModelUnits units = tools::choose_model_units(model.mesh.bounding_box(), stated);
  j["units"] = {{"stated_metres_per_unit", stated ? nlohmann::json(*stated) : nlohmann::json()},
                {"library_metres_per_unit", units.metres_per_unit},
                {"library_basis", unit_basis_name(units.basis)}};

  if (args.flag("json")) {
    j["file"] = path;
    j["import"] = {{"stored_faces", model.report.stored_faces},
                   {"dropped_degenerate_faces", model.report.dropped_degenerate_faces},
                   {"dropped_points", model.report.dropped_points},
                   {"dropped_lines", model.report.dropped_lines},
                   {"missing_textures", model.report.missing_textures},
                   {"refused_files", model.report.refused_files},
                   {"warnings", model.report.warnings}};
    j["time_ms"] = ms;
    std::cout << printable_json(j) << "\n";
    return 0;
  }
  std::cout << path << "\n";
  print_facts(j);
  std::cout << "  unit                "
            << (stated ? "the file states " + unit_phrase(*stated) : std::string("the file states none"));
  if (units.basis == tools::UnitBasis::from_size)
    std::cout << "; as no building is " << metres_text(tools::largest_extent(model.mesh.bounding_box()) * stated.value_or(1.0))
              << " across, library add takes it as " << unit_phrase(units.metres_per_unit) << " (--units to choose)";
  else if (units.basis == tools::UnitBasis::assumed)
    std::cout << "; library add takes it as the metre (" << metres_text(tools::largest_extent(model.mesh.bounding_box()))
              << " across; --units to choose)";
  std::cout << "\n";
  if (model.report.dropped_degenerate_faces)
    std::cout << "  note: " << model.report.dropped_degenerate_faces << " degenerate faces dropped on import\n";
  if (!model.report.missing_textures.empty())
    std::cout << "  note: " << model.report.missing_textures.size() << " texture files are missing\n";
  for (const std::string& r : model.report.refused_files) std::cout << "  note: not read: " << r << "\n";
  return 0;
}

}  // namespace app
