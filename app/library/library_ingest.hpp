// From a source model to library entries: segment by the cut planes, suggest
// each piece's label, compute its normal metadata and render its thumbnail.
#pragma once

#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "component_library.hpp"
#include "tools/cut_by_plane.hpp"
#include "tools/model_units.hpp"
#include "tools/polygon_mesh.hpp"

namespace app {

/// Renders a component to PNG bytes (the app passes an offscreen renderer;
/// tests may pass nothing and get no thumbnails).
using ThumbnailRenderer = std::function<std::vector<std::uint8_t>(const tools::PolygonMesh&)>;

struct IngestInput {
  std::string name;
  std::string source;
  std::string attribution;
  tools::PolygonMesh mesh;             ///< in the file's units
  std::vector<tools::CutPlane> cuts;   ///< in the file's units, as the user gave them
  /// The library keeps models in metres: the mesh and the cuts are scaled by
  /// this before cutting, and the unit is recorded in each component's placement.
  tools::ModelUnits units{1.0, tools::UnitBasis::given};
  /// Off for a preview of the pieces (the Segment window): no normal tables
  /// or planar regions, most of the time on a large model.
  bool with_metadata = true;
};

struct IngestReport {
  std::size_t pieces = 0;
  std::size_t pieces_without_area = 0;  ///< left out: no face of them has any area
  std::size_t loops_cut = 0, loops_skipped = 0, open_chains = 0;
  double segment_ms = 0.0, metadata_ms = 0.0, thumbnail_ms = 0.0;
};

/// The normal table and planar regions of a component as stored in the library:
/// {"tolerance_degrees", "normals": [{"normal", "faces"}], "regions": [{"normal",
/// "centroid", "area", "faces"}]}.
[[nodiscard]] nlohmann::json component_metadata_json(const tools::PolygonMesh& mesh);

/// A model file read for the library (`library add`, the composer's Segment
/// window): imported, the image files its materials name read in (they
/// then name "*N" like embedded ones), so its parts never depend on the
/// download staying where it was.
struct ModelFileForLibrary {
  tools::ImportedModel imported;
  /// Textures that could not be kept ("texture not kept, ..."), for the user.
  std::vector<std::string> notes;
};
/// \throw UsageError for a composition, tools::MeshIoError as tools::import_mesh,
///        std::runtime_error when no face has any area.
[[nodiscard]] ModelFileForLibrary read_model_file_for_library(const std::filesystem::path& path);

/// The model's images as the library stores them: every embedded texture in
/// the file's order (materials name them "*N" by that order), raw ones as PNG.
[[nodiscard]] std::vector<NewTexture> library_textures(const tools::ImportedModel& model);

/// "given", "file", "assumed" or "size": how a model's unit was decided, as
/// placement JSON stores it.
[[nodiscard]] const char* unit_basis_name(tools::UnitBasis basis);

/// Segments and describes the model; nothing is written yet.
[[nodiscard]] NewSourceModel ingest(const IngestInput& input, const ThumbnailRenderer& thumbnails,
                                    IngestReport* report = nullptr);

}  // namespace app

namespace app {

/// Converts a built-in cut (content/) into a tool cut plane.
[[nodiscard]] std::vector<tools::CutPlane> builtin_cut_planes(const std::string& building_name);

/// Writes every built-in building, segmented, into the library at `path`
/// (replacing the file atomically). Returns the number of components.
std::size_t build_builtin_library(const std::filesystem::path& path, const ThumbnailRenderer& thumbnails);

}  // namespace app
