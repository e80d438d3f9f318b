#include <algorithm>
#include <iostream>
#include <set>

#include <nlohmann/json.hpp>

#include "collage_cache.hpp"
#include "commands.hpp"
#include "component_source.hpp"
#include "component_library.hpp"
#include "composition_geometry.hpp"
#include "cut_spec.hpp"
#include "library_ingest.hpp"
#include "model_source.hpp"
#include "render_bridge.hpp"
#include "thumbnail_maker.hpp"
#include "tools/atomic_file.hpp"
#include "tools/mesh_io.hpp"
#include "tools/mesh_measures.hpp"

namespace app {

namespace {

const OptionSpec kLibraryOption{"library", "PATH", "the library file (default: $ARCHCOLLAGE_LIBRARY, else per user)"};
const OptionSpec kJsonOption{"json", "", "print JSON"};

std::int64_t parse_id(const std::string& text) {
  return parse_int("component ID", text, 1, std::numeric_limits<int>::max());
}

ComponentLibrary library_from(const ParsedArgs& args) {
  const auto path = args.value("library");
  return open_library(path ? std::optional<std::filesystem::path>(*path) : std::nullopt);
}

nlohmann::json summary_json(const ComponentSummary& c) {
  return {{"id", c.id},         {"model_id", c.model_id},   {"model", c.model_name},
          {"name", c.name},     {"label", c.label},         {"suggested_label", c.suggested_label},
          {"vertices", c.vertices}, {"faces", c.faces},     {"triangles", c.triangles},
          {"normals", c.normals},   {"planar_regions", c.regions}, {"mesh_hash", c.mesh_hash},
          {"size", c.size ? nlohmann::json::array({c.size->x, c.size->y, c.size->z}) : nlohmann::json()},
          {"size_in_metres", c.size_in_metres}};
}

// The library scales every model to metres; the user hears which unit it took
// the file's to be whenever that is not simply the metre the file states.
void print_unit_note(const tools::ModelUnits& units, std::optional<double> stated, const tools::Aabb& box,
                     double metres_across) {
  const std::string unit = unit_phrase(units.metres_per_unit);
  const std::string across = metres_text(metres_across);
  const char* choose = "; --units m|cm|mm|in|ft|NUMBER names another";
  switch (units.basis) {
    case tools::UnitBasis::given:
      if (units.metres_per_unit != 1.0) std::cout << "note: scaled from " << unit << " to metres (" << across << " across)\n";
      return;
    case tools::UnitBasis::file:
      if (units.metres_per_unit != 1.0)
        std::cout << "note: the file's unit is " << unit << "; kept in metres (" << across << " across)\n";
      return;
    case tools::UnitBasis::assumed:
      std::cout << "note: the file states no unit; taken as metres (" << across << " across)" << choose << "\n";
      return;
    case tools::UnitBasis::from_size: {
      const double as_stated = tools::largest_extent(box) * stated.value_or(1.0);
      std::cout << "note: in " << (stated ? "the file's unit, " + unit_phrase(*stated) + "," : std::string("metres"))
                << " the model is " << metres_text(as_stated) << " across, no building's size; taken as " << unit
                << ", it is " << across << " across" << choose << "\n";
      return;
    }
  }
}

}  // namespace

const CommandSpec& library_add_spec() {
  static const CommandSpec spec{
      "library add",
      "MODEL [--cut SPEC]... [--cuts FILE.json] [options]",
      "segment a model by cut planes into labelled library components",
      "Imports MODEL, cuts it by each plane in turn (every plane cuts every piece made so\n"
      "far), caps the holes, suggests a label for each piece (top, central, bottom, side),\n"
      "computes its normal metadata and planar regions, renders a thumbnail, and adds the\n"
      "model with its components to the library in one transaction. The library keeps\n"
      "models in metres, so parts of any two buildings fit together: cut planes are in\n"
      "the file's units, and the model is scaled to metres after reading them.\n"
      "SPEC: px,py,pz,nx,ny,nz (an infinite plane) or px,py,pz,nx,ny,nz,hw,hh,ux,uy,uz\n"
      "(a rectangle of half extents hw,hh with height along u). A cut file holds\n"
      "{\"cuts\": [{\"point\": [..], \"normal\": [..], \"extent\": [hw, hh], \"up\": [..]}]}.",
      {{"cut", "SPEC", "a cut plane", true},
       {"cuts", "FILE.json", "cut planes from a JSON file (before any --cut)"},
       {"name", "NAME", "the model's name (default: the file name)"},
       {"attribution", "TEXT", "author and licence, kept with the model"},
       {"units", "UNIT", "the file's unit: m, cm, mm, in, ft, ... or metres per unit (default: what the file "
                         "states, else metres, unless that gives no building's size)"},
       {"no-thumbnails", "", "skip rendering thumbnails (no Vulkan needed)"},
       kLibraryOption, kJsonOption},
      1,
      1};
  return spec;
}

int run_library_add(const ParsedArgs& args) {
  const std::filesystem::path path = args.positionals()[0];
  std::vector<tools::CutPlane> cuts;
  if (auto f = args.value("cuts")) cuts = read_cut_file(*f);
  for (const std::string& c : args.values("cut")) cuts.push_back(parse_cut_argument("cut", c));
  ModelFileForLibrary file = read_model_file_for_library(path);
  print_notes(file.notes);
  const tools::ImportedModel& imported = file.imported;
  IngestInput input{args.value("name").value_or(path.stem().string()), std::filesystem::absolute(path).string(),
                    args.value("attribution").value_or(""), imported.mesh, cuts};
  const tools::Aabb box = imported.mesh.bounding_box();
  if (const auto given = args.value("units")) {
    try {
      input.units = {tools::parse_metres_per_unit(*given), tools::UnitBasis::given};
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--units: ") + e.what());
    }
    // A unit that makes a building smaller than a millimetre or larger than a
    // continent is a typo (--units mm for m), and past that the coordinates
    // would underflow or overflow.
    const double metres = tools::largest_extent(box) * input.units.metres_per_unit;
    if (!(metres >= 1e-3 && metres <= 1e7))
      throw UsageError("--units " + *given + ": the model would be " + metres_text(metres) +
                       " across, which no building is (a millimetre to 10 000 km is accepted)");
  } else {
    input.units = tools::choose_model_units(box, imported.report.stated_metres_per_unit);
  }
  std::unique_ptr<engine::Context> context;
  std::unique_ptr<ThumbnailMaker> thumbnails;
  if (!args.flag("no-thumbnails")) {
    context = make_context({});
    thumbnails = std::make_unique<ThumbnailMaker>(*context);
    thumbnails->set_embedded_textures(imported.textures);
  }
  IngestReport report;
  NewSourceModel model = ingest(input, thumbnails ? ThumbnailRenderer(std::ref(*thumbnails)) : ThumbnailRenderer(), &report);
  model.textures = library_textures(imported);
  ComponentLibrary library = library_from(args);
  const std::int64_t model_id = library.add(model);
  const auto all = library.list();
  {
    // Now, while the user waits for the add anyway, so the first collage need not.
    std::vector<std::int64_t> added;
    for (const auto& c : all)
      if (c.model_id == model_id) added.push_back(c.id);
    precompute_collage_elements(library, added);
  }
  const double across = tools::largest_extent(box) * input.units.metres_per_unit;
  if (args.flag("json")) {
    nlohmann::json comps = nlohmann::json::array();
    for (const auto& c : all)
      if (c.model_id == model_id) comps.push_back(summary_json(c));
    std::cout << nlohmann::json{{"model_id", model_id}, {"components", comps}, {"loops_cut", report.loops_cut},
                                {"loops_skipped", report.loops_skipped}, {"open_chains", report.open_chains},
                                {"time_ms", {{"segment", report.segment_ms}, {"metadata", report.metadata_ms},
                                             {"thumbnails", report.thumbnail_ms}}},
                                {"units", {{"metres_per_unit", input.units.metres_per_unit},
                                           {"unit", tools::describe_unit(input.units.metres_per_unit)},
                                           {"basis", unit_basis_name(input.units.basis)},
                                           {"metres_across", across}}}}
                     .dump(2)
              << "\n";
  } else {
    std::cout << "added model " << model_id << " '" << model.name << "' with " << model.components.size()
              << " components to " << library.path().string() << "\n";
    for (const auto& c : all)
      if (c.model_id == model_id) std::cout << "  " << c.id << "  " << c.label << "  " << c.name << "\n";
    // Only what happened, each with what it means for the parts.
    print_unit_note(input.units, imported.report.stated_metres_per_unit, box, across);
    if (report.pieces_without_area)
      std::cout << "note: " << report.pieces_without_area
                << (report.pieces_without_area == 1 ? " piece has" : " pieces have")
                << " no area (faces lying in a cut plane, or degenerate ones) and "
                << (report.pieces_without_area == 1 ? "was" : "were") << " left out\n";
    if (report.loops_skipped)
      std::cout << "note: " << report.loops_skipped
                << (report.loops_skipped == 1 ? " cut loop crosses" : " cut loops cross")
                << " the border of a bounded cut's rectangle and stayed uncut (larger half extents hw,hh cut it)\n";
    if (report.open_chains)
      std::cout << "note: " << report.open_chains
                << (report.open_chains == 1 ? " cut line does not close" : " cut lines do not close")
                << " (the model is open or unwelded there), so no cap was made along "
                << (report.open_chains == 1 ? "it" : "them") << "; the parts are open there\n";
  }
  return context ? finish_with_validation(*context, 0) : 0;
}

const CommandSpec& library_list_spec() {
  static const CommandSpec spec{"library list", "[--label top|central|bottom|side] [options]",
                                "list the components of the library, by label",
                                "Lists the library's components, optionally only one label.",
                                {{"label", "LABEL", "only components with this label"}, kLibraryOption, kJsonOption},
                                0,
                                0};
  return spec;
}

int run_library_list(const ParsedArgs& args) {
  const auto label = args.value("label");
  if (label) {
    try {
      check_label(*label);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--label: ") + e.what());
    }
  }
  ComponentLibrary library = library_from(args);
  const auto all = library.list(label);
  if (args.flag("json")) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& c : all) out.push_back(summary_json(c));
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  for (const std::string& l : component_labels()) {
    if (label && *label != l) continue;
    std::cout << l << ":\n";
    for (const auto& c : all)
      if (c.label == l)
        std::cout << "  " << c.id << "  " << c.name << "  (" << c.faces << " faces, "
                  << (c.size ? size_text(c) + ", " : std::string()) << "from " << c.model_name << ")\n";
  }
  return 0;
}

