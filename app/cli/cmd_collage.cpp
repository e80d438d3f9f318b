// archcollage collage: a target shape conveyed by library components placed
// on it (Gal et al., "3D Collage"; the algorithm is tools/collage.hpp), saved
// as an ordinary composition so every other command works on the result.
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "collage_cache.hpp"
#include "commands.hpp"
#include "component_library.hpp"
#include "component_source.hpp"
#include "composition.hpp"
#include "composition_geometry.hpp"
#include "tools/collage.hpp"
#include "tools/collage_finish.hpp"

namespace app {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct Target {
  tools::PolygonMesh mesh;
  std::optional<std::int64_t> library_id;  ///< a lib:ID target, left out of the elements
  std::string units_note;                  ///< how a model file's unit was taken, when it was scaled
};

// TARGET as one mesh in metres: a library component, a composition's
// instances as placed, or a model file scaled as `compose add` scales one.
Target load_target(const std::string& reference, ComponentLibrary& library) {
  Target t;
  if (reference.rfind("lib:", 0) == 0) {
    const std::int64_t id = parse_int("'" + reference + "'", reference.substr(4), 1, std::numeric_limits<int>::max());
    try {
      (void)library.summary(id);
    } catch (const std::out_of_range& e) {
      throw UsageError("target " + reference + ": " + e.what() + " " + library.path().string());
    }
    t.mesh = library.mesh(id);
    t.library_id = id;
    return t;
  }
  if (is_composition_file(reference)) {
    const Composition doc = load_composition(reference);
    for (const Instance& i : doc.instances()) t.mesh.append(instance_world_mesh(doc, i.id));
    return t;
  }
  SourcedComponent c = load_component(reference, std::nullopt, FileUnits::metres);
  if (c.units && c.units->metres_per_unit != 1.0) t.units_note = "its unit taken as " + unit_phrase(c.units->metres_per_unit);
  t.mesh = std::move(c.mesh);
  return t;
}

double parse_share(const ParsedArgs& args, const std::string& name, double fallback) {
  const auto text = args.value(name);
  if (!text) return fallback;
  const double v = parse_number("--" + name, *text);
  if (!(v >= 0.0 && v <= 1.0)) throw UsageError("--" + name + " " + *text + ": a share, from 0 to 1, is expected");
  return v;
}

std::vector<std::int64_t> parse_ids(const std::string& text) {
  std::vector<std::int64_t> ids;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    ids.push_back(parse_int("--components", item, 1, std::numeric_limits<int>::max()));
  if (ids.empty()) throw UsageError("--components: expected component ids, as 3,7,12");
  return ids;
}

// The components the collage is made of: all of the library's, or those with
// the given labels and/or ids, less the target itself.
std::vector<ComponentSummary> choose_elements(ComponentLibrary& library, const ParsedArgs& args,
                                              std::optional<std::int64_t> target_id) {
  std::set<std::string> labels;
  for (const std::string& l : args.values("label")) {
    try {
      check_label(l);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--label: ") + e.what());
    }
    labels.insert(l);
  }
  std::optional<std::set<std::int64_t>> ids;
  if (const auto text = args.value("components")) {
    const auto list = parse_ids(*text);
    ids.emplace(list.begin(), list.end());
    for (const std::int64_t id : *ids) {
      try {
        (void)library.summary(id);
      } catch (const std::out_of_range& e) {
        throw UsageError(std::string("--components: ") + e.what() + " " + library.path().string());
      }
    }
  }
  std::vector<ComponentSummary> out;
  for (const ComponentSummary& c : library.list()) {
    if (!labels.empty() && !labels.count(c.label)) continue;
    if (ids && !ids->count(c.id)) continue;
    if (target_id && c.id == *target_id) continue;
    out.push_back(c);
  }
  if (out.empty())
    throw UsageError("no elements to make the collage of: " +
                     std::string(library.list().empty() ? "the library " + library.path().string() + " is empty"
                                                        : "no component of " + library.path().string() +
                                                              " matches --label/--components" +
                                                              (target_id ? " besides the target" : "")));
  return out;
}

double surface_area(const tools::PolygonMesh& mesh) {
  double a = 0.0;
  for (tools::PolygonMesh::Index f = 0; f < mesh.face_count(); ++f) a += mesh.face_area(f);
  return a;
}

nlohmann::json ms(double seconds) { return std::round(seconds * 1e4) / 10.0; }

// What the command line asks for, every parameter checked before anything slow runs.
struct CollageRequest {
  tools::AssemblyParams params;
  std::optional<double> proportion;  ///< each element's, when given
  tools::MatchOptions match_options;
  std::string finish;  ///< "snap" or "none"
  tools::TargetOptions target_options;
};

CollageRequest parse_collage_request(const ParsedArgs& args) {
  CollageRequest r;
  tools::AssemblyParams& params = r.params;
  if (const auto a = args.value("alpha")) {
    params.alpha = parse_number("--alpha", *a);
    if (!(params.alpha >= 0.0)) throw UsageError("--alpha " + *a + ": must be 0 or more");
  }
  params.min_size = parse_share(args, "min-size", params.min_size);
  params.visibility = parse_share(args, "visibility", params.visibility);
  params.overlap = parse_share(args, "overlap", params.overlap);
  if (const auto p = args.value("proportion")) {
    r.proportion = parse_number("--proportion", *p);
    if (!(*r.proportion > 0.0)) throw UsageError("--proportion " + *p + ": must be more than 0");
  }
  if (const auto e = args.value("tolerance")) {
    if (!r.proportion) throw UsageError("--tolerance is the tolerance of --proportion, which is not given");
    params.proportion_tolerance = parse_number("--tolerance", *e);
    if (!(params.proportion_tolerance >= 0.0)) throw UsageError("--tolerance " + *e + ": must be 0 or more");
  }
  if (const auto n = args.value("max-elements"))
    params.max_elements = std::size_t(parse_int("--max-elements", *n, 1, 100000));
  if (args.flag("upright") && args.flag("free")) throw UsageError("--upright and --free exclude each other");
  r.match_options.mode = args.flag("free") ? tools::FrameMode::free : tools::FrameMode::upright;
  r.finish = args.value("finish").value_or("none");
  if (r.finish != "snap" && r.finish != "none") throw UsageError("--finish " + r.finish + ": use snap or none");
  if (const auto s = args.value("seed"))
    r.target_options.seed = std::uint64_t(parse_int("--seed", *s, 0, std::numeric_limits<int>::max()));
  return r;
}

// The chosen components pre-processed (from the library's cache, computed
// where missing); those without a surface are left out, with a note.
struct CollageElements {
  std::vector<tools::CollageElement> elements;
  std::vector<ComponentSummary> used;  // parallel to elements
  CollageCacheStats cache;
};

CollageElements preprocess_elements(ComponentLibrary& library, const std::vector<ComponentSummary>& chosen,
                                    StderrProgress& progress) {
  CollageElements out;
  for (std::size_t i = 0; i < chosen.size(); ++i) {
    const std::string stage =
        "pre-processing element " + std::to_string(i + 1) + " of " + std::to_string(chosen.size()) + ",";
    progress.report(stage, 0.0);
    try {
      out.elements.push_back(collage_element_for(library, chosen[i].id, library_preprocess_options(),
                                                 progress.control(stage + " "), &out.cache));
      out.used.push_back(chosen[i]);
    } catch (const tools::CollageError& e) {
      std::cerr << "note: component " << chosen[i].id << " (" << chosen[i].name << ") is left out: " << e.what() << "\n";
    }
  }
  const CollageCacheStats& cache = out.cache;
  if (!cache.damaged.empty())
    std::cerr << "note: the library's collage cache was damaged for " << cache.damaged.size()
              << (cache.damaged.size() == 1 ? " component" : " components") << " and recomputed (first: "
              << cache.damaged.front() << ")\n";
  if (!cache.store_error.empty())
    std::cerr << "note: the collage pre-processing could not be kept in the library (" << cache.store_error << ")\n";
  if (out.elements.empty()) throw UsageError("no elements to make the collage of: no chosen component has a surface");
  return out;
}

// Every used element's mesh, read from the library once, when first asked for.
class ElementMeshes {
 public:
  ElementMeshes(ComponentLibrary& library, const std::vector<ComponentSummary>& used) : library_(library), used_(used) {}
  const tools::PolygonMesh& operator()(std::uint32_t element) {
    auto it = meshes_.find(element);
    if (it == meshes_.end()) it = meshes_.emplace(element, library_.mesh(used_[element].id)).first;
    return it->second;
  }

