// Each instance's meshes as the composer uses them: its local mesh (the
// component with its deformations), its snap component (BVH and planar
// regions) and its GPU batches, rebuilt only when the component, the
// deformations or the colour it is drawn in change. Also the GPU textures
// they are drawn with: the components' own (by file or embedded image) and
// texture mode's paints.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "composition.hpp"
#include "engine/engine.hpp"
#include "paints.hpp"
#include "tools/attachable_face.hpp"
#include "tools/ray_cast.hpp"

namespace app {

class InstanceGeometry {
 public:
  struct Meshes {
    std::string component;    // what the mesh was built from: the component
    std::uint64_t deformations_version = 0;  //   and its deformations (Deformations::version)
    std::string colour_key;   // paint name or "" for the source colours
    bool gpu_stale = true;    // the local mesh changed since the GPU meshes were made
    std::unique_ptr<tools::PolygonMesh> local;  // stable address: the snap component points at it
    tools::SnapComponent snap;
    std::vector<std::unique_ptr<engine::GpuMesh>> gpu;
    std::vector<const engine::Texture*> gpu_texture;  // per GPU mesh: its material's texture, or null
    std::string error;  // a deformation that no longer applies
  };
  using Retire = std::function<void(std::unique_ptr<engine::GpuMesh>)>;
  using Report = std::function<void(const std::string& message, bool error)>;

  InstanceGeometry(engine::Context& gpu, const Composition& doc, Retire retire, Report report)
      : gpu_(gpu), doc_(doc), retire_(std::move(retire)), report_(std::move(report)) {}

  /// The instance's meshes, drawn in `paint` (null: its source colours), rebuilt where stale.
  /// \throw CompositionError when the document has no instance `id`.
  Meshes& get(InstanceId id, const Paint* paint);
  /// The meshes if they were built (no rebuild), else null.
  [[nodiscard]] const Meshes* built(InstanceId id) const;
  /// The instance's box in world space at its document pose.
  [[nodiscard]] tools::Aabb world_box(InstanceId id, const Paint* paint);
  /// Forgets the instances the document no longer has (their GPU meshes retired).
  void drop_stale();
  /// Forgets every instance (a new document).
  void clear();
  /// The nearest instance under a world-space ray, with where it was hit (in its own frame).
  [[nodiscard]] std::optional<std::pair<InstanceId, tools::RayHit>> pick(const tools::Vec3& origin,
                                                                       const tools::Vec3& direction,
                                                                       const std::function<const Paint*(const Instance&)>& paint_of);
  /// Texture mode's paint, uploaded (with mipmaps: it tiles many times) on first use.
  const engine::Texture& paint_texture(const Paint& paint);

 private:
  void retire(Meshes& g);
  void rebuild_local(Meshes& g, const Instance& inst);
  void upload(Meshes& g, const Instance& inst, const Paint* paint);
  const engine::Texture* source_texture(const ComponentAsset& asset, const std::string& path);

  engine::Context& gpu_;
  const Composition& doc_;
  Retire retire_;
  Report report_;
  std::map<InstanceId, std::unique_ptr<Meshes>> meshes_;
  // The components' own texture files by path, loaded on first use and kept
  // (never changed, so never retired); null where a file cannot be read.
  std::map<std::string, std::unique_ptr<engine::Texture>> source_textures_;
  std::map<std::string, std::unique_ptr<engine::Texture>> paint_textures_;
};

}  // namespace app
