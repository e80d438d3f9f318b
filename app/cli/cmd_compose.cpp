#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "component_library.hpp"
#include "component_source.hpp"
#include "composition.hpp"
#include "add_placement.hpp"
#include "composition_geometry.hpp"
#include "paints.hpp"
#include "tools/atomic_file.hpp"
#include "tools/closest_point.hpp"
#include "tools/mesh_io.hpp"
#include "undo_stack.hpp"

namespace app {

nlohmann::json snap_result_json(const tools::SnapResult& r);  // cmd_snap.cpp

namespace {

const std::vector<std::string> kActions = {"add",   "make-master", "snap",   "swap", "move",   "turn",
                                           "scale", "paint",       "deform", "remove", "undo", "redo"};

bool is_action(const std::string& word) { return std::find(kActions.begin(), kActions.end(), word) != kActions.end(); }

/// Splits "add lib:3 add lib:7 snap 2" into one token list per action.
std::vector<std::vector<std::string>> split_actions(const std::vector<std::string>& words, const std::string& where) {
  std::vector<std::vector<std::string>> out;
  for (const std::string& w : words) {
    if (is_action(w))
      out.push_back({w});
    else if (out.empty())
      throw UsageError(where + ": '" + w + "' is not an action (add, make-master, snap, swap, move, turn, scale, "
                               "paint, deform, remove, undo, redo)");
    else
      out.back().push_back(w);
  }
  return out;
}

class Composer {
 public:
  Composer(Composition& doc, const std::optional<std::string>& library) : doc_(doc), undo_(doc), library_(library) {}

