// The automatic collage (tools/collage.hpp) as the composer runs it: library
// components as the elements, any mesh as the target, each stage's result
// kept so that a change of the assembly's parameters re-assembles in
// milliseconds instead of matching again, and the outcome as instances of
// library components.
//
// A CollageSession is used from one thread at a time (the composer runs it
// on a worker thread and reads it only when the run is over); its element
// cache lives as long as the session, so a second run never pre-processes
// a component again.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tools/collage.hpp"
#include "tools/collage_finish.hpp"
#include "tools/polygon_mesh.hpp"

namespace app {

/// What a run asks for. Everything is in metres (library components are).
struct CollageRequest {
  tools::PolygonMesh target;
  std::vector<std::int64_t> components;  ///< library ids of the elements
  tools::MatchOptions match;
  tools::AssemblyParams assembly;
  bool finish = true;                    ///< the architectural finish: snap nearly touching parts
};

/// Another candidate the collage considered at a placed part's spot.
struct CollageAlternative {
  std::uint32_t candidate = 0;
  std::int64_t component = 0;
  tools::Transform transform;
  double score = 0.0;
};

struct CollagePart {
  std::int64_t component = 0;
  tools::Transform transform;
  double score = 0.0;
  double share = 0.0;                     ///< of the target it covers
  std::optional<std::size_t> onto;        ///< the part it was snapped onto (index into parts), if any
  std::vector<CollageAlternative> alternatives;  ///< best first, this part's own first
  bool kept = false;                      ///< kept as it was by a region edit
};

struct CollageOutcome {
  std::vector<CollagePart> parts;
  double coverage = 0.0;
  double protrusion = 0.0;
  std::size_t snapped = 0;
  tools::CollageTimes times;
  bool reassembled_only = false;  ///< the matches of the previous run were reused
};

class CollageSession {
 public:
  /// Opens its own connection to the library at `library_path` (runs happen on another thread).
  explicit CollageSession(std::filesystem::path library_path);
  ~CollageSession();

  /// Runs the collage. Reuses the previous run's target field and matches
  /// when only the assembly parameters or the finish changed.
  /// \throw tools::CollageError (an empty target, no elements, ...), tools::CollageCancelled,
  ///        DatabaseError for a damaged library row.
  CollageOutcome run(const CollageRequest& request, const tools::CollageControl& control = {});

  /// The paper's region control: the target around parts `region` (what
  /// they cover) assembled again with `params`, from the elements `elements`
  /// (library ids; empty: the run's), parts `keep` kept as they are and
  /// parts `disregard` removed and not placed again; the parts elsewhere
  /// stay. Indices are into the previous outcome's parts.
  /// \throw std::out_of_range, std::logic_error before a run, tools::CollageError.
  CollageOutcome adjust_region(const std::vector<std::size_t>& region, const std::vector<std::size_t>& keep,
                               const std::vector<std::size_t>& disregard, const tools::AssemblyParams& params,
                               const std::vector<std::int64_t>& elements, const tools::CollageControl& control = {});

  /// The last run's matches assembled with `params` (about a millisecond
  /// plus the finish: no matching), the finish as that run had it. With
  /// `adopt` the result becomes the session's (later swaps and region edits
  /// start from it); without, the session is unchanged (the parameter
  /// navigation's neighbours).
  /// \throw std::logic_error before a run, tools::CollageError.
  CollageOutcome reassemble(const tools::AssemblyParams& params, bool adopt);

  /// The previous outcome with part `part` replaced by its alternative `alternative`.
  /// \throw std::out_of_range for indices out of range, std::logic_error before a run.
  CollageOutcome swap(std::size_t part, std::size_t alternative);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace app
