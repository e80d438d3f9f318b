// Shared helpers for the test binaries and the benchmarks.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace testsupport {

/// The folder of real building models (../shared/models beside the checkout,
/// or $ARCHCOLLAGE_MODELS). Empty path when it does not exist.
std::filesystem::path models_dir();

/// Path of one model file below models_dir(), e.g. "kenney-castle-kit/wall.fbx".
std::filesystem::path model_path(const std::string& relative);

/// Every model file below models_dir() (the formats the importer reads,
/// extensions in any case), sorted; empty when the folder is absent.
std::vector<std::filesystem::path> model_files();

/// A fresh, empty folder for one test's output, below the build tree.
std::filesystem::path scratch_dir(const std::string& test_name);

std::filesystem::path source_dir();

}  // namespace testsupport

/// Skips the current test, with the reason printed, when the real models are absent.
#define REQUIRE_MODELS()                                                                              \
  do {                                                                                                \
    if (testsupport::models_dir().empty())                                                            \
      GTEST_SKIP() << "shared models folder not found (set ARCHCOLLAGE_MODELS or place ../shared/models)"; \
  } while (0)
