// Reading and writing polygon meshes through Assimp.
//
// The importer keeps faces as the file stores them (no triangulation: quads
// and flat n-gons matter to snapping and plane detection), flattens the node
// tree into one PolygonMesh in the file's world frame, and welds vertices so
// that edge adjacency means something (Assimp splits vertices at UV seams,
// STL is a triangle soup). Everything it had to change or drop is counted in
// ImportReport, never dropped silently.
//
// Assimp stays an implementation detail: no Assimp type appears here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tools/polygon_mesh.hpp"

namespace tools {

/// Any failure to read or write a mesh file. what() is "FILE: problem", so a
/// user sees which file failed and why; path() and problem() give the parts.
class MeshIoError : public std::runtime_error {
 public:
  MeshIoError(std::filesystem::path path, const std::string& problem);
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] const std::string& problem() const { return problem_; }

 private:
  std::filesystem::path path_;
  std::string problem_;
};

/// What one model may hold. Each limit is far above what a building model
/// needs (the shared models have at most 60,694 faces, 37 mesh instances and
/// 6 levels of nodes, under a hundredth of each) and low enough that a file past it cannot take the
/// program's time or memory: importing stops with a MeshIoError naming the
/// file and the limit before the geometry is built. Textures past the pixel
/// budget are refused (listed in ImportReport::refused_files, drawn in their
/// material's colour) and the model still loads.
struct ImportLimits {
  /// Levels of nodes below the root. Deeper graphs are generated, never
  /// modelled, and every recursive walk of them risks the stack.
  std::size_t max_node_depth = 1024;
  /// Mesh instances: node-to-mesh references over the whole graph.
  std::size_t max_instances = 100'000;
  /// Polygon faces after instancing (each instance's faces count).
  std::size_t max_faces = 20'000'000;
  /// Pixels of all textures together (embedded and files): 512 Mpx, 2 GiB as
  /// RGBA. One texture is limited by ImageLimits (64 Mpx).
  std::uint64_t max_texture_pixels = 512ull << 20;
};

struct ImportOptions {
  /// Vertices closer than weld_tolerance * (bounding-box diagonal) become one.
  /// 0 (the default) welds only bit-identical positions (after the node
  /// transform), which never moves a vertex and never merges features that
  /// the file keeps apart; that is what UV-seam splits and STL soups need.
  /// A positive value also closes cracks between nearly coincident vertices
  /// (each vertex joins the first earlier vertex within the tolerance).
  /// Exporters that bake large coordinates into float leave such cracks:
  /// rauma_town_hall.glb has 1,770 boundary edges welded exactly and 694 at
  /// 1e-6, the Kenney GLBs lose 10-20 each; 1e-6 is a good value for them.
  double weld_tolerance = 0.0;
  ImportLimits limits;
};

/// The largest model file (or companion: .mtl, .bin) the importer reads: 2 GiB.
inline constexpr std::uint64_t kMaxModelFileBytes = 2ull << 30;

/// A texture stored inside the model file (GLB, FBX). Materials refer to it
/// as "*N" with N its index in ImportedModel::textures.
struct EmbeddedTexture {
  std::string name;  ///< the file name the model gave it, may be empty
  /// Compressed textures (width == 0 on import, height == 0): the image
  /// file bytes (PNG, JPEG, ...), format_hint its extension ("png", "jpg")
  /// when known. Raw textures: width*height texels of 4 bytes, BGRA order
  /// (Assimp's aiTexel), format_hint e.g. "argb8888".
  std::vector<std::uint8_t> bytes;
  std::string format_hint;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  /// The file it was read from, when a material named a texture file (the
  /// importer reads those into embedded textures); empty for images inside
  /// the model file or a document.
  std::string source_path;
  [[nodiscard]] bool compressed() const { return height == 0; }
};

/// A material's texture path naming embedded texture N: "*N".
[[nodiscard]] std::string embedded_texture_path(std::size_t n);
/// N for a texture path "*N"; nullopt for a file path (or a malformed "*").
[[nodiscard]] std::optional<std::size_t> embedded_texture_index(const std::string& texture_path);

