#include "component_source.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>

#include "cli_args.hpp"
#include "composition.hpp"
#include "tools/isolated_import.hpp"
#include "tools/mesh_io.hpp"

namespace app {

SourcedComponent load_component(const std::string& reference, const std::optional<std::string>& library_path,
                                FileUnits file_units) {
  SourcedComponent c;
  if (reference.rfind("lib:", 0) == 0) {
    const std::int64_t id = parse_int("'" + reference + "'", reference.substr(4), 1, std::numeric_limits<int>::max());
    ComponentLibrary library = open_library(library_path ? std::optional<std::filesystem::path>(*library_path)
                                                         : std::nullopt);
    const ComponentSummary s = library.summary(id);
    c.name = s.name;
    c.label = s.label;
    c.library_id = id;
    c.mesh = library.mesh(id);
    c.textures = library.textures(s.model_id);
    return c;
  }
  c.name = std::filesystem::path(reference).stem().string();
  tools::ImportedModel model = import_model_file(reference);
  print_refused_files(reference, model.report.refused_files);
  c.mesh = std::move(model.mesh);
  c.textures = std::move(model.textures);
  if (file_units == FileUnits::metres) {
    c.units = tools::choose_model_units(c.mesh.bounding_box(), model.report.stated_metres_per_unit);
    if (c.units->metres_per_unit != 1.0)
      for (tools::Vec3& p : c.mesh.positions()) p *= c.units->metres_per_unit;
  }
  return c;
}

tools::IsolationLimits import_limits_from_environment() {
  tools::IsolationLimits limits;
  if (const char* seconds = std::getenv("ARCHCOLLAGE_IMPORT_SECONDS"); seconds && *seconds)
    limits.time = std::chrono::seconds(parse_int("ARCHCOLLAGE_IMPORT_SECONDS", seconds, 1, 24 * 3600));
  if (const char* mib = std::getenv("ARCHCOLLAGE_IMPORT_MEMORY_MB"); mib && *mib)
    limits.memory_bytes = std::uint64_t(parse_int("ARCHCOLLAGE_IMPORT_MEMORY_MB", mib, 64, 1 << 30)) << 20;
  return limits;
}

tools::ImportedModel import_model_file(const std::filesystem::path& path) {
  if (is_composition_file(path))
    throw UsageError(path.string() + " is a composition, and this takes a model file; write one with: archcollage "
                                     "compose --from " + path.string() + " --out " + path.stem().string() + ".glb");
  // In a worker process: a reader that crashes or hangs on a damaged file
  // becomes an error naming it (tools/isolated_import.hpp).
  return tools::import_mesh_isolated(path, {}, import_limits_from_environment());
}

tools::Transform transform_from_json(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw UsageError(where + ": expected a JSON object with translation, rotation, scale");
  auto numbers = [&](const nlohmann::json& v, std::size_t n, const char* key) {
    if (!v.is_array() || v.size() != n) throw UsageError(where + ": \"" + key + "\" needs " + std::to_string(n) + " numbers");
    std::vector<double> out;
    for (const auto& x : v) {
      if (!x.is_number() || !std::isfinite(x.get<double>())) throw UsageError(where + ": \"" + key + "\" must be finite numbers");
      out.push_back(x.get<double>());
    }
    return out;
  };
  tools::Transform t;
  if (j.contains("translation")) {
    const auto v = numbers(j["translation"], 3, "translation");
    t.translation = {v[0], v[1], v[2]};
  }
  if (j.contains("rotation")) {
    const auto q = numbers(j["rotation"], 4, "rotation");
    const double len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(len > 0)) throw UsageError(where + ": \"rotation\" quaternion is zero");
    t.rotation = tools::Quat(q[0] / len, q[1] / len, q[2] / len, q[3] / len);
  }
  if (j.contains("scale")) {
    if (j["scale"].is_number()) {
      t.scale = tools::Vec3(j["scale"].get<double>());
    } else {
      const auto s = numbers(j["scale"], 3, "scale");
      t.scale = {s[0], s[1], s[2]};
    }
    if (!(t.scale.x > 0 && t.scale.y > 0 && t.scale.z > 0) || !std::isfinite(t.scale.x + t.scale.y + t.scale.z))
      throw UsageError(where + ": \"scale\" must be positive");
  }
  return t;
}

nlohmann::json transform_to_json(const tools::Transform& t) {
  return {{"translation", {t.translation.x, t.translation.y, t.translation.z}},
          {"rotation", {t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z}},
          {"scale", {t.scale.x, t.scale.y, t.scale.z}}};
}

}  // namespace app
