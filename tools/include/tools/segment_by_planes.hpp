// Segmentation of a source model into components by a sequence of plane cuts
// (paper, section 3.2.1, Figure 4: the model is sliced by size-adjustable
// planes into the components that fill the palettes).
//
// Each plane cuts every piece made so far; a piece the plane does not touch
// (or a bounded plane leaves uncut) stays as it is. Cap flags travel with the
// pieces, so a cap stays a cap when its piece is cut again.
#pragma once

#include <span>
#include <vector>

#include "tools/cut_by_plane.hpp"
#include "tools/polygon_mesh.hpp"

namespace tools {

/// Which side of one cut a piece ended on.
enum class CutSide { front, back };

struct SegmentPiece {
  PolygonMesh mesh;
  std::vector<bool> is_cap;  ///< per face: made by a cut
  /// For every cut that split the piece's ancestry: the cut's index and the side taken.
  std::vector<std::pair<std::size_t, CutSide>> sides;
};

struct SegmentReport {
  std::vector<CutReport> cuts;  ///< summed over the pieces each cut split, in cut order
  double total_ms = 0.0;
};

struct SegmentResult {
  std::vector<SegmentPiece> pieces;  ///< the components, in a stable order
  SegmentReport report;
};

/// Applies the planes in order. Pieces with no faces are dropped.
/// \throw std::invalid_argument as cut_by_plane does (bad plane, non-finite input).
[[nodiscard]] SegmentResult segment_by_planes(const PolygonMesh& mesh, std::span<const CutPlane> planes,
                                              const CutOptions& options = {});

}  // namespace tools
