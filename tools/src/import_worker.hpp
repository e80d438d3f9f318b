// Internal to the isolated import: what the worker process runs, forked or
// started as its own small executable (tools/worker/), and how the parent
// finds that executable.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>

#include "tools/mesh_io.hpp"

namespace tools::detail {

/// Imports `path` and writes the result (or the error) to `fd`, within an
/// address-space limit of `memory` bytes on top of what the process maps
/// already (0: none), then leaves with _exit: no atexit handlers, no flushing.
[[noreturn]] void serve_import(int fd, const std::filesystem::path& path, const ImportOptions& options,
                               std::uint64_t memory);

/// The worker executable to start for an import, or nullopt to fork instead:
/// $ARCHCOLLAGE_IMPORT_WORKER when set (empty: fork), else the one built
/// beside this build, else `archcollage-import-worker` beside the running program.
[[nodiscard]] std::optional<std::filesystem::path> import_worker_executable();

}  // namespace tools::detail