  void run(const std::vector<std::string>& action) {
    const std::string& verb = action[0];
    const std::string where = "action '" + join(action) + "'";
    auto arg = [&](std::size_t i) -> const std::string& {
      if (i >= action.size()) throw UsageError(where + ": missing argument");
      return action[i];
    };
    auto instance = [&](std::size_t i) {
      const InstanceId id = static_cast<InstanceId>(parse_int(where + ": instance", arg(i), 1, std::numeric_limits<int>::max()));
      (void)doc_.instance(id);
      return id;
    };
    if (verb == "add") {
      // A model file joins library parts in metres, as `library add` would take it.
      const SourcedComponent c = load_component(arg(1), library_, FileUnits::metres);

      // Parts keep the coordinates of the model they were cut from, which say
      // nothing about where they go here: at x,y,z (the centre of its bottom)
      // when given, else onto the current master (place_added_part).
      AddedPartPlacement placed;
      if (action.size() >= 4 && action[2] == "at") {
        const auto v = parse_numbers(where, action[3], 3);
        const tools::Aabb local = c.mesh.bounding_box();
        placed.transform = tools::Transform::from_translation(tools::Vec3(v[0], v[1], v[2]) -
                                                              tools::Vec3(local.center().x, local.min.y, local.center().z));
      } else if (action.size() >= 3) {
        throw UsageError(where + ": expected 'add REF' or 'add REF at x,y,z'");
      } else {
        std::optional<ComponentLibrary> library;
        if (c.library_id && doc_.state().active_master)
          library.emplace(open_library(library_ ? std::optional<std::filesystem::path>(*library_) : std::nullopt));
        placed = place_added_part(doc_, library ? &*library : nullptr, c.library_id, c.label, c.mesh, 0.0);
      }
      const std::optional<InstanceId> master = doc_.state().active_master;
      const std::string hash =
          doc_.add_asset(make_component_asset(c.name, c.label, c.library_id, c.mesh, c.textures));
      undo_.apply(add_instance(hash, c.name, placed.transform));
      const bool rescaled = c.units && c.units->metres_per_unit != 1.0;
      say("added instance " + std::to_string(doc_.instances().back().id) + " (" + c.name + ")" +
          (placed.beside_in_source ? ", where it sits beside instance " + std::to_string(*master) + " in its model" : "") +
          (rescaled ? ", its unit taken as " + unit_phrase(c.units->metres_per_unit) + " (" +
                          metres_text(tools::largest_extent(c.mesh.bounding_box())) + " across)"
                    : ""));
    } else if (verb == "make-master") {
      undo_.apply(make_master(instance(1)));
    } else if (verb == "snap") {
      const InstanceId id = instance(1);
      const auto master = doc_.instance(id).master;
      if (!master) throw CompositionError(where + ": instance " + std::to_string(id) + " has no master to snap onto");
      tools::SnapOptions options;
      if (action.size() > 2 && action[2] == "no-resize") options.auto_resize = tools::AutoResize::off;
      const tools::SnapResult r = snap_instances(doc_, *master, id, options);
      undo_.apply(move_with_slaves(id, r.slave_transform));
      last_snap_ = snap_result_json(r);
      say("snapped instance " + std::to_string(id) + " onto " + std::to_string(*master) + " (faces cover " +
          std::to_string(int(100 * r.fit.master_covered)) + "% / " + std::to_string(int(100 * r.fit.slave_covered)) +
          "%)");
    } else if (verb == "swap") {
      undo_.apply(swap_roles(instance(1)));
    } else if (verb == "move") {
      const InstanceId id = instance(1);
      const auto v = parse_numbers(where, arg(2), 3);
      tools::Transform t = doc_.instance(id).transform;
      t.translation = {v[0], v[1], v[2]};
      undo_.apply(move_with_slaves(id, t));
    } else if (verb == "turn") {
      // Turn about the instance's own centroid, so it stays where it is.
      const InstanceId id = instance(1);
      const auto v = parse_numbers(where, arg(2), 4);
      const tools::Vec3 axis(v[0], v[1], v[2]);
      if (glm::length(axis) == 0) throw UsageError(where + ": the axis is zero");
      undo_.apply(move_with_slaves(id, turned_in_place(doc_, id, axis, v[3])));
    } else if (verb == "scale") {
      // Scale about the centre of the instance's bottom, so it stays standing where it is.
      const InstanceId id = instance(1);
      const double s = parse_number(where, arg(2));
      if (!(s > 0)) throw UsageError(where + ": the scale must be positive");
      undo_.apply(move_with_slaves(id, scaled_in_place(doc_, id, s)));
    } else if (verb == "paint") {
      if (!paint_colour(arg(2))) {
        std::string names;
        for (const Paint& p : paints()) names += (names.empty() ? "" : ", ") + p.name;
        throw UsageError(where + ": unknown paint '" + arg(2) + "' (paints: " + names + ")");
      }
      undo_.apply(set_texture(instance(1), arg(2)));
    } else if (verb == "deform") {
      // deform N x,y,z h [resolution]: lift the face at world point x,y,z by h along its normal.
      const InstanceId id = instance(1);
      const auto p = parse_numbers(where, arg(2), 3);
      const double h = parse_number(where, arg(3));
      const int resolution = action.size() > 4 ? parse_int(where, action[4], 1, 64) : 10;
      const Instance& inst = doc_.instance(id);
      const tools::PolygonMesh local = instance_local_mesh(doc_, id);
      const tools::Vec3 local_point = inst.transform.apply_inverse_point({p[0], p[1], p[2]});
      const tools::FaceAtPoint face = tools::face_at_point(local, local_point);
      tools::BezierDeformation d = tools::make_bezier_deformation(local, face.face, resolution, resolution);
      // h is a world distance along the face normal; offsets live in the component's frame.
      const tools::Vec3 world_normal = inst.transform.apply_normal(local.face_normal(face.face));
      const tools::Vec3 local_offset = inst.transform.apply_inverse_vector(world_normal * h);
      tools::offset_control_points(d, tools::kCentralControlPoints, local_offset);
      (void)tools::apply_bezier_deformation(local, d);  // refuse bad faces before the document changes
      undo_.apply(set_deformations(id, inst.deformations.with(inst.deformations.size(), d)));
    } else if (verb == "remove") {
      undo_.apply(remove_instance(instance(1)));
    } else if (verb == "undo") {
      if (!undo_.can_undo()) throw CompositionError(where + ": nothing to undo");
      undo_.undo();
    } else if (verb == "redo") {
      if (!undo_.can_redo()) throw CompositionError(where + ": nothing to redo");
      undo_.redo();
    }
  }

  [[nodiscard]] const nlohmann::json& last_snap() const { return last_snap_; }
  bool quiet = false;