const CommandSpec& library_show_spec() {
  static const CommandSpec spec{"library show", "ID [--thumbnail FILE.png] [options]", "show one component",
                                "Prints a component's counts, label, placement and metadata summary.",
                                {{"thumbnail", "FILE.png", "also write its thumbnail"}, kLibraryOption, kJsonOption},
                                1,
                                1};
  return spec;
}

int run_library_show(const ParsedArgs& args) {
  const std::int64_t id = parse_id(args.positionals()[0]);
  ComponentLibrary library = library_from(args);
  const ComponentSummary c = library.summary(id);
  nlohmann::json j = summary_json(c);
  j["placement"] = library.placement(id);
  // The images its materials name ("*N"), of those the library keeps for its model.
  const std::vector<tools::EmbeddedTexture> model_textures = library.textures(c.model_id);
  std::set<std::string> used;
  const tools::PolygonMesh mesh = library.mesh(id);
  for (const tools::Material& m : mesh.materials())
    if (const auto n = tools::embedded_texture_index(m.texture_path); n && *n < model_textures.size())
      used.insert(model_textures[*n].name.empty() ? m.texture_path : model_textures[*n].name);
  j["textures"] = used;
  if (auto t = args.value("thumbnail")) {
    const auto png = library.thumbnail(id);
    if (png.empty()) throw std::runtime_error("component " + std::to_string(id) + " has no thumbnail");
    tools::write_file_atomically(*t, std::span(reinterpret_cast<const char*>(png.data()), png.size()));
  }
  if (args.flag("json")) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << c.id << "  " << c.name << "\n  label " << c.label << " (suggested " << c.suggested_label << ")\n  from "
              << c.model_name << " (model " << c.model_id << ")\n  " << c.vertices << " vertices, " << c.faces
              << " faces, " << c.triangles << " triangles, " << c.normals << " distinct normals, " << c.regions
              << " planar regions\n";
    if (c.size) std::cout << "  size " << size_text(c) << "\n";
    const std::size_t cuts = j["placement"]["cuts"].size();
    std::cout << "  made by " << cuts << (cuts == 1 ? " cut" : " cuts") << "\n";
    // Libraries from before units were kept have no record of them.
    if (const auto& placement = j["placement"]; placement.contains("units")) {
      const double m = placement["units"].value("metres_per_unit", 1.0);
      const std::string basis = placement["units"].value("basis", "");
      std::cout << "  in metres; its model's unit was " << unit_phrase(m)
                << (basis == "file"      ? " (as the file states)"
                    : basis == "size"    ? " (taken from the model's size)"
                    : basis == "assumed" ? " (the file states none)"
                                         : "")
                << "\n";
    }
    if (!used.empty()) {
      std::cout << "  textures";
      for (const std::string& t : used) std::cout << " " << t;
      std::cout << "\n";
    }
  }
  return 0;
}

