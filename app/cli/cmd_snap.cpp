#include <iostream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "component_source.hpp"
#include "composition.hpp"
#include "composition_geometry.hpp"
#include "tools/mesh_io.hpp"
#include "undo_stack.hpp"

namespace app {

namespace {

nlohmann::json vec(const tools::Vec3& v) { return {v.x, v.y, v.z}; }

nlohmann::json face_json(const tools::SnappedFace& f) {
  return {{"normal", vec(f.normal)}, {"centroid", vec(f.centroid)}, {"area", f.area}};
}

}  // namespace

nlohmann::json snap_result_json(const tools::SnapResult& r) {
  const double deg = 180.0 / std::numbers::pi;
  return {{"master_face", face_json(r.master_face)},
          {"slave_face", face_json(r.slave_face)},
          {"rotation", {r.rotation.w, r.rotation.x, r.rotation.y, r.rotation.z}},
          {"phase1_angle_degrees", r.phase1_angle * deg},
          {"phase2_angle_degrees", r.phase2_angle * deg},
          {"translation", vec(r.translation)},
          {"scale", r.scale},
          {"slave_transform", transform_to_json(r.slave_transform)},
          {"fit",
           {{"master_covered", r.fit.master_covered},
            {"slave_covered", r.fit.slave_covered},
            {"residual_angle_degrees", r.fit.residual_angle * deg},
            {"residual_offset", r.fit.residual_offset}}},
          {"time_us",
           {{"find_faces", r.timings.find_faces_us}, {"align", r.timings.align_us}, {"fit", r.timings.fit_us},
            {"total", r.timings.total_us}}}};
}

const CommandSpec& snap_spec() {
  static const CommandSpec spec{
      "snap",
      "--master A --slave B [--slave-transform JSON] [--no-resize] --out FILE [--json]",
      "snap one component onto another through their best-matching flat faces",
      "A and B are model files or library components (lib:ID). The master stays put; the\n"
      "slave, placed by --slave-transform (default: where its file puts it), is turned so\n"
      "its attachable face (where the line between the two centroids leaves it) lies on\n"
      "the master's, edges aligned, and (unless --no-resize) scaled to fit the master's face.\n"
      "FILE: a model file (both parts merged) or a .archcollage composition.\n"
      "JSON transform: {\"translation\": [x,y,z], \"rotation\": [w,x,y,z], \"scale\": s}.",
      {{"master", "A", "the component that stays put"},
       {"slave", "B", "the component that moves"},
       {"slave-transform", "JSON", "the slave's placement before snapping"},
       {"no-resize", "", "keep the slave's size"},
       {"out", "FILE", "write the result (.archcollage, .obj, .glb, ...)"},
       {"library", "PATH", "library for lib:ID references"},
       {"json", "", "print the faces, the transform applied, the fit score and the time"}},
      0,
      0};
  return spec;
}

int run_snap(const ParsedArgs& args) {
  const auto master_ref = args.value("master"), slave_ref = args.value("slave"), out = args.value("out");
  if (!master_ref || !slave_ref) throw UsageError("--master and --slave are required");
  if (!out) throw UsageError("--out FILE is required");
  tools::Transform slave_transform;
  if (auto t = args.value("slave-transform")) {
    const auto j = nlohmann::json::parse(*t, nullptr, false);
    if (j.is_discarded()) throw UsageError("--slave-transform: not valid JSON: " + *t);
    slave_transform = transform_from_json(j, "--slave-transform");
  }
  const auto library = args.value("library");
  const SourcedComponent master = load_component(*master_ref, library);
  const SourcedComponent slave = load_component(*slave_ref, library);

  Composition doc;
  UndoStack undo(doc);
  auto asset = [&](const SourcedComponent& c) {
    return doc.add_asset(make_component_asset(c.name, c.label, c.library_id, c.mesh, c.textures));
  };
  undo.apply(add_instance(asset(master), master.name, {}));
  const InstanceId master_id = doc.instances().back().id;
  undo.apply(make_master(master_id));
  undo.apply(add_instance(asset(slave), slave.name, slave_transform));
  const InstanceId slave_id = doc.instances().back().id;

  tools::SnapOptions options;
  if (args.flag("no-resize")) options.auto_resize = tools::AutoResize::off;
  const tools::SnapResult result = snap_instances(doc, master_id, slave_id, options);
  undo.apply(move_with_slaves(slave_id, result.slave_transform));
  undo.apply(make_master(master_id));

  if (is_composition_file(*out))
    save_composition(doc, *out);
  else
    export_composition(doc, *out);

  if (args.flag("json")) {
    std::cout << snap_result_json(result).dump(2) << "\n";
  } else {
    std::cout << "snapped " << slave.name << " onto " << master.name << ": turned "
              << result.phase1_angle * 180 / std::numbers::pi << " + " << result.phase2_angle * 180 / std::numbers::pi
              << " degrees, scaled " << result.scale << ", faces cover " << 100 * result.fit.master_covered
              << "% / " << 100 * result.fit.slave_covered << "% of each other\n";
  }
  return 0;
}

}  // namespace app
