// Where a part added to a composition goes: beside the master as in their
// source building, or on (under, against) the master's face its label
// calls for. In library/ because it asks the library which parts came from
// the master's own building.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "component_library.hpp"
#include "composition.hpp"
#include "tools/polygon_mesh.hpp"
#include "tools/transform.hpp"

namespace app {

/// Where library component `component_id` (mesh `part`) goes when added onto
/// `master`, if it was cut from the master's own source model: as it sits
/// beside the master there (the master's own transform), when it then
/// touches the master, a face of each held against the other. Nothing when
/// it comes from elsewhere, was not the master's neighbour, or cannot be judged.
[[nodiscard]] std::optional<tools::Transform> placement_beside_in_source(const Composition& doc, InstanceId master,
                                                                         ComponentLibrary& library,
                                                                         std::int64_t component_id,
                                                                         const tools::PolygonMesh& part);

/// Where a part added to the composition goes (the composer's Add, compose's
/// `add REF`), with the current master as the one it joins:
/// - no master: its bottom centre at the origin;
/// - a library part of the master's own building that touched it there:
///   beside it as in the building (placement_beside_in_source);
/// - otherwise by `label`: top and central parts stand on the master's top
///   face, bottom parts hang under its bottom face, side parts are held by
///   their largest face looking sideways against the master's largest wall
///   looking back (within 15% of its depth of its outermost point; else
///   beside it on +x). That face is the master's largest planar region facing up
///   (down) within 2% of its height of its top (bottom), and the part is
///   centred over the triangle of it nearest the region's centroid, so it
///   lands on the face even when the face is a ring round a courtyard; a
///   master with no such face (a pitched roof) gets the middle of its
///   bounding box's top (bottom). The part is set down the same way, by the
///   point of its own largest face looking down (up) at its bottom (top).
///   So a part of another building lands on a cut cap, held against it by
///   one of its own, and snapping picks those faces.
/// `gap` lifts the part off the face by that fraction of the larger of the
/// two bounding-box diagonals (the composer shows it apart, to be dragged on).
struct AddedPartPlacement {
  tools::Transform transform;
  bool beside_in_source = false;
};
[[nodiscard]] AddedPartPlacement place_added_part(const Composition& doc, ComponentLibrary* library,
                                                  std::optional<std::int64_t> component_id, const std::string& label,
                                                  const tools::PolygonMesh& part, double gap);

}  // namespace app
