#include "tools/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

namespace tools {

namespace {

std::filesystem::path temporary_name(const std::filesystem::path& path) {
  static thread_local std::mt19937_64 rng{std::random_device{}()};
  // Keep the extension last so that writers choosing a format by extension still see it.
  std::string name = ".";
  name.append(path.stem().string()).append(".tmp").append(std::to_string(rng() % 1000000));
  name.append(path.extension().string());
  return path.parent_path() / name;
}

void sync_file(const std::filesystem::path& p) {
  const int fd = ::open(p.c_str(), O_RDONLY);
  if (fd < 0) throw FileError(p.string() + ": cannot reopen to flush: " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) throw FileError(p.string() + ": cannot flush to disk: " + std::strerror(err));
}

}  // namespace

void replace_file_atomically(const std::filesystem::path& path,
                             const std::function<void(const std::filesystem::path&)>& write) {
  const auto dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw FileError(path.string() + ": cannot save: folder " + dir.string() + " does not exist");
  const auto tmp = temporary_name(path);
  try {
    write(tmp);
    if (!std::filesystem::is_regular_file(tmp, ec))
      throw FileError(path.string() + ": cannot save: the writer produced no file");
    sync_file(tmp);
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw FileError(path.string() + ": cannot save: " + ec.message());
  } catch (...) {
    std::filesystem::remove(tmp, ec);
    throw;
  }
}

void write_file_atomically(const std::filesystem::path& path, std::span<const char> bytes) {
  replace_file_atomically(path, [&](const std::filesystem::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw FileError(path.string() + ": cannot save: cannot create a file in its folder");
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) throw FileError(path.string() + ": cannot save: writing failed (disk full?)");
  });
}

std::string read_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw FileError(path.string() + ": no such file");
  if (std::filesystem::is_directory(path, ec)) throw FileError(path.string() + ": is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path.string() + ": cannot open for reading: " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw FileError(path.string() + ": reading failed");
  return std::move(s).str();
}

}  // namespace tools
