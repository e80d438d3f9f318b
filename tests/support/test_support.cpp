#include "test_support.hpp"

#include <cstdlib>
#include <system_error>

namespace testsupport {

std::filesystem::path models_dir() {
  std::filesystem::path dir = ARCHCOLLAGE_MODELS_DIR;
  if (const char* env = std::getenv("ARCHCOLLAGE_MODELS"); env && *env) dir = env;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return {};
  return std::filesystem::weakly_canonical(dir, ec);
}

std::filesystem::path model_path(const std::string& relative) { return models_dir() / relative; }

std::filesystem::path scratch_dir(const std::string& test_name) {
  std::filesystem::path dir = std::filesystem::path(ARCHCOLLAGE_BINARY_DIR) / "test-scratch" / test_name;
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path source_dir() { return ARCHCOLLAGE_SOURCE_DIR; }

}  // namespace testsupport
