// Atomic file replacement: write everything to a temporary file in the same
// folder, flush it to disk, then rename it over the target. A crash or a full
// disk leaves either the old file or the new one, never half of either.
#pragma once

#include <filesystem>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>

namespace tools {

struct FileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Replaces `path` with `bytes`. \throw FileError naming the file and the problem.
void write_file_atomically(const std::filesystem::path& path, std::span<const char> bytes);

/// Runs `write(temporary_path)` (which must create that file), syncs it and
/// renames it over `path`; removes the temporary file when anything fails.
/// For writers that insist on a file name of their own (e.g. an exporter).
void replace_file_atomically(const std::filesystem::path& path,
                             const std::function<void(const std::filesystem::path&)>& write);

/// Reads a whole file. \throw FileError when missing, a directory, or unreadable.
[[nodiscard]] std::string read_file(const std::filesystem::path& path);

}  // namespace tools
