#include <iostream>

#include <nlohmann/json.hpp>

#include "tools/atomic_file.hpp"
#include "export_images.hpp"
#include "commands.hpp"
#include "component_source.hpp"
#include "cut_spec.hpp"
#include "tools/mesh_io.hpp"

namespace app {

const CommandSpec& cut_spec() {
  static const CommandSpec spec{
      "cut",
      "MODEL --plane px,py,pz,nx,ny,nz [--extent hw,hh --up ux,uy,uz] --out-front FILE --out-back FILE [--json]",
      "cut a model in two with a plane and cap the holes",
      "Splits MODEL by the plane through (px,py,pz) with normal (nx,ny,nz). The front part\n"
      "is the side the normal points to. Every closed loop the cut opens is patched with\n"
      "flat cap polygons, so each part is closed again where the input was.\n"
      "With --extent the plane is a rectangle (half width, half height; height along --up,\n"
      "default world up, or world -z on a plane within 26 degrees of level): only loops\n"
      "wholly inside it are cut, the rest stays whole.",
      {{"plane", "px,py,pz,nx,ny,nz", "point on the plane and its normal"},
       {"extent", "hw,hh", "bound the plane to a rectangle of these half extents"},
       {"up", "ux,uy,uz", "height direction of the rectangle (with --extent)"},
       {"out-front", "FILE", "write the front part (OBJ, PLY, STL, glTF, GLB)"},
       {"out-back", "FILE", "write the back part"},
       {"json", "", "print the cut report as JSON"}},
      1,
      1};
  return spec;
}

int run_cut(const ParsedArgs& args) {
  const auto plane_text = args.value("plane");
  if (!plane_text) throw UsageError("--plane is required");
  const auto front_path = args.value("out-front"), back_path = args.value("out-back");
  if (!front_path && !back_path) throw UsageError("give --out-front and/or --out-back");
  if (front_path && back_path) {
    try {
      tools::check_distinct_outputs({*front_path, *back_path});
    } catch (const tools::FileError& e) {
      throw UsageError(std::string("--out-front and --out-back: ") + e.what());
    }
  }
  if (args.value("up") && !args.value("extent")) throw UsageError("--up only applies to a bounded plane (--extent)");
  const auto plane_numbers = parse_numbers("--plane", *plane_text, 6);
  std::vector<double> extent, up;
  if (auto e = args.value("extent")) extent = parse_numbers("--extent", *e, 2);
  if (auto u = args.value("up")) up = parse_numbers("--up", *u, 3);
  const tools::CutPlane plane =
      make_cut_plane(plane_numbers, extent.empty() ? nullptr : &extent, up.empty() ? nullptr : &up);
  check_cut_plane(plane, "--plane");

  const auto model = import_model_file(args.positionals()[0]);
  print_refused_files(args.positionals()[0], model.report.refused_files);
  const tools::CutResult result = tools::cut_by_plane(model.mesh, plane);
  const tools::CutReport& r = result.report;
  auto empty_part = [&](const char* side) {
    std::string why = std::string("the ") + side + " part is empty: ";
    if (r.loops_skipped > 0)
      why += std::to_string(r.loops_skipped) + " cut loops cross the rectangle's border and were left uncut "
             "(make --extent larger)";
    else if (r.loops_outside > 0)
      why += "the cut loops lie outside the rectangle (move or enlarge it)";
    else
      why += "the plane misses the model";
    return std::runtime_error(why);
  };
  if (front_path) {
    if (result.front.face_count() == 0) throw empty_part("front");
    export_with_textures(result.front, model.textures, *front_path);
  }
  if (back_path) {
    if (result.back.face_count() == 0) throw empty_part("back");
    export_with_textures(result.back, model.textures, *back_path);
  }

  nlohmann::json chains = nlohmann::json::array();
  for (const auto& c : r.open_chains)
    chains.push_back({{"points", c.points.size()}, {"length", c.length}, {"gap", c.gap}});
  nlohmann::json j = {
      {"loops_cut", r.loops_cut},
      {"loops_skipped", r.loops_skipped},
      {"loops_outside", r.loops_outside},
      {"loops_not_separating", r.loops_not_separating},
      {"caps_made", r.caps_front + r.caps_back},
      {"caps_front", r.caps_front},
      {"caps_back", r.caps_back},
      {"open_chains", chains},
      {"split_faces", r.split_faces},
      {"boundary_edges", {{"before", r.boundary_edges_before},
                          {"front_after", r.front_boundary_edges_after},
                          {"back_after", r.back_boundary_edges_after}}},
      {"faces", {{"input", model.mesh.face_count()}, {"front", result.front.face_count()}, {"back", result.back.face_count()}}},
      {"time_ms", {{"total", r.total_ms}}},
  };
  // The stages are timed for inputs large enough that a clock reading does
  // not weigh on them (CutReport::kTimedStagesMinFaces); else only the total.
  if (model.mesh.face_count() >= tools::CutReport::kTimedStagesMinFaces)
    j["time_ms"].update({{"classify", r.classify_ms}, {"split", r.split_ms}, {"cap", r.cap_ms}, {"assemble", r.assemble_ms}});
  if (args.flag("json")) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "cut " << r.loops_cut << " loops (" << r.loops_skipped << " skipped at the rectangle's border), made "
              << (r.caps_front + r.caps_back) << " caps, " << r.open_chains.size() << " open chains left\n"
              << "front: " << result.front.face_count() << " faces, back: " << result.back.face_count()
              << " faces, in " << r.total_ms << " ms\n";
  }
  return 0;
}

}  // namespace app
