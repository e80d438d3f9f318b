// Where a command's component comes from: a model file, or a library
// component written "lib:ID". Shared by snap, compose and deform.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "component_library.hpp"
#include "tools/isolated_import.hpp"
#include "tools/mesh_io.hpp"
#include "tools/model_units.hpp"
#include "tools/polygon_mesh.hpp"
#include "tools/transform.hpp"

namespace app {

struct SourcedComponent {
  std::string name;
  std::string label = "central";
  std::optional<std::int64_t> library_id;
  tools::PolygonMesh mesh;
  std::vector<tools::EmbeddedTexture> textures;  ///< its source model's, which materials name "*N"
  /// For a model file read with FileUnits::metres: the unit it was taken in
  /// and scaled from (library components are in metres already).
  std::optional<tools::ModelUnits> units;
};

/// What becomes of a model file's coordinates.
enum class FileUnits {
  as_stored,  ///< as the file has them (snap: a file-to-file tool)
  metres,     ///< scaled to metres as `library add` would (a part joining library parts)
};

/// The import worker's limits: tools::IsolationLimits' defaults, or the
/// environment's ARCHCOLLAGE_IMPORT_SECONDS (wall-clock seconds) and
/// ARCHCOLLAGE_IMPORT_MEMORY_MB (MiB of address space) where set: for slow
/// machines, and for scripted runs over many files (scripts/mutation-run.py).
/// \throw UsageError naming the variable when it is not a whole number in range.
[[nodiscard]] tools::IsolationLimits import_limits_from_environment();

/// Imports a model file for the commands that take one (cut, deform, library
/// add, a file part in compose), in the import worker (import_limits_from_environment).
/// \throw UsageError for a composition, saying how to make a model of it;
///        tools::MeshIoError as tools::import_mesh.
[[nodiscard]] tools::ImportedModel import_model_file(const std::filesystem::path& path);

/// "lib:ID" reads from the library at `library_path` (default: per-user); anything else is a model file.
[[nodiscard]] SourcedComponent load_component(const std::string& reference,
                                              const std::optional<std::string>& library_path,
                                              FileUnits file_units = FileUnits::as_stored);

/// A transform as JSON: {"translation": [x,y,z], "rotation": [w,x,y,z], "scale": s or [sx,sy,sz]},
/// every key optional. \throw UsageError naming what is wrong.
[[nodiscard]] tools::Transform transform_from_json(const nlohmann::json& j, const std::string& where);
[[nodiscard]] nlohmann::json transform_to_json(const tools::Transform& t);

}  // namespace app
