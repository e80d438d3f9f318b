// Architectural finish of a collage (beyond the paper, whose collages float:
// elements intersect and do not connect). Each placed element that nearly
// touches another placed element, or the ground (the plane y = lowest point
// of the target), is snapped onto it with the project's face snapping
// (snap_faces.hpp): the faces are found as any snap finds them, the slave is
// turned so its face lies flat against the master's, and moved along the
// master face's normal to close the gap. The move along the face is left
// out (in_plane_move false, the default): the collage chose where along a
// wall an element sits, and snapping's centroid-on-centroid move would undo
// that. Edge alignment (snapping's phase 2) and resizing are off, so an
// element keeps its turn about the vertical and its size.
//
// Elements are visited in placement order; each is snapped onto the nearest
// of the ground and the elements visited before it (the first placed are the
// largest, so smaller ones come to rest on them), and a snap is kept only
// when no point of the element's box moves farther than snap_distance and
// the turn is at most max_angle: intersecting elements, whose faces the
// snap would pull apart, stay as they are.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "tools/collage.hpp"

namespace tools {

struct FinishOptions {
  double snap_distance = 0.03;   ///< fraction of the target's diagonal u; elements farther apart are not snapped
  double max_angle_radians = 0.1745329251994;  ///< 10 degrees
  bool ground = true;            ///< also snap onto the ground plane
  bool in_plane_move = false;    ///< keep snapping's move along the face too
};

struct FinishMove {
  std::uint32_t placed = 0;      ///< index into CollageResult::placed
  std::int32_t onto = -1;        ///< placed index of the master, -1 for the ground
  double distance = 0.0;         ///< largest move of the element's box corners, world units
  double angle = 0.0;            ///< radians turned
};

struct FinishReport {
  std::size_t snapped = 0;
  std::vector<FinishMove> moves;  ///< one per snapped element
  double seconds = 0.0;
};

/// Snaps the result's elements in place (their transforms change; scores and
/// coverage are those of the assembly). `elements` are the library meshes,
/// indexed as the matches' library.
/// \throw CollageError when an element index has no mesh, a mesh is empty or
///        the options are out of range.
FinishReport finish_architectural(CollageResult& result, const CollageMatches& matches,
                                  std::span<const PolygonMesh> elements, const FinishOptions& options = {});

}  // namespace tools
