#include <chrono>
#include <iostream>

#include <nlohmann/json.hpp>

#include "export_images.hpp"
#include "commands.hpp"
#include "component_source.hpp"
#include "tools/bezier_patch.hpp"
#include "tools/closest_point.hpp"
#include "tools/mesh_io.hpp"

namespace app {

namespace {

nlohmann::json vec(const tools::Vec3& v) { return {v.x, v.y, v.z}; }

nlohmann::json net_json(const tools::ControlNet& net) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : net) {
    nlohmann::json r = nlohmann::json::array();
    for (const auto& p : row) r.push_back(vec(p));
    rows.push_back(r);
  }
  return rows;
}

tools::ControlIndex parse_control_index(const std::string& option, const std::string& text) {
  const auto comma = text.find(',');
  if (comma == std::string::npos) throw UsageError("--" + option + ": control point '" + text + "' must be i,j");
  return {parse_int("--" + option, text.substr(0, comma), 0, 3), parse_int("--" + option, text.substr(comma + 1), 0, 3)};
}

/// "i,j:dx,dy,dz" or, for a group, "i,j+i,j+...:dx,dy,dz".
void apply_move(tools::BezierDeformation& d, const std::string& option, const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos)
    throw UsageError("--" + option + ": expected i,j:dx,dy,dz (control point : offset), got '" + text + "'");
  std::vector<tools::ControlIndex> points;
  std::size_t start = 0;
  const std::string list = text.substr(0, colon);
  while (true) {
    const auto plus = list.find('+', start);
    points.push_back(parse_control_index(option, list.substr(start, plus - start)));
    if (plus == std::string::npos) break;
    start = plus + 1;
  }
  for (const auto& p : points) {
    const bool central = (p[0] == 1 || p[0] == 2) && (p[1] == 1 || p[1] == 2);
    if (!central)
      throw UsageError("--" + option + ": control point " + std::to_string(p[0]) + "," + std::to_string(p[1]) +
                       " is on the face's boundary, which stays fixed; move the central ones (1,1 1,2 2,1 2,2)");
  }
  const auto o = parse_numbers("--" + option, text.substr(colon + 1), 3);
  tools::offset_control_points(d, points, {o[0], o[1], o[2]});
}

}  // namespace

const CommandSpec& deform_spec() {
  static const CommandSpec spec{
      "deform",
      "MODEL --face-at x,y,z --move i,j:dx,dy,dz [--move ...] [--group ...] [--resolution N] --out FILE [--json]",
      "bend a flat face with a Bezier patch",
      "Picks the face of MODEL nearest to x,y,z; its planar region (adjacent faces with the\n"
      "same normal) is the deformable face. A bicubic Bezier patch is fitted to it (four-sided\n"
      "faces as in the paper; other outlines by a Coons patch over four boundary chains), the\n"
      "central control points (i,j in 1..2) are moved, and the region is re-meshed as an NxN\n"
      "grid whose boundary is shared with the neighbouring faces, so the mesh stays watertight.\n"
      "--group moves several points together: --group 1,1+1,2+2,1+2,2:0,2,0.",
      {{"face-at", "x,y,z", "a point on (or nearest to) the face to deform"},
       {"move", "i,j:dx,dy,dz", "offset one central control point", true},
       {"group", "i,j+i,j:dx,dy,dz", "offset a group of central control points together", true},
       {"resolution", "N", "grid cells per side, 1..64 (default 10)"},
       {"out", "FILE", "write the deformed model"},
       {"json", "", "print the face, its corners, the control net and timings"}},
      1,
      1};
  return spec;
}

int run_deform(const ParsedArgs& args) {
  const auto at = args.value("face-at"), out = args.value("out");
  if (!at) throw UsageError("--face-at x,y,z is required");
  if (!out) throw UsageError("--out FILE is required");
  if (args.values("move").empty() && args.values("group").empty()) throw UsageError("give at least one --move or --group");
  const int resolution = args.value("resolution") ? parse_int("--resolution", *args.value("resolution"), 1, 64) : 10;
  const auto p = parse_numbers("--face-at", *at, 3);

  const auto start = std::chrono::steady_clock::now();
  const tools::ImportedModel model = import_model_file(args.positionals()[0]);
  print_refused_files(args.positionals()[0], model.report.refused_files);
  const tools::PolygonMesh& mesh = model.mesh;
  const tools::FaceAtPoint picked = tools::face_at_point(mesh, {p[0], p[1], p[2]});
  tools::BezierDeformation d = tools::make_bezier_deformation(mesh, picked.face, resolution, resolution);
  for (const std::string& m : args.values("move")) apply_move(d, "move", m);
  for (const std::string& g : args.values("group")) apply_move(d, "group", g);
  const tools::DeformResult result = tools::apply_bezier_deformation(mesh, d);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  export_with_textures(result.mesh, model.textures, *out);

  if (args.flag("json")) {
    nlohmann::json corners = nlohmann::json::array();
    for (auto c : result.report.corners) corners.push_back(vec(mesh.position(c)));
    std::cout << nlohmann::json{{"face", picked.face},
                                {"face_distance", picked.distance},
                                {"region_faces", result.report.region_faces},
                                {"four_sided", result.report.four_sided},
                                {"corners", corners},
                                {"control_net", net_json(result.patch.control)},
                                {"initial_control_net", net_json(result.initial_patch.control)},
                                {"resolution", {result.report.resolution_u, result.report.resolution_v}},
                                {"faces", {{"before", mesh.face_count()}, {"after", result.mesh.face_count()}}},
                                {"neighbour_faces_split", result.report.neighbour_faces_split},
                                {"time_ms", {{"deform", result.report.seconds * 1000.0}, {"total", ms}}}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << "deformed face " << picked.face << " (" << result.report.region_faces.size() << " coplanar faces, "
              << (result.report.four_sided ? "four-sided" : "Coons patch") << ") as a " << resolution << "x"
              << resolution << " grid: " << result.mesh.face_count() << " faces\n";
  }
  return 0;
}

}  // namespace app
