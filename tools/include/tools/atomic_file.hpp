// Files in and out, safely.
//
// Out: every save writes into a private folder (mode 0700, created with
// mkdtemp) beside the target, checks every write, syncs the files, renames
// them into place and syncs the folder. A crash or a full disk leaves either
// the old file or the new one, never half of either; another user cannot
// plant a link where the temporary file will be (mkdtemp makes a folder no
// one else can enter); and only a regular file (or nothing) is ever replaced,
// so saving onto a device node, a folder or a symbolic link is refused rather
// than turning /dev/null into a PNG. Leftovers of saves that were killed
// (their process is gone) are removed by the next save into that folder.
//
// In: reading refuses anything that is not a regular file (a FIFO would
// block forever, /dev/zero never ends) and anything over a stated size, and
// read_file_beneath() reads only inside a given folder (symbolic links
// included), which is how a model's texture references are confined to the
// model's own folder.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace tools {

struct FileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Replaces `path` with `bytes`. \throw FileError naming the file and the problem
/// (folder missing, target not a regular file, write failed: disk full, ...).
void write_file_atomically(const std::filesystem::path& path, std::span<const char> bytes);
inline void write_file_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes) {
  write_file_atomically(path, std::span<const char>(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

/// For writers that insist on a file name of their own (an exporter writing a
/// model and its companions): runs `write(staging_path)`, where staging_path
/// has `path`'s file name inside a fresh private folder beside `path`. Every
/// file the writer leaves in that folder is synced and moved beside `path`
/// (companions first, `path` last, so the main file never refers to a file
/// not there yet), then the folder is synced. Each destination must be a
/// regular file or absent, checked before anything moves.
/// \throw FileError (or what `write` throws); the folder and its files are removed.
void replace_file_atomically(const std::filesystem::path& path,
                             const std::function<void(const std::filesystem::path&)>& write);

/// Throws FileError when `path` exists and is not a regular file (a device,
/// a folder, a FIFO, a symbolic link): what a save must never replace.
void check_replaceable(const std::filesystem::path& path);

/// Throws FileError when two of `outputs` name the same file (also through
/// "..", "." or links): a command writing two results there would keep one.
void check_distinct_outputs(const std::vector<std::filesystem::path>& outputs);

/// The largest file read_file reads unless told otherwise: 4 GiB.
inline constexpr std::uint64_t kMaxReadBytes = 4ull << 30;

/// Reads a whole regular file of at most `max_bytes`.
/// \throw FileError when missing, a folder, not a regular file, too large, or unreadable.
[[nodiscard]] std::string read_file(const std::filesystem::path& path, std::uint64_t max_bytes = kMaxReadBytes);

/// Reads `path` (absolute, or relative to `folder`) only if it lies inside
/// `folder` once every symbolic link is followed, is a regular file and holds
/// at most `max_bytes`. The check and the open are one step (Linux openat2
/// with RESOLVE_BENEATH), so a link swapped in between cannot escape.
/// \throw FileError naming the file and why it was refused.
[[nodiscard]] std::vector<std::uint8_t> read_file_beneath(const std::filesystem::path& folder,
                                                          const std::filesystem::path& path, std::uint64_t max_bytes);

}  // namespace tools
