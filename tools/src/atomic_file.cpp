#include "tools/atomic_file.hpp"

#include "file_set_move.hpp"
#include "open_beneath.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <linux/openat2.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>

namespace tools {

namespace fs = std::filesystem;

namespace {

std::string errno_text(int err) { return std::strerror(err); }

// Closes a descriptor on every path out.
struct Fd {
  int fd = -1;
  explicit Fd(int f) : fd(f) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

fs::path folder_of(const fs::path& path) { return path.has_parent_path() ? path.parent_path() : fs::path("."); }

// Temporary folders are named ".NAME.archcollage-PID-XXXXXX": the pid lets a
// later save tell a killed save's leftovers from a save still running.
constexpr std::string_view kTempTag = ".archcollage-";

std::string temp_prefix(const fs::path& path) {
  std::string name = ".";
  name.append(path.filename().string()).append(kTempTag).append(std::to_string(::getpid())).append("-");
  return name;
}

// Leftovers of killed saves into `dir` (whatever the target's name): removed
// when the process that made them no longer exists.
void remove_dead_leftovers(const fs::path& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] != '.') continue;
    const auto tag = name.rfind(kTempTag);
    if (tag == std::string::npos) continue;
    const std::string rest = name.substr(tag + kTempTag.size());
    const auto dash = rest.find('-');
    if (dash == std::string::npos || dash == 0 || rest.size() != dash + 7) continue;
    pid_t pid = 0;
    try {
      pid = static_cast<pid_t>(std::stol(rest.substr(0, dash)));
    } catch (...) {
      continue;
    }
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(pid, 0) == 0 || errno != ESRCH) continue;  // alive (or not ours to judge)
    struct stat st {};
    if (::lstat(it->path().c_str(), &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != ::geteuid()) continue;
    std::error_code ignore;
    fs::remove_all(it->path(), ignore);
  }
}

void write_all(int fd, std::span<const char> bytes, const fs::path& target) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      throw FileError(target.string() + ": cannot save: writing failed: " + errno_text(err) +
                      (err == ENOSPC || err == EFBIG || err == EDQUOT ? " (the old file is kept)" : ""));
    }
    done += std::size_t(n);
  }
}

void sync_path(const fs::path& p, const fs::path& target, int flags) {
  Fd fd(::open(p.c_str(), flags | O_CLOEXEC | O_NOFOLLOW));
  if (fd.fd < 0) throw FileError(target.string() + ": cannot save: cannot reopen to flush: " + errno_text(errno));
  if (::fsync(fd.fd) != 0) throw FileError(target.string() + ": cannot save: flushing to disk failed: " + errno_text(errno));
}

}  // namespace

void check_replaceable(const fs::path& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return;
    throw FileError(path.string() + ": cannot save: " + errno_text(errno));
  }
  if (S_ISREG(st.st_mode)) return;
  const char* what = S_ISLNK(st.st_mode)   ? "a symbolic link (save to the file it points to instead)"
                     : S_ISDIR(st.st_mode) ? "a folder"
                     : S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "a device"
                     : S_ISFIFO(st.st_mode)                        ? "a FIFO"
                                                                   : "not a regular file";
  throw FileError(path.string() + ": cannot save: it is " + what + ", which a save never replaces");
}

void check_distinct_outputs(const std::vector<fs::path>& outputs) {
  std::vector<std::pair<fs::path, fs::path>> seen;  // (resolved, as given)
  for (const fs::path& p : outputs) {
    std::error_code ec;
    fs::path resolved = fs::weakly_canonical(fs::absolute(p, ec), ec);
    if (ec) resolved = fs::absolute(p).lexically_normal();
    for (const auto& [other, given] : seen)
      if (other == resolved)
        throw FileError(p.string() + ": named for two outputs (also as " + given.string() +
                        "); one would overwrite the other: give each its own file");
    seen.emplace_back(resolved, p);
  }
}

