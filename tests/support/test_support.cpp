#include "test_support.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <set>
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

std::vector<std::filesystem::path> model_files() {
  std::vector<std::filesystem::path> files;
  const auto dir = models_dir();
  if (dir.empty()) return files;
  static const std::set<std::string> extensions{".glb", ".gltf", ".fbx", ".3ds", ".dae", ".obj", ".stl", ".ply"};
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (entry.is_regular_file() && extensions.count(ext)) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::filesystem::path scratch_dir(const std::string& test_name) {
  std::filesystem::path dir = std::filesystem::path(ARCHCOLLAGE_BINARY_DIR) / "test-scratch" / test_name;
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  std::filesystem::create_directories(dir);
  return dir;
}

std::filesystem::path source_dir() { return ARCHCOLLAGE_SOURCE_DIR; }

}  // namespace testsupport