 private:
  ComponentLibrary& library_;
  const std::vector<ComponentSummary>& used_;
  std::map<std::uint32_t, tools::PolygonMesh> meshes_;
};

// The made collage, and what is reported of it. The matches point into the
// library and the target, so it stays where it was made.
struct Collage {
  Collage() = default;
  Collage(const Collage&) = delete;
  Collage& operator=(const Collage&) = delete;
  tools::CollageLibrary library;
  tools::CollageTarget target;
  tools::CollageMatches matches;
  tools::CollageResult result;
  tools::FinishReport finished;
  std::map<std::size_t, const tools::FinishMove*> moved;  // by placed index, for the snapped ones
  tools::CollageTimes times;
};

// Target, matching, assembly and (with --finish snap) the finish, each timed.
void make_collage(Collage& c, const Target& target, const std::string& reference, const CollageRequest& request,
                  CollageElements& prepared, ElementMeshes& meshes, StderrProgress& progress) {
  auto t0 = Clock::now();
  c.library = tools::build_library(std::move(prepared.elements));
  c.times.library = seconds_since(t0);

  t0 = Clock::now();
  try {
    c.target = tools::prepare_target(target.mesh, request.target_options, progress.control());
  } catch (const tools::CollageCancelled&) {
    throw;
  } catch (const tools::CollageError& e) {
    throw UsageError("target " + reference + ": " + e.what());
  }
  c.times.target = seconds_since(t0);

  t0 = Clock::now();
  c.matches = tools::match_target(c.target, c.library, request.match_options, progress.control());
  c.times.match = seconds_since(t0);

  tools::AssemblyParams params = request.params;
  if (request.proportion) params.proportions.assign(prepared.used.size(), *request.proportion);
  t0 = Clock::now();
  c.result = tools::assemble_collage(c.matches, params, progress.control());
  c.times.assemble = seconds_since(t0);

  if (request.finish == "snap") {
    // Every element's mesh: it snaps onto any of them.
    std::vector<tools::PolygonMesh> all;
    for (std::uint32_t e = 0; e < prepared.used.size(); ++e) all.push_back(meshes(e));
    t0 = Clock::now();
    c.finished = tools::finish_architectural(c.result, c.matches, all);
    c.times.finish = seconds_since(t0);
    for (const tools::FinishMove& m : c.finished.moves) c.moved[m.placed] = &m;
  }
}

// The composition: one instance per placed element, in placement order, so
// a snapped element's master (placed before it) comes first.
Composition collage_composition(const Collage& collage, const std::vector<ComponentSummary>& used,
                                ComponentLibrary& library, ElementMeshes& meshes) {
  Composition doc;
  CompositionState state;
  std::map<std::int64_t, std::string> asset_of;
  std::map<std::int64_t, std::vector<tools::EmbeddedTexture>> textures_of;
  for (std::size_t k = 0; k < collage.result.placed.size(); ++k) {
    const tools::PlacedElement& p = collage.result.placed[k];
    const ComponentSummary& c = used[p.element];
    if (!asset_of.count(c.id)) {
      if (!textures_of.count(c.model_id)) textures_of[c.model_id] = library.textures(c.model_id);
      asset_of[c.id] = doc.add_asset(make_component_asset(c.name, c.label, c.id, meshes(p.element), textures_of[c.model_id]));
    }
    Instance inst;
    inst.id = state.next_id++;
    inst.component = asset_of[c.id];
    inst.name = c.name;
    inst.transform = p.transform;
    if (auto m = collage.moved.find(k); m != collage.moved.end() && m->second->onto >= 0)
      inst.master = state.instances[std::size_t(m->second->onto)].id;
    state.instances.push_back(std::move(inst));
  }
  doc.replace_state(std::move(state));
  return doc;
}

nlohmann::json placed_elements_json(const Collage& collage, const Composition& doc,
                                    const std::vector<ComponentSummary>& used, double alpha) {
  nlohmann::json placed = nlohmann::json::array();
  for (std::size_t k = 0; k < collage.result.placed.size(); ++k) {
    const tools::PlacedElement& p = collage.result.placed[k];
    const ComponentSummary& c = used[p.element];
    nlohmann::json best = nlohmann::json::array();
    for (std::size_t a = 0; a < p.alternatives.size() && a < 5; ++a)
      best.push_back(collage.matches.candidates[p.alternatives[a]].score(alpha));
    nlohmann::json element = {{"instance", doc.instances()[k].id},
                              {"component", c.id},
                              {"name", c.name},
                              {"label", c.label},
                              {"transform", transform_to_json(doc.instances()[k].transform)},
                              {"score", p.score},
                              {"share", p.share},
                              {"new_share", p.new_share},
                              {"candidates", {{"count", p.alternatives.size()}, {"best_scores", best}}}};
    if (auto m = collage.moved.find(k); m != collage.moved.end())
      element["snapped"] = {{"onto", m->second->onto >= 0 ? nlohmann::json(doc.instances()[std::size_t(m->second->onto)].id)
                                                           : nlohmann::json("ground")},
                            {"distance", m->second->distance},
                            {"angle_degrees", m->second->angle * 180.0 / 3.14159265358979323846}};
    placed.push_back(element);
  }
  return placed;
}

void print_collage_json(const Collage& collage, const Composition& doc, const CollageElements& prepared,
                        const std::string& reference, double alpha, Clock::time_point start) {
  const tools::CollageResult& result = collage.result;
  const tools::CollageTimes& times = collage.times;
  const CollageCacheStats& cache = prepared.cache;
  std::cout << nlohmann::json{{"target", {{"source", reference},
                                          {"diagonal", collage.target.diagonal},
                                          {"area", collage.target.area}}},
                              {"elements", placed_elements_json(collage, doc, prepared.used, alpha)},
                              {"element_count", result.placed.size()},
                              {"coverage", result.coverage},
                              {"protrusion", result.protrusion},
                              {"candidates", collage.matches.candidates.size()},
                              {"library_elements", prepared.used.size()},
                              {"snapped", collage.finished.snapped},
                              {"cache", {{"hits", cache.hits}, {"computed", cache.computed},
                                         {"damaged", cache.damaged.size()}}},
                              {"time_ms", {{"preprocess", ms(times.preprocess)},
                                           {"library", ms(times.library)},
                                           {"target", ms(times.target)},
                                           {"match", ms(times.match)},
                                           {"assemble", ms(times.assemble)},
                                           {"finish", ms(times.finish)},
                                           {"total", ms(seconds_since(start))}}}}
                       .dump(2)
            << "\n";
}

void print_collage_summary(const Collage& collage, const Composition& doc, const std::vector<ComponentSummary>& used,
                           bool snapped, const Target& target, const std::string& out, bool composition) {
  const tools::CollageResult& result = collage.result;
  std::cout << "placed " << result.placed.size() << " elements from " << used.size() << " components, covering "
            << std::lround(100.0 * result.coverage) << "% of the target (" << std::lround(100.0 * result.protrusion)
            << "% of their surface protrudes)";
  if (snapped) std::cout << "; " << collage.finished.snapped << " snapped";
  std::cout << "\n";
  for (std::size_t k = 0; k < result.placed.size(); ++k) {
    const ComponentSummary& c = used[result.placed[k].element];
    std::cout << "  " << doc.instances()[k].id << "  lib:" << c.id << "  " << c.name << "  covers "
              << std::lround(100.0 * result.placed[k].share) << "%\n";
  }
  if (!target.units_note.empty()) std::cout << "note: the target is in metres, " << target.units_note << "\n";
  std::cout << (composition ? "saved to " : "exported to ") << out << "\n";
}

}  // namespace