void replace_file_atomically(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  if (path.filename().empty() || path.filename() == "." || path.filename() == "..")
    throw FileError(path.string() + ": cannot save: no file name given");
  const fs::path dir = folder_of(path);
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw FileError(path.string() + ": cannot save: folder " + dir.string() + " does not exist");
  check_replaceable(path);
  remove_dead_leftovers(dir);

  std::string templ = (dir / temp_prefix(path)).string() + "XXXXXX";
  if (!::mkdtemp(templ.data()))
    throw FileError(path.string() + ": cannot save: cannot create a temporary folder in " + dir.string() + ": " +
                    errno_text(errno));
  const fs::path staging(templ);
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ignore;
      fs::remove_all(dir, ignore);
    }
  } cleanup{staging};

  write(staging / path.filename());

  std::vector<fs::path> written;
  for (fs::directory_iterator it(staging, ec), end; !ec && it != end; it.increment(ec)) written.push_back(it->path());
  if (ec) throw FileError(path.string() + ": cannot save: cannot list the temporary folder: " + ec.message());
  if (std::find(written.begin(), written.end(), staging / path.filename()) == written.end())
    throw FileError(path.string() + ": cannot save: the writer produced no file");
  std::stable_partition(written.begin(), written.end(), [&](const fs::path& p) { return p.filename() != path.filename(); });
  for (const fs::path& file : written) {
    struct stat st {};
    if (::lstat(file.c_str(), &st) != 0 || !S_ISREG(st.st_mode))
      throw FileError(path.string() + ": cannot save: the writer left " + file.filename().string() +
                      ", which is not a regular file");
    check_replaceable(dir / file.filename());
    sync_path(file, path, O_RDONLY);
  }
  std::vector<detail::StagedMove> moves;
  for (const fs::path& file : written) moves.push_back({file, dir / file.filename()});
  const fs::path backups = staging / ".previous";
  fs::create_directory(backups, ec);
  if (ec) throw FileError(path.string() + ": cannot save: cannot create a folder in " + dir.string() + ": " + ec.message());
  try {
    detail::move_file_set(moves, backups, [](const fs::path& from, const fs::path& to) { fs::rename(from, to); });
  } catch (const fs::filesystem_error& e) {
    const std::string name = e.path1().filename().string();
    throw FileError(path.string() + ": cannot save: cannot move " + name + " into place (" + e.code().message() +
                    "); the previous files were kept");
  }
  sync_path(dir, path, O_RDONLY | O_DIRECTORY);
}

namespace detail {

void move_file_set(const std::vector<StagedMove>& moves, const fs::path& backup_dir,
                   const std::function<void(const fs::path&, const fs::path&)>& rename) {
  // Backups first: a hard link costs no copy, and keeps the old file's bytes
  // reachable after the rename replaces its name.
  std::vector<bool> had_previous(moves.size(), false);
  for (std::size_t i = 0; i < moves.size(); ++i) {
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(moves[i].to, ec))) continue;
    fs::create_hard_link(moves[i].to, backup_dir / std::to_string(i));
    had_previous[i] = true;
  }
  std::size_t moved = 0;
  try {
    for (; moved < moves.size(); ++moved) rename(moves[moved].from, moves[moved].to);
  } catch (...) {
    for (std::size_t i = 0; i < moved; ++i) {
      std::error_code ignore;
      if (had_previous[i]) fs::rename(backup_dir / std::to_string(i), moves[i].to, ignore);
      else fs::remove(moves[i].to, ignore);
    }
    throw;
  }
}

}  // namespace detail

void write_file_atomically(const fs::path& path, std::span<const char> bytes) {
  replace_file_atomically(path, [&](const fs::path& tmp) {
    Fd fd(::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644));
    if (fd.fd < 0) throw FileError(path.string() + ": cannot save: cannot create a file in its folder: " + errno_text(errno));
    write_all(fd.fd, bytes, path);
    const int rc = ::close(fd.fd);
    fd.fd = -1;
    if (rc != 0) throw FileError(path.string() + ": cannot save: writing failed: " + errno_text(errno));
  });
}

