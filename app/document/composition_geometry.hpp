// Geometry of a composition's instances: their meshes with deformations
// applied, and snapping one instance onto its master.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "composition.hpp"
#include "content/paint_textures.hpp"
#include "tools/bezier_patch.hpp"
#include "tools/snap_faces.hpp"

namespace app {

/// The instance's component mesh with its deformations applied in order (each
/// names faces of the mesh the previous ones produced), in the component's frame.
/// \throw tools::DeformationError / CompositionError when a deformation no longer fits the mesh.
[[nodiscard]] tools::PolygonMesh instance_local_mesh(const Composition& doc, InstanceId id);

/// The same in world space (transform applied).
[[nodiscard]] tools::PolygonMesh instance_world_mesh(const Composition& doc, InstanceId id);

/// The instance in world space as painted with `paint` (see painted_mesh: the
/// coordinates are projected in the component's frame, then it is placed).
[[nodiscard]] tools::PolygonMesh instance_painted_world_mesh(const Composition& doc, InstanceId id,
                                                             const content::PaintTexture& paint,
                                                             const std::string& texture_path = {});

/// For each instance whose texture-mode paint this version does not have (a
/// file from a newer version, or edited by hand): a line saying so. Such
/// parts are drawn and exported in their source colours.
[[nodiscard]] std::vector<std::string> unknown_paint_notes(const Composition& doc);

/// Writes the composition as one model file (any of tools::export_extensions()).
/// Every part keeps its look: painted parts their paint (texture coordinates
/// as the composer shows them, the paint's image as PAINT.png), the others
/// their source model's textures (the images the composition carries, or
/// the files their materials name). The images go in a folder beside the
/// model, "NAME-textures/", which the file refers to by relative path, so the
/// export can be moved or sent as it is (not for STL and PLY, which keep no
/// materials). A texture file that cannot be read is left out: its parts keep
/// their material's colour.
/// \throw tools::MeshIoError (the model) / tools::FileError (an image) naming the file and the problem.
void export_composition(const Composition& doc, const std::filesystem::path& path);

/// The instance's transform turned by `degrees` about `axis` through its
/// world centroid (it turns where it stands).
/// \throw CompositionError for a zero or non-finite axis or angle.
[[nodiscard]] tools::Transform turned_in_place(const Composition& doc, InstanceId id, const tools::Vec3& axis,
                                               double degrees);
/// The instance's transform scaled by `factor` about the centre of its
/// bottom (it stays standing where it is).
/// \throw CompositionError unless factor is positive and finite.
[[nodiscard]] tools::Transform scaled_in_place(const Composition& doc, InstanceId id, double factor);

/// Snaps `slave` onto `master` along their centroid line (paper 3.3.2).
/// The result's slave_transform is the slave's new placement.
[[nodiscard]] tools::SnapResult snap_instances(const Composition& doc, InstanceId master, InstanceId slave,
                                               const tools::SnapOptions& options = {});

}  // namespace app
