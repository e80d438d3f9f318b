// Where tools meets engine: polygon meshes become GPU meshes, and the
// Vulkan context is set up the way every command wants it.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "engine/engine.hpp"
#include "tools/mesh_io.hpp"
#include "tools/polygon_mesh.hpp"

namespace app {

/// The faces of one material, triangulated and flat-shaded, ready to upload.
struct MaterialBatch {
  tools::PolygonMesh::Index material = 0;
  engine::MeshData data;
};

/// One batch per material that has faces (so each can have its own texture).
/// Flat-shaded (one normal per polygon, as architecture wants), coloured by
/// material, polygon outlines (not triangulation diagonals) as wireframe edges.
[[nodiscard]] std::vector<MaterialBatch> to_material_batches(
    const tools::PolygonMesh& mesh, const std::optional<glm::vec4>& colour_override = std::nullopt);

/// All batches in one mesh (for thumbnails and anything untextured).
/// Triangulated, flat-shaded (one normal per polygon, as architecture wants),
/// coloured by material, with polygon outlines (not triangulation diagonals)
/// as the wireframe edges. `colour_override` replaces the material colours.
[[nodiscard]] engine::MeshData to_mesh_data(const tools::PolygonMesh& mesh,
                                            const std::optional<glm::vec4>& colour_override = std::nullopt);

struct ContextOptions {
  bool presentation = false;
  std::string device_name;  ///< --device; empty: $ARCHCOLLAGE_DEVICE, else automatic
};

/// Creates the Vulkan context. Validation is on in debug builds and when
/// $ARCHCOLLAGE_VALIDATION=1 (every test sets it); messages go to stderr.
[[nodiscard]] std::unique_ptr<engine::Context> make_context(const ContextOptions& options);

/// When validation was on and reported anything, prints a summary and returns
/// the exit code 3; else returns `code`. Call as the last thing a command does.
int finish_with_validation(const engine::Context& context, int code);

[[nodiscard]] engine::ViewPreset parse_view(const std::string& option, const std::string& text);

}  // namespace app
