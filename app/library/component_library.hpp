// The component library: source models and the labelled components cut from
// them, in one SQLite file. Every write is one transaction, so a failure or a
// kill in the middle leaves the library as it was.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sqlite_db.hpp"
#include "tools/collage.hpp"
#include "tools/mesh_io.hpp"
#include "tools/polygon_mesh.hpp"

namespace app {

/// The four component kinds of the paper's palettes.
inline const std::vector<std::string>& component_labels() {
  static const std::vector<std::string> labels = {"top", "central", "bottom", "side"};
  return labels;
}
/// \throw std::invalid_argument listing the valid labels.
void check_label(const std::string& label);

struct NewComponent {
  std::string name;
  std::string label;            ///< the user's choice (initially the suggestion)
  std::string suggested_label;  ///< what the segmentation suggested
  tools::PolygonMesh mesh;
  nlohmann::json placement = nlohmann::json::object();  ///< where it sat in its source: cut planes, bbox
  nlohmann::json metadata = nlohmann::json::object();   ///< normal table and planar regions
  std::vector<std::uint8_t> thumbnail_png;
};

struct NewTexture {
  std::string name;
  std::vector<std::uint8_t> data;  ///< the encoded image file (PNG, JPEG, ...)
};

struct NewSourceModel {
  std::string name;
  std::string source;       ///< the file it came from, or "builtin:NAME"
  std::string attribution;  ///< author and licence, kept with the model
  tools::PolygonMesh mesh;  ///< the whole model, drawn for reference while browsing
  std::vector<NewComponent> components;
  std::vector<NewTexture> textures;
};

struct ComponentSummary {
  std::int64_t id = 0;
  std::int64_t model_id = 0;
  std::string model_name;
  std::string name;
  std::string label;
  std::string suggested_label;
  std::int64_t vertices = 0, faces = 0, triangles = 0, normals = 0, regions = 0;
  std::string mesh_hash;
  bool has_thumbnail = false;
  /// The extent of its bounding box, from its placement (absent only if a
  /// library's placement lacks the box); in metres when size_in_metres, else
  /// in its file's units (libraries from before models were kept in metres).
  std::optional<tools::Vec3> size;
  bool size_in_metres = false;
};

/// "6.1 x 1.5 x 8.2 m" (each to a tenth from 1 to 100, two figures below);
/// "... file units" when not in metres.
[[nodiscard]] std::string size_text(const tools::Vec3& size, bool metres = true);
/// The component's size as size_text, or "" when its placement has none.
[[nodiscard]] std::string size_text(const ComponentSummary& c);

struct ModelSummary {
  std::int64_t id = 0;
  std::string name, source, attribution;
  std::int64_t components = 0;
};

class ComponentLibrary {
 public:
  /// Opens the library at `path`, creating it (and its folder) when absent.
  /// \throw DatabaseError naming the file when it is unreadable, not a database, or from a newer version.
  explicit ComponentLibrary(const std::filesystem::path& path);

  /// Adds a source model with its components and textures in one transaction. Returns the model id.
  std::int64_t add(const NewSourceModel& model);

  [[nodiscard]] std::vector<ComponentSummary> list(const std::optional<std::string>& label = std::nullopt);
  [[nodiscard]] std::vector<ModelSummary> models();
  /// \throw std::out_of_range naming the id when there is no such component.
  [[nodiscard]] ComponentSummary summary(std::int64_t id);
  /// Whether both components were cut from one source model (false when either is gone).
  [[nodiscard]] bool same_source_model(std::int64_t a, std::int64_t b);
  [[nodiscard]] tools::PolygonMesh mesh(std::int64_t id);
  [[nodiscard]] nlohmann::json placement(std::int64_t id);
  [[nodiscard]] nlohmann::json metadata(std::int64_t id);
  [[nodiscard]] std::vector<std::uint8_t> thumbnail(std::int64_t id);
  [[nodiscard]] tools::PolygonMesh source_mesh(std::int64_t model_id);
  /// The model's textures in the order its materials number them ("*N"),
  /// as encoded image files (format_hint from the stored name's extension).
  [[nodiscard]] std::vector<tools::EmbeddedTexture> textures(std::int64_t model_id);

  /// The collage pre-processing stored for the mesh with this hash, when
  /// there is a row for it computed with `options` by this encoding version
  /// and a component still has that mesh; nothing otherwise. A row whose
  /// bytes do not decode is treated as absent, its problem put in `damage`.
  [[nodiscard]] std::optional<tools::CollageElement> cached_collage_element(const std::string& mesh_hash,
                                                                            const tools::PreprocessOptions& options,
                                                                            std::string* damage = nullptr);
  /// Stores (replacing) the pre-processing of the mesh with this hash; rows
  /// no component's mesh has any more are dropped in the same transaction.
  void store_collage_element(const std::string& mesh_hash, const tools::CollageElement& element);

  void set_label(std::int64_t id, const std::string& label);
  void remove_component(std::int64_t id);
  void remove_model(std::int64_t model_id);

  [[nodiscard]] Database& database() { return db_; }
  [[nodiscard]] const std::filesystem::path& path() const { return db_.path(); }

 private:
  Database db_;
};

/// PreprocessOptions as the cache stores them (canonical JSON text: equal
/// options give equal text).
[[nodiscard]] std::string collage_options_text(const tools::PreprocessOptions& options);

/// Where the per-user library lives: $ARCHCOLLAGE_LIBRARY, else
/// $XDG_DATA_HOME/archcollage/library.sqlite, else ~/.local/share/archcollage/library.sqlite.
[[nodiscard]] std::filesystem::path default_library_path();

/// The library built into this installation at build time (next to the
/// executable), or an empty path when there is none.
[[nodiscard]] std::filesystem::path builtin_library_path();

/// Opens `path`; when it is the per-user default and does not exist yet, it
/// starts as a copy of the built-in library so that first launch has palettes.
[[nodiscard]] ComponentLibrary open_library(const std::optional<std::filesystem::path>& path);

}  // namespace app
