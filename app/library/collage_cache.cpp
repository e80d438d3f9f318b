#include "collage_cache.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace app {

tools::PreprocessOptions library_preprocess_options() { return {}; }

tools::CollageElement collage_element_for(ComponentLibrary& library, std::int64_t component_id,
                                          const tools::PreprocessOptions& options, const tools::CollageControl& control,
                                          CollageCacheStats* stats) {
  const ComponentSummary c = library.summary(component_id);
  std::string damage;
  if (auto cached = library.cached_collage_element(c.mesh_hash, options, &damage)) {
    if (stats) ++stats->hits;
    return std::move(*cached);
  }
  if (stats && !damage.empty())
    stats->damaged.push_back("component " + std::to_string(component_id) + " (" + c.name + "): " + damage);
  tools::CollageElement element = tools::preprocess_element(library.mesh(component_id), options, control);
  if (stats) ++stats->computed;
  try {
    library.store_collage_element(c.mesh_hash, element);
  } catch (const DatabaseError& e) {
    // Not worth failing the run for: the element is here, only not kept.
    if (!stats) throw;
    if (stats->store_error.empty()) stats->store_error = e.what();
  }
  return element;
}

void precompute_collage_elements(ComponentLibrary& library, const std::vector<std::int64_t>& ids) {
  StderrProgress progress("library add");
  CollageCacheStats stats;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const std::string stage = "collage pre-processing, component " + std::to_string(i + 1) + " of " +
                              std::to_string(ids.size()) + ",";
    progress.report(stage, 0.0);
    try {
      (void)collage_element_for(library, ids[i], library_preprocess_options(), progress.control(stage + " "), &stats);
    } catch (const tools::CollageError& e) {
      std::cerr << "note: component " << ids[i] << " cannot be a collage element: " << e.what() << "\n";
    }
  }
  if (!stats.store_error.empty())
    std::cerr << "note: the collage pre-processing could not be kept in the library (" << stats.store_error
              << "); collage will compute it again\n";
}

StderrProgress::StderrProgress(std::string task)
    : task_(std::move(task)), start_(std::chrono::steady_clock::now()), last_(start_) {}

double StderrProgress::seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void StderrProgress::report(const std::string& stage, double fraction) {
  const auto now = std::chrono::steady_clock::now();
  if (now - start_ < std::chrono::seconds(1)) return;
  if (printed_ && now - last_ < std::chrono::seconds(1)) return;
  printed_ = true;
  last_ = now;
  std::cerr << "archcollage " << task_ << ": " << stage << " " << int(std::lround(100.0 * std::clamp(fraction, 0.0, 1.0)))
            << "%\n";
}

tools::CollageControl StderrProgress::control(std::string prefix) {
  tools::CollageControl c;
  c.progress = [this, prefix = std::move(prefix)](std::string_view stage, double fraction) {
    report(prefix + std::string(stage), fraction);
    return true;
  };
  return c;
}

}  // namespace app
