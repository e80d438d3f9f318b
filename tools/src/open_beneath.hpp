// The descriptor-level step of tools::read_file_beneath, for readers that
// stream a file (Assimp's IOSystem) rather than take it whole.
#pragma once

#include <cstdint>
#include <filesystem>

namespace tools {

/// An O_RDONLY descriptor (the caller closes it) of `path` (absolute, or
/// relative to `folder`), opened only if it lies inside `folder` with every
/// link followed, is a regular file and holds at most `max_bytes`.
/// \throw FileError naming the file and why it was refused.
[[nodiscard]] int open_regular_file_beneath(const std::filesystem::path& folder, const std::filesystem::path& path,
                                            std::uint64_t max_bytes);

}  // namespace tools
