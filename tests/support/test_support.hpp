// Shared helpers for the test binaries and the benchmarks.
#pragma once

#include <cstdlib>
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

/// A valid PNG file (8-bit RGBA, stored deflate blocks) of the given size,
/// every pixel `rgba`: real image bytes for tests, made without the code under test.
std::vector<unsigned char> png_bytes(unsigned width, unsigned height, unsigned rgba = 0xff8040ffu);

/// Writes `bytes` to `path` (creating it) and returns the path.
std::filesystem::path write_bytes(const std::filesystem::path& path, const std::vector<unsigned char>& bytes);

/// A COLLADA file whose position array is declared empty while its accessor
/// reads three vertices: Assimp 5.2's reader dereferences past the array.
extern const char* const kCrashingCollada;

/// True under CI (CI=true): a missing models folder or display is then a failure, not a skip.
bool under_ci();

}  // namespace testsupport

/// Skips the current test, with the reason printed, when the real models are absent.
/// Under CI (CI=true) the models must be there: their absence fails the test.
#define REQUIRE_MODELS()                                                                              \
  do {                                                                                                \
    if (testsupport::models_dir().empty()) {                                                          \
      if (testsupport::under_ci()) FAIL() << "CI=true but the shared models folder is missing";        \
      GTEST_SKIP() << "shared models folder not found (set ARCHCOLLAGE_MODELS or place ../shared/models)"; \
    }                                                                                                 \
  } while (0)

/// Skips the current test when there is no X display; under CI (CI=true) fails it.
#define REQUIRE_DISPLAY()                                                                             \
  do {                                                                                                \
    if (!std::getenv("DISPLAY")) {                                                                    \
      if (testsupport::under_ci()) FAIL() << "CI=true but there is no X display (did Xvfb start?)";   \
      GTEST_SKIP() << "no X display (run under xvfb-run, as scripts/run-tests.sh does)";              \
    }                                                                                                 \
  } while (0)
