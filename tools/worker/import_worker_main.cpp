// archcollage-import-worker PATH WELD_TOLERANCE MEMORY_BYTES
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

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: archcollage-import-worker PATH WELD_TOLERANCE MEMORY_BYTES (started by archcollage)\n";
    return 2;
  }
  tools::ImportOptions options;
  char* end = nullptr;
  options.weld_tolerance = std::strtod(argv[2], &end);
  if (*end != '\0') return 2;
  const unsigned long long memory = std::strtoull(argv[3], &end, 10);
  if (*end != '\0') return 2;
  // The result gets a descriptor of its own; standard output goes to
  // /dev/null, so nothing a library prints can corrupt the result.
  const int result = ::dup(1);
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (result < 0 || null < 0 || ::dup2(null, 1) < 0) return 3;
  tools::detail::serve_import(result, argv[1], options, memory);
}