const CommandSpec& collage_spec() {
  static const CommandSpec spec{
      "collage",
      "TARGET --out FILE.archcollage [options]",
      "convey a target shape by library components placed on it (3D collage)",
      "Matches surface patches of the target with patches of library components, scores\n"
      "each candidate placement against the target's biased distance field and places the\n"
      "best ones greedily under the size, visibility, overlap and proportion constraints\n"
      "(Gal et al., \"3D Collage\"). The result is a composition: one instance per placed\n"
      "component at its placed transform.\n"
      "TARGET: a model file (scaled to metres as compose add takes one), lib:ID (that\n"
      "component, which is then no element), or a .archcollage composition (all its\n"
      "instances as placed). Elements: the library's components, or those --label and\n"
      "--components choose. Their pre-processing is kept in the library (computed at\n"
      "library add, else on first use).\n"
      "With --finish snap, each element that nearly touches an earlier one (or the ground)\n"
      "is snapped onto it and becomes its slave, so the result reads as one massing.",
      {{"library", "PATH", "the library file (default: $ARCHCOLLAGE_LIBRARY, else per user)"},
       {"label", "LABEL", "only components with this label (top, central, bottom, side); repeatable", true},
       {"components", "ID,...", "only these components"},
       {"alpha", "A", "protrusion penalty: the field outside falls to 0 at 1/A of the target's diagonal "
                      "(default 80; >= 0)"},
       {"min-size", "S", "least share of the target an element covers (default 0.03)"},
       {"visibility", "M", "most share of an element's coverage already covered (default 0.35)"},
       {"overlap", "X", "most share of an element's volume inside those placed (default 0.35)"},
       {"proportion", "P", "each element's oriented-box diagonal over the target's, within --tolerance"},
       {"tolerance", "E", "relative tolerance of --proportion (default 0.25)"},
       {"max-elements", "N", "place at most N elements (default 64)"},
       {"upright", "", "turn elements about the vertical only (the default)"},
       {"free", "", "any rotation (the paper's mode)"},
       {"finish", "snap|none", "snap nearly touching elements together (default none)"},
       {"seed", "N", "seed of the target's sampling (default 7); the same seed gives the same file"},
       {"out", "FILE", "where to save (.archcollage, or a model file to export)"},
       {"json", "", "print the placed elements, coverage, protrusion and stage times as JSON"}},
      1,
      1};
  return spec;
}

