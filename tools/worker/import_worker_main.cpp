// archcollage-import-worker PATH WELD_TOLERANCE MAX_NODE_DEPTH MAX_INSTANCES MAX_FACES MAX_TEXTURE_PIXELS MEMORY_BYTES
//
// The isolated import's worker as a program of its own: started fresh with
// posix_spawn, it shares no memory with the program that asked (a fork
// copies that program's page tables and takes a copy-on-write fault on every
// page of its freed heap it reuses), and it links only the geometry and
// Assimp, so it starts in a few milliseconds. The result goes to standard
// output in the form tools::import_mesh_isolated reads.
#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <string>

#include "../src/import_worker.hpp"

namespace {

bool parse(const char* text, double& out) {
  char* end = nullptr;
  out = std::strtod(text, &end);
  return *text && *end == '\0';
}
template <typename T>
bool parse(const char* text, T& out) {
  char* end = nullptr;
  out = static_cast<T>(std::strtoull(text, &end, 10));
  return *text && *end == '\0';
}

}  // namespace

int main(int argc, char** argv) {
  tools::ImportOptions options;
  tools::ImportLimits& l = options.limits;
  unsigned long long memory = 0;
  if (argc != 8 || !parse(argv[2], options.weld_tolerance) || !parse(argv[3], l.max_node_depth) ||
      !parse(argv[4], l.max_instances) || !parse(argv[5], l.max_faces) || !parse(argv[6], l.max_texture_pixels) ||
      !parse(argv[7], memory)) {
    std::cerr << "usage: archcollage-import-worker PATH WELD_TOLERANCE MAX_NODE_DEPTH MAX_INSTANCES MAX_FACES "
                 "MAX_TEXTURE_PIXELS MEMORY_BYTES (started by archcollage)\n";
    return 2;
  }
  // The result gets a descriptor of its own; standard output goes to
  // /dev/null, so nothing a library prints can corrupt the result.
  const int result = ::dup(1);
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (result < 0 || null < 0 || ::dup2(null, 1) < 0) return 3;
  tools::detail::serve_import(result, argv[1], options, memory);
}