/// What the importer found and what it changed.
struct ImportReport {
  /// Faces of all primitive kinds summed over the file's meshes, each mesh
  /// counted once: the "Faces" that `assimp info -r` prints.
  std::size_t stored_faces = 0;
  /// Polygon faces (3 or more corners) after node instancing, before any was
  /// dropped. Equals stored_faces minus points/lines when every mesh is used
  /// by exactly one node (COLLADA instancing makes it larger).
  std::size_t instanced_faces = 0;
  std::size_t dropped_points = 0;  ///< point primitives, not faces
  std::size_t dropped_lines = 0;   ///< line primitives, not faces
  /// Faces left with fewer than 3 distinct vertices after welding.
  std::size_t dropped_degenerate_faces = 0;
  std::size_t vertices_before_weld = 0;  ///< after instancing
  std::size_t meshes = 0;                ///< meshes in the file
  std::size_t unused_meshes = 0;         ///< meshes no node refers to (imported untransformed)
  std::size_t mirrored_instances = 0;    ///< mesh instances whose transform flips orientation
  /// The file's own unit, in metres, where the format has one: glTF is
  /// metres by definition, FBX states its "UnitScaleFactor" (centimetres per
  /// unit), Assimp has already applied a COLLADA file's <unit>. Empty for
  /// formats without units (OBJ, STL, PLY, 3DS, ...). Not applied here: see
  /// tools/model_units.hpp.
  std::optional<double> stated_metres_per_unit;
  /// Texture files the materials name that do not exist on disk (the
  /// material is drawn in its colour).
  std::vector<std::string> missing_textures;
  /// Files the model names that were not read, each with the reason: outside
  /// the model's folder, not a regular file, over the size limit, or (for
  /// textures, also embedded ones) no image or too many pixels
  /// (tools::ImageLimits). Materials that used them are drawn in their colour.
  std::vector<std::string> refused_files;
  /// Assimp's warnings and non-fatal errors, as it printed them ("warn: ..." / "error: ...").
  std::vector<std::string> warnings;
};

struct ImportedModel {
  PolygonMesh mesh;
  std::vector<EmbeddedTexture> textures;
  ImportReport report;
};

/// Reads any format Assimp reads (OBJ, glTF/GLB, PLY, STL, DAE, 3DS, FBX, ...).
///
/// - Faces stay n-gons; points and lines are dropped and counted.
/// - Each mesh is placed by the accumulated transform of every node that
///   refers to it; a transform with negative determinant reverses the face
///   winding so normals keep pointing outwards.
/// - Units are what Assimp gives (node transforms included), with no
///   scaling of our own. The unit a file states is reported as
///   ImportReport::stated_metres_per_unit and left unapplied, so an FBX whose
///   unit is the centimetre comes out in centimetres.
/// - Materials keep name, base colour (glTF base colour, else diffuse; alpha
///   from opacity) and the first base-colour/diffuse texture, always as an
///   embedded texture "*N" (see ImportedModel::textures): texture files are
///   read here, resolved against the model file's folder, and become
///   embedded textures, so nothing downstream reads a file a model names.
/// - Every file read (the model, its .mtl, .bin, textures) must be a regular
///   file inside the model's folder (links followed): anything else is not
///   read and is listed in ImportReport::refused_files. The model and its
///   companions may hold up to kMaxModelFileBytes, textures
///   ImageLimits::max_file_bytes, and textures must be images within
///   ImageLimits.
/// - Per-corner UVs from channel 0 when any mesh has them (corners of meshes
///   without UVs get (0,0)).
/// - Vertices are welded (see ImportOptions::weld_tolerance); faces that
///   collapse below 3 distinct vertices are dropped and counted.
///
/// \throw MeshIoError when the file is missing, not a regular file, empty,
///   unreadable, not understood by Assimp (truncated, garbage, bad indices),
///   holds a NaN or infinite coordinate, has no polygon face, or is past
///   one of options.limits (node depth, instances, faces).
[[nodiscard]] ImportedModel import_mesh(const std::filesystem::path& path, const ImportOptions& options = {});

/// Writes the mesh in the format the extension names: .obj (with .mtl),
/// .ply (binary), .stl (binary), .gltf (with .bin) or .glb.
///
/// OBJ and PLY keep n-gons; STL and glTF get the faces triangulated
/// (tools::triangulate). Materials (name, colour, texture path written
/// relative to the output folder) go to OBJ and glTF; UVs to OBJ, PLY and
/// glTF. Embedded textures ("*N") cannot be written from a PolygonMesh alone
/// and are left out of the output materials. Positions are written as float.
///
/// The save is atomic: everything is written into a temporary folder beside
/// the target and renamed into place, companion files (.mtl, .bin) first, so
/// a failed save leaves any previous file untouched.
///
/// \pre mesh has at least one face and only finite positions.
/// \throw MeshIoError on an unknown extension, an empty mesh, a non-finite
///   position, or when Assimp or the file system fails.
void export_mesh(const PolygonMesh& mesh, const std::filesystem::path& path);

/// File extensions (lower case, with the dot) that export_mesh writes.
[[nodiscard]] std::vector<std::string> export_extensions();
/// File extensions (lower case, with the dot, sorted) that import_mesh reads: Assimp's formats.
[[nodiscard]] std::vector<std::string> import_extensions();

}  // namespace tools