const CommandSpec& library_remove_spec() {
  static const CommandSpec spec{"library remove", "ID [--model] [options]", "remove a component (or a whole model)",
                                "Removes component ID; with --model, ID is a model id and the model goes with all "
                                "its components.",
                                {{"model", "", "ID names a source model"}, kLibraryOption},
                                1,
                                1};
  return spec;
}

int run_library_remove(const ParsedArgs& args) {
  const std::int64_t id = parse_id(args.positionals()[0]);
  ComponentLibrary library = library_from(args);
  if (args.flag("model"))
    library.remove_model(id);
  else
    library.remove_component(id);
  std::cout << "removed " << (args.flag("model") ? "model " : "component ") << id << "\n";
  return 0;
}

const CommandSpec& library_export_spec() {
  static const CommandSpec spec{"library export", "ID --out FILE [options]", "write a component's mesh to a file",
                                "Writes component ID as OBJ, PLY, STL, glTF or GLB (by the extension of FILE), its\n"
                                "texture images beside it in NAME-textures/ (NAME: FILE without its extension).",
                                {{"out", "FILE", "the file to write"}, kLibraryOption},
                                1,
                                1};
  return spec;
}

int run_library_export(const ParsedArgs& args) {
  const auto out = args.value("out");
  if (!out) throw UsageError("--out FILE is required");
  ComponentLibrary library = library_from(args);
  const std::int64_t id = parse_id(args.positionals()[0]);
  const ComponentSummary c = library.summary(id);
  // As a one-part composition, so the component's textures go with it as a
  // composition's do (NAME-textures/ beside the file).
  Composition doc;
  Instance part;
  part.id = 1;
  part.component = doc.add_asset(make_component_asset(c.name, c.label, id, library.mesh(id), library.textures(c.model_id)));
  part.name = c.name;
  doc.replace_state({{part}, std::nullopt, 2});
  export_composition(doc, *out);
  std::cout << "exported component " << id << " (" << c.name << ") to " << *out << "\n";
  return 0;
}

