// The composition document: component instances placed in the world, their
// master/slave forest, and the component meshes they use.
//
// Components are immutable assets keyed by the content hash of their mesh, so
// a composition file can carry them and reopen without the library it came
// from. Instances are small value records; every edit goes through the undo
// stack (undo_stack.hpp), which is why the document exposes no mutators that
// bypass it other than the ones the commands use.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "deformations.hpp"
#include "tools/mesh_io.hpp"
#include "tools/polygon_mesh.hpp"
#include "tools/transform.hpp"

namespace app {

using InstanceId = std::uint64_t;

/// A component as the document knows it: its mesh and where it came from.
struct ComponentAsset {
  std::string hash;  ///< the key: content hash of the mesh blob (and of the images, where it carries any)
  std::string name;
  std::string label;
  std::optional<std::int64_t> library_id;  ///< id in the library it was taken from, if any
  std::shared_ptr<const tools::PolygonMesh> mesh;
  /// The images its materials name "*N" (N the index), as encoded image
  /// files (PNG, JPEG, ...): carried with the document, so that it draws and
  /// exports as it looked without the library or the files it came from.
  std::vector<tools::EmbeddedTexture> textures;
};

/// An asset for `mesh` with those of its source model's textures
/// (`model_textures`, which its materials name "*N") that its materials use,
/// and the image files they name (where readable), renumbered in the order
/// first named; raw texels are stored as PNG.
/// \throw CompositionError when a material names a texture the list lacks.
[[nodiscard]] ComponentAsset make_component_asset(std::string name, std::string label,
                                                  std::optional<std::int64_t> library_id, tools::PolygonMesh mesh,
                                                  const std::vector<tools::EmbeddedTexture>& model_textures);

/// One placed copy of a component.
struct Instance {
  InstanceId id = 0;
  std::string component;  ///< ComponentAsset::hash
  std::string name;
  tools::Transform transform;
  std::optional<InstanceId> master;  ///< the instance this one is a slave of
  std::string texture;               ///< texture-mode assignment; empty for the source colours
  Deformations deformations;  ///< parametric face deformations, applied in order

  bool operator==(const Instance&) const = default;
};

/// The part of the document that edits change. Small, so the undo stack can keep copies.
struct CompositionState {
  std::vector<Instance> instances;  ///< in load order
  std::optional<InstanceId> active_master;
  InstanceId next_id = 1;

  bool operator==(const CompositionState&) const = default;
};

struct CompositionError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Composition {
 public:
  [[nodiscard]] const CompositionState& state() const { return state_; }
  [[nodiscard]] const std::vector<Instance>& instances() const { return state_.instances; }
  [[nodiscard]] const Instance* find(InstanceId id) const;
  /// \throw CompositionError naming the id.
  [[nodiscard]] const Instance& instance(InstanceId id) const;
  [[nodiscard]] std::vector<InstanceId> slaves_of(InstanceId master) const;

  /// Registers a component mesh (idempotent by hash); returns its hash.
  std::string add_asset(ComponentAsset asset);
  [[nodiscard]] const ComponentAsset& asset(const std::string& hash) const;
  [[nodiscard]] const std::map<std::string, ComponentAsset>& assets() const { return assets_; }
  [[nodiscard]] const tools::PolygonMesh& mesh_of(InstanceId id) const { return *asset(instance(id).component).mesh; }

  /// Vertex centroid of the instance in world space (the end of its centroid line).
  [[nodiscard]] tools::Vec3 world_centroid(InstanceId id) const;
  /// The master–slave pairs, each once: (master, slave).
  [[nodiscard]] std::vector<std::pair<InstanceId, InstanceId>> master_slave_pairs() const;

  // Used by the commands and by loading; checks the forest stays a forest.
  void replace_state(CompositionState state);

 private:
  CompositionState state_;
  std::map<std::string, ComponentAsset> assets_;
};

/// Every instance below `id` in the master/slave forest (its slaves, their
/// slaves, ...), parents before children; not `id` itself.
[[nodiscard]] std::vector<InstanceId> descendants_of(const CompositionState& state, InstanceId id);

/// Where a slave goes when its master moves from `master_from` to `master_to`:
/// carried along as if fixed to the master, so snapped stacks stay snapped.
/// With uniform scales the slave follows exactly (scaled with the master too);
/// where a non-uniform scale changes, the slave follows the master's motion
/// of its origin and its turn, keeping its own scale.
[[nodiscard]] tools::Transform carried_pose(const tools::Transform& master_from, const tools::Transform& master_to,
                                            const tools::Transform& slave);

/// Applies a transform to every vertex of a copy of the mesh.
[[nodiscard]] tools::PolygonMesh transformed(const tools::PolygonMesh& mesh, const tools::Transform& t);

/// Checks the master links form a forest over existing instances.
/// \throw CompositionError describing the first problem.
void check_forest(const CompositionState& state);

// --- files -----------------------------------------------------------------

inline constexpr int kCompositionFormatVersion = 1;

/// True for composition files (by extension: .archcollage).
[[nodiscard]] inline bool is_composition_file(const std::filesystem::path& path) {
  return path.extension() == ".archcollage";
}

/// The document as JSON (format "archcollage-composition", documented in README).
[[nodiscard]] nlohmann::json composition_to_json(const Composition& doc);
/// \throw CompositionError with what is wrong (missing key, bad value, unknown version, damaged mesh).
[[nodiscard]] Composition composition_from_json(const nlohmann::json& j);

/// Saves atomically (temporary file, then rename). \throw tools::FileError / CompositionError naming the file.
void save_composition(const Composition& doc, const std::filesystem::path& path);
[[nodiscard]] Composition load_composition(const std::filesystem::path& path);

}  // namespace app