namespace {

std::uint64_t check_regular(int fd, const fs::path& path, std::uint64_t max_bytes) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw FileError(path.string() + ": cannot read: " + errno_text(errno));
  if (S_ISDIR(st.st_mode)) throw FileError(path.string() + ": is a folder, not a file");
  if (!S_ISREG(st.st_mode))
    throw FileError(path.string() + ": is not a regular file (a device, FIFO or socket); not read");
  if (std::uint64_t(st.st_size) > max_bytes)
    throw FileError(path.string() + ": is " + std::to_string(st.st_size) + " bytes, more than the " +
                    std::to_string(max_bytes) + " allowed here; not read");
  return std::uint64_t(st.st_size);
}

std::string read_open_file(int fd, const fs::path& path, std::uint64_t max_bytes) {
  const std::uint64_t size = check_regular(fd, path, max_bytes);
  // The descriptor was opened non-blocking (so a FIFO could not hang the
  // open); a regular file reads the same either way.
  std::string out(std::size_t(size), '\0');
  std::size_t done = 0;
  while (done < out.size()) {
    const ssize_t n = ::read(fd, out.data() + done, out.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw FileError(path.string() + ": reading failed: " + errno_text(errno));
    if (n == 0) break;  // shrank while read: what is there
    done += std::size_t(n);
  }
  out.resize(done);
  return out;
}

}  // namespace

std::string read_file(const fs::path& path, std::uint64_t max_bytes) {
  Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC));
  if (fd.fd < 0) {
    if (errno == ENOENT) throw FileError(path.string() + ": no such file");
    if (errno == EISDIR) throw FileError(path.string() + ": is a folder, not a file");
    throw FileError(path.string() + ": cannot open for reading: " + errno_text(errno));
  }
  return read_open_file(fd.fd, path, max_bytes);
}

int open_regular_file_beneath(const fs::path& folder, const fs::path& path, std::uint64_t max_bytes) {
  const fs::path base = folder.empty() ? fs::path(".") : folder;
  std::error_code ec;
  const fs::path abs_base = fs::absolute(base, ec).lexically_normal();
  fs::path relative = path;
  if (path.is_absolute()) {
    relative = path.lexically_normal().lexically_relative(abs_base);
    if (relative.empty()) relative = path;  // different roots: openat2 refuses it below
  }
  Fd dir(::open(base.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC));
  if (dir.fd < 0) throw FileError(path.string() + ": cannot open its folder " + base.string() + ": " + errno_text(errno));
  open_how how{};
  how.flags = O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC;
  how.resolve = RESOLVE_BENEATH | RESOLVE_NO_MAGICLINKS;
  int fd = static_cast<int>(::syscall(SYS_openat2, dir.fd, relative.c_str(), &how, sizeof how));
  if (fd < 0 && (errno == ENOSYS || errno == EPERM)) {
    // A kernel before 5.6 (or a sandbox that filters openat2): the same
    // rule by resolving every link first, then opening without following.
    const fs::path real_base = fs::canonical(base, ec);
    const fs::path real = ec ? fs::path() : fs::weakly_canonical(real_base / relative, ec);
    const auto mismatch = std::mismatch(real_base.begin(), real_base.end(), real.begin(), real.end());
    if (ec || mismatch.first != real_base.end()) {
      errno = EXDEV;
    } else {
      fd = ::open(real.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC | O_NOFOLLOW);
    }
  }
  if (fd < 0) {
    const int err = errno;
    if (err == EXDEV || err == ELOOP)
      throw FileError(path.string() + ": lies outside " + abs_base.string() +
                      " (a model's files are read only from its own folder); not read");
    if (err == ENOENT) throw FileError(path.string() + ": no such file");
    throw FileError(path.string() + ": cannot open for reading: " + errno_text(err));
  }
  Fd owned(fd);
  check_regular(owned.fd, path, max_bytes);
  owned.fd = -1;
  return fd;
}

std::vector<std::uint8_t> read_file_beneath(const fs::path& folder, const fs::path& path, std::uint64_t max_bytes) {
  Fd fd(open_regular_file_beneath(folder, path, max_bytes));
  const std::string bytes = read_open_file(fd.fd, path, max_bytes);
  return {bytes.begin(), bytes.end()};
}

}  // namespace tools
