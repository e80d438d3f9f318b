// Internal to the atomic writer: moving a set of staged files into place so
// that a failure part-way leaves the previous set, not a mix.
#pragma once

#include <filesystem>
#include <functional>
#include <vector>

namespace tools::detail {

/// One staged file and where it goes.
struct StagedMove {
  std::filesystem::path from;
  std::filesystem::path to;
};

/// Renames each `from` onto its `to`, in order. Before anything moves, every
/// `to` that exists is hard-linked into `backup_dir` (which must exist, on
/// the same file system); when a rename fails, the files already moved are
/// put back (their backups renamed over them, or removed where nothing was
/// there before) and the error is rethrown. `rename` is the rename(2) to use
/// (tests pass one that fails on cue). A crash part-way is not undone: POSIX
/// has no atomic move of several files.
/// \throw std::filesystem::filesystem_error from the failing rename or link.
void move_file_set(const std::vector<StagedMove>& moves, const std::filesystem::path& backup_dir,
                   const std::function<void(const std::filesystem::path&, const std::filesystem::path&)>& rename);

}  // namespace tools::detail
