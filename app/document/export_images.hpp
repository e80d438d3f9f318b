// The texture images an export takes along, so that the exported model can
// be moved or sent as it is: written to a folder beside it, NAME-textures/,
// which its materials refer to by relative path.
#pragma once

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "tools/mesh_io.hpp"
#include "tools/polygon_mesh.hpp"

namespace app {

class ExportImages {
 public:
  /// For an export to `model_path`: the images go in MODEL-textures/ beside it.
  explicit ExportImages(const std::filesystem::path& model_path);

  /// Adds an image file's bytes (one file per distinct content, named after
  /// `name`, made unique where two images share a name) and returns the
  /// absolute path it will have.
  std::string add(const std::string& name, std::vector<std::uint8_t> bytes);

  /// Points the mesh's textured materials at files in the folder: "*N" at
  /// `embedded`[N] (raw texels stored as PNG), a file path at a copy of the
  /// file. A texture that cannot be had (missing file, no such N) is dropped
  /// from its material, which keeps its colour.
  void take_textures_of(tools::PolygonMesh& mesh, const std::vector<tools::EmbeddedTexture>& embedded);

  /// Writes `mesh` to the model path, then the images (none for STL and
  /// PLY, which keep no materials). The model goes first: it checks the path
  /// and format, and a failure there leaves no image folder behind.
  /// \throw tools::MeshIoError / tools::FileError naming the file and the problem.
  void export_with(const tools::PolygonMesh& mesh) const;

 private:
  std::filesystem::path model_path_, folder_;
  std::map<std::string, std::string> path_of_hash_;  // content hash -> absolute path
  std::set<std::string> used_names_;
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> files_;
};

/// Exports a model with the textures it names (see ExportImages).
void export_with_textures(tools::PolygonMesh mesh, const std::vector<tools::EmbeddedTexture>& embedded,
                          const std::filesystem::path& path);

}  // namespace app
