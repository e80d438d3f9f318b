// The collage pre-processing of library components (samples, patch frames,
// descriptors, local grids: tools::preprocess_element), computed once per
// mesh and kept in the library (ComponentLibrary::cached_collage_element),
// and a progress line on stderr for the stages that take a while.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "component_library.hpp"
#include "tools/collage.hpp"

namespace app {

/// The options every library component is pre-processed with: `library add`
/// and `collage` must agree, or the cache would never hit.
[[nodiscard]] tools::PreprocessOptions library_preprocess_options();

/// What collage_element_for did, summed over calls.
struct CollageCacheStats {
  std::size_t hits = 0, computed = 0;
  /// One line per damaged row found (and recomputed): component and problem.
  std::vector<std::string> damaged;
  /// Set when a computed element could not be stored (a read-only library):
  /// the run goes on, only the next one computes it again.
  std::string store_error;
};

/// The pre-processing of component `component_id`: from the cache when it
/// holds a valid row for its mesh and `options`, else computed from its mesh
/// and stored. A damaged row is recomputed and noted in `stats`, not an error.
/// \throw std::out_of_range for an unknown id; DatabaseError for a damaged
///        mesh; tools::CollageError for a mesh without surface; CollageCancelled.
[[nodiscard]] tools::CollageElement collage_element_for(ComponentLibrary& library, std::int64_t component_id,
                                                        const tools::PreprocessOptions& options,
                                                        const tools::CollageControl& control = {},
                                                        CollageCacheStats* stats = nullptr);

/// Pre-processes the components (each not cached yet) for collage, as
/// `library add` does after storing them, with progress on stderr past a
/// second. A component that cannot be an element (no surface) gets a note
/// on stderr, not an error: it can still be composed by hand.
void precompute_collage_elements(ComponentLibrary& library, const std::vector<std::int64_t>& ids);

/// Prints "archcollage TASK: STAGE NN%" lines on stderr, only once the task
/// has run for a second and then at most one a second, so quick runs stay
/// silent and slow ones show they are alive.
class StderrProgress {
 public:
  explicit StderrProgress(std::string task);
  /// A control whose progress calls come here; `prefix` goes before the stage's name.
  [[nodiscard]] tools::CollageControl control(std::string prefix = {});
  /// Reports a stage directly (for loops outside the collage functions).
  void report(const std::string& stage, double fraction);
  [[nodiscard]] double seconds() const;

 private:
  std::string task_;
  std::chrono::steady_clock::time_point start_, last_;
  bool printed_ = false;
};

}  // namespace app