 private:
  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& w : v) s += (s.empty() ? "" : " ") + w;
    return s;
  }
  void say(const std::string& line) const {
    if (!quiet) std::cout << line << "\n";
  }
  Composition& doc_;
  UndoStack undo_;
  std::optional<std::string> library_;
  nlohmann::json last_snap_;
};

}  // namespace

const CommandSpec& compose_spec() {
  static const CommandSpec spec{
      "compose",
      "[--from FILE.archcollage] [--script FILE] ACTION... --out FILE [--json]",
      "build a composition from library components in a script",
      "Runs actions in order, each as an undoable edit, and saves the composition.\n"
      "Actions (instances are numbered 1, 2, ... in load order):\n"
      "  add REF [at x,y,z]      load a component (lib:ID or a model file) with the centre of\n"
      "                          its bottom at x,y,z (default: on the current master's top face;\n"
      "                          a bottom part under its bottom face, a side part against a wall;\n"
      "                          a part of the master's building where it sat beside it);\n"
      "                          it becomes a slave of the current master, then the master\n"
      "                          (a model file comes in metres, its unit taken as library add\n"
      "                          takes it)\n"
      "  make-master N           the next add attaches to instance N\n"
      "  snap N [no-resize]      snap instance N onto its master\n"
      "  swap N                  swap instance N with its master\n"
      "  move N x,y,z            place instance N at x,y,z\n"
      "  turn N ax,ay,az,deg     turn instance N about its centroid\n"
      "  scale N s               scale instance N about the centre of its bottom\n"
      "  paint N NAME            texture-mode paint for instance N\n"
      "  deform N x,y,z h [res]  lift the face at world point x,y,z by h (Bezier patch)\n"
      "  remove N | undo | redo\n"
      "A script file holds the same actions, one per line (# starts a comment).\n"
      "FILE: a .archcollage composition, or a model file (.glb, .obj, ...) to export;\n"
      "with --from and no actions, compose just converts or exports.",
      {{"from", "FILE.archcollage", "start from this composition"},
       {"script", "FILE", "read actions from a file (before those on the command line)"},
       {"out", "FILE", "where to save"},
       {"library", "PATH", "library for lib:ID references"},
       {"json", "", "print the instances and the last snap as JSON"}},
      0,
      100000};
  return spec;
}

int run_compose(const ParsedArgs& args) {
  const auto out = args.value("out");
  if (!out) throw UsageError("--out FILE is required");
  std::vector<std::vector<std::string>> actions;
  if (auto script = args.value("script")) {
    std::istringstream lines(tools::read_file(*script));
    std::string line;
    int number = 0;
    while (std::getline(lines, line)) {
      ++number;
      if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
      std::istringstream words(line);
      std::vector<std::string> tokens;
      for (std::string w; words >> w;) tokens.push_back(w);
      if (tokens.empty()) continue;
      for (auto& a : split_actions(tokens, *script + ":" + std::to_string(number))) actions.push_back(std::move(a));
    }
  }
  for (auto& a : split_actions(args.positionals(), "command line")) actions.push_back(std::move(a));
  if (actions.empty() && !args.value("from"))
    throw UsageError("no actions given (see archcollage compose --help)");

  Composition doc = args.value("from") ? load_composition(*args.value("from")) : Composition();
  Composer composer(doc, args.value("library"));
  composer.quiet = args.flag("json");
  for (const auto& a : actions) composer.run(a);

  const bool composition = is_composition_file(*out);
  if (composition)
    save_composition(doc, *out);
  else
    export_composition(doc, *out);

  if (args.flag("json")) {
    nlohmann::json instances = nlohmann::json::array();
    for (const Instance& i : doc.instances())
      instances.push_back({{"id", i.id},
                           {"name", i.name},
                           {"master", i.master ? nlohmann::json(*i.master) : nlohmann::json()},
                           {"transform", transform_to_json(i.transform)},
                           {"deformations", i.deformations.size()},
                           {"texture", i.texture}});
    std::cout << nlohmann::json{{"instances", instances}, {"last_snap", composer.last_snap()}}.dump(2) << "\n";
  } else {
    std::cout << (composition ? "saved " : "exported ") << doc.instances().size() << " instances to " << *out << "\n";
  }
  return 0;
}

}  // namespace app
