// Importing a file no one vouches for, in a worker process.
//
// Assimp's readers crash on some damaged files (a COLLADA <float_array
// count="0"> segfaults the 5.2 reader), loop forever on others (a PLY whose
// header ends mid-line) and allocate without bound on others. A model the
// user downloaded must not take the program down with it: the import runs
// in a forked child with a time limit and an address-space limit, and sends
// the result back through a pipe (the mesh as a mesh blob). A crash, a hang
// or running out of the memory allowed becomes one MeshIoError naming the
// file and what happened, and the caller carries on.
//
// Fork safety: the child only runs the importer and writes to the pipe, then
// leaves with _exit (no atexit handlers, no flushing of the parent's
// streams). glibc's malloc is safe to use after fork; locks other threads of
// the parent hold (a Vulkan driver's) are never touched by the importer.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>

#include "tools/mesh_io.hpp"

namespace tools {

struct IsolationLimits {
  /// Wall-clock time the import may take.
  std::chrono::milliseconds time{std::chrono::seconds(60)};
  /// Address space the import may map beyond what the process maps already;
  /// 0: three quarters of the machine's memory. Not applied under AddressSanitizer (its shadow memory needs
  /// terabytes of address space).
  std::uint64_t memory_bytes = 0;
};

/// tools::import_mesh in a worker process, within `limits`.
/// \throw MeshIoError as import_mesh, and naming the file when the reader
///        crashed, took longer than the limit or ran out of memory.
[[nodiscard]] ImportedModel import_mesh_isolated(const std::filesystem::path& path, const ImportOptions& options = {},
                                                 const IsolationLimits& limits = {});

}  // namespace tools