int run_collage(const ParsedArgs& args) {
  const auto start = Clock::now();
  const auto out = args.value("out");
  if (!out) throw UsageError("--out FILE.archcollage is required");
  const std::string reference = args.positionals()[0];
  const CollageRequest request = parse_collage_request(args);

  ComponentLibrary library = open_library(args.value("library") ? std::optional<std::filesystem::path>(*args.value("library"))
                                                                : std::nullopt);
  const Target target = load_target(reference, library);
  if (target.mesh.face_count() == 0) throw UsageError("target " + reference + " is empty (it has no faces)");
  if (!(surface_area(target.mesh) > 0.0))
    throw UsageError("target " + reference + " has no surface (all its faces have zero area)");
  const std::vector<ComponentSummary> chosen = choose_elements(library, args, target.library_id);

  StderrProgress progress("collage");
  const auto t0 = Clock::now();
  CollageElements prepared = preprocess_elements(library, chosen, progress);
  const double preprocess_seconds = seconds_since(t0);
  ElementMeshes meshes(library, prepared.used);
  Collage collage;
  make_collage(collage, target, reference, request, prepared, meshes, progress);
  collage.times.preprocess = preprocess_seconds;

  const Composition doc = collage_composition(collage, prepared.used, library, meshes);
  const bool composition = is_composition_file(*out);
  if (composition)
    save_composition(doc, *out);
  else
    export_composition(doc, *out);

  if (args.flag("json"))
    print_collage_json(collage, doc, prepared, reference, request.params.alpha, start);
  else
    print_collage_summary(collage, doc, prepared.used, request.finish == "snap", target, *out, composition);
  return 0;
}

}  // namespace app