const CommandSpec& library_relabel_spec() {
  static const CommandSpec spec{"library relabel", "ID LABEL [options]", "change a component's label",
                                "Sets the label of component ID to top, central, bottom or side.",
                                {kLibraryOption},
                                2,
                                2};
  return spec;
}

int run_library_relabel(const ParsedArgs& args) {
  const std::int64_t id = parse_id(args.positionals()[0]);
  ComponentLibrary library = library_from(args);
  library.set_label(id, args.positionals()[1]);
  std::cout << "component " << id << " is now labelled " << args.positionals()[1] << "\n";
  return 0;
}

const CommandSpec& library_build_builtin_spec() {
  static const CommandSpec spec{"library build-builtin", "--out PATH [--no-thumbnails]",
                                "build the built-in library from the project's own buildings",
                                "Generates every built-in building, segments it by its cut planes and writes the\n"
                                "library the build installs next to the executable.",
                                {{"out", "PATH", "the library file to write"},
                                 {"no-thumbnails", "", "skip rendering thumbnails"}},
                                0,
                                0};
  return spec;
}

int run_library_build_builtin(const ParsedArgs& args) {
  const auto out = args.value("out");
  if (!out) throw UsageError("--out PATH is required");
  std::unique_ptr<engine::Context> context;
  std::unique_ptr<ThumbnailMaker> thumbnails;
  if (!args.flag("no-thumbnails")) {
    context = make_context({});
    thumbnails = std::make_unique<ThumbnailMaker>(*context);
  }
  const std::size_t n =
      build_builtin_library(*out, thumbnails ? ThumbnailRenderer(std::ref(*thumbnails)) : ThumbnailRenderer());
  std::cout << "built-in library: " << n << " components in " << *out << "\n";
  return context ? finish_with_validation(*context, 0) : 0;
}

}  // namespace app
