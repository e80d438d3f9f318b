#include "tools/isolated_import.hpp"

#include "import_worker.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "tools/mesh_blob.hpp"

namespace tools {

namespace fs = std::filesystem;

namespace {

// --- the result as bytes (host order: parent and child are one binary) ------

struct Out {
  std::vector<std::uint8_t> bytes;
  template <typename T>
  void put(const T& v) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof v);
  }
  void put(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes.insert(bytes.end(), s.begin(), s.end());
  }
  void put(const std::vector<std::uint8_t>& b) {
    put<std::uint64_t>(b.size());
    bytes.insert(bytes.end(), b.begin(), b.end());
  }
  void put(const std::vector<std::string>& v) {
    put<std::uint64_t>(v.size());
    for (const std::string& s : v) put(s);
  }
};

struct In {
  std::span<const std::uint8_t> bytes;
  std::size_t at = 0;
  void need(std::uint64_t n) {
    if (bytes.size() - at < n) throw std::runtime_error("truncated");
  }
  template <typename T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, bytes.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s(reinterpret_cast<const char*>(bytes.data() + at), n);
    at += n;
    return s;
  }
  std::vector<std::uint8_t> get_bytes() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::vector<std::uint8_t> b(bytes.begin() + std::ptrdiff_t(at), bytes.begin() + std::ptrdiff_t(at + n));
    at += n;
    return b;
  }
  std::vector<std::string> get_strings() {
    const auto n = get<std::uint64_t>();
    need(n * sizeof(std::uint64_t));
    std::vector<std::string> v;
    for (std::uint64_t k = 0; k < n; ++k) v.push_back(get_string());
    return v;
  }
};

enum : std::uint8_t { kOk = 0, kMeshIoError = 1, kOtherError = 2 };

std::vector<std::uint8_t> encode_model(const ImportedModel& m) {
  Out o;
  o.put(kOk);
  o.put(encode_mesh_blob(m.mesh));
  o.put<std::uint64_t>(m.textures.size());
  for (const EmbeddedTexture& t : m.textures) {
    o.put(t.name);
    o.put(t.bytes);
    o.put(t.format_hint);
    o.put(t.width);
    o.put(t.height);
    o.put(t.source_path);
  }
  const ImportReport& r = m.report;
  for (std::size_t v : {r.stored_faces, r.instanced_faces, r.dropped_points, r.dropped_lines, r.dropped_degenerate_faces,
                        r.vertices_before_weld, r.meshes, r.unused_meshes, r.mirrored_instances})
    o.put<std::uint64_t>(v);
  o.put<std::uint8_t>(r.stated_metres_per_unit.has_value());
  o.put<double>(r.stated_metres_per_unit.value_or(0.0));
  o.put(r.missing_textures);
  o.put(r.refused_files);
  o.put(r.warnings);
  return std::move(o.bytes);
}

ImportedModel decode_model(In& in) {
  ImportedModel m;
  m.mesh = decode_mesh_blob(in.get_bytes());
  const auto textures = in.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < textures; ++k) {
    EmbeddedTexture t;
    t.name = in.get_string();
    t.bytes = in.get_bytes();
    t.format_hint = in.get_string();
    t.width = in.get<std::uint32_t>();
    t.height = in.get<std::uint32_t>();
    t.source_path = in.get_string();
    m.textures.push_back(std::move(t));
  }
  ImportReport& r = m.report;
  for (std::size_t* v : {&r.stored_faces, &r.instanced_faces, &r.dropped_points, &r.dropped_lines,
                         &r.dropped_degenerate_faces, &r.vertices_before_weld, &r.meshes, &r.unused_meshes,
                         &r.mirrored_instances})
    *v = std::size_t(in.get<std::uint64_t>());
  const bool stated = in.get<std::uint8_t>() != 0;
  const double unit = in.get<double>();
  if (stated) r.stated_metres_per_unit = unit;
  r.missing_textures = in.get_strings();
  r.refused_files = in.get_strings();
  r.warnings = in.get_strings();
  return m;
}

void write_all(int fd, const std::vector<std::uint8_t>& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the parent stopped listening: nothing else to do
    done += std::size_t(n);
  }
}

std::uint64_t mapped_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages = 0;
  statm >> pages;
  const long page = ::sysconf(_SC_PAGESIZE);
  return page > 0 ? pages * std::uint64_t(page) : 0;
}

}  // namespace

namespace detail {

[[noreturn]] void serve_import(int fd, const fs::path& path, const ImportOptions& options, std::uint64_t memory) {
  ::signal(SIGPIPE, SIG_IGN);
#if !defined(__SANITIZE_ADDRESS__)
  if (memory > 0) {
    // On top of what the process already maps (a Vulkan driver may reserve
    // gigabytes it never touches): the limit is on what the import adds.
    const rlim_t limit = rlim_t(mapped_bytes() + memory);
    rlimit r{limit, limit};
    ::setrlimit(RLIMIT_AS, &r);
  }
#else
  (void)memory;
#endif
  std::vector<std::uint8_t> out;
  try {
    out = encode_model(import_mesh(path, options));
  } catch (const MeshIoError& e) {
    Out o;
    o.put(kMeshIoError);
    o.put(e.problem());
    out = std::move(o.bytes);
  } catch (const std::bad_alloc&) {
    Out o;
    o.put(kMeshIoError);
    o.put(std::string("ran out of the memory an import may use (the file is damaged or too large for this machine)"));
    out = std::move(o.bytes);
  } catch (const std::exception& e) {
    Out o;
    o.put(kOtherError);
    o.put(std::string(e.what()));
    out = std::move(o.bytes);
  }
  write_all(fd, out);
  ::close(fd);
  ::_exit(0);
}

std::optional<fs::path> import_worker_executable() {
  auto runnable = [](const fs::path& p) { return !p.empty() && ::access(p.c_str(), X_OK) == 0; };
  if (const char* env = std::getenv("ARCHCOLLAGE_IMPORT_WORKER")) {
    if (!*env) return std::nullopt;
    return runnable(env) ? std::optional<fs::path>(env) : std::nullopt;
  }
#ifdef ARCHCOLLAGE_IMPORT_WORKER_BUILT
  if (runnable(ARCHCOLLAGE_IMPORT_WORKER_BUILT)) return fs::path(ARCHCOLLAGE_IMPORT_WORKER_BUILT);
#endif
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path beside = self.parent_path() / "archcollage-import-worker";
    if (runnable(beside)) return beside;
  }
  return std::nullopt;
}

}  // namespace detail

namespace {

// Model files from this size on are imported with huge pages (spawn_worker).
constexpr std::uintmax_t kHugePagesFrom = 2u << 20;

// Which worker a file gets. Forking costs a copy of the caller's page tables
// and, in the child, copy-on-write faults on the caller's freed heap; a fresh
// worker program costs its start (a few ms) and first touches of its pages,
// which huge pages make cheap. Measured in the benchmark binary: below about
// 2 MB the fork is faster (a 40 KB GLB 8-13 ms against 12-18 ms), above it
// the fresh program (the 100k-face OBJ 692 -> 213 ms).
// ARCHCOLLAGE_IMPORT_SPAWN_FROM (bytes) moves the line; 0 spawns always.
bool spawns_worker(const fs::path& path) {
  std::uintmax_t from = 2u << 20;
  if (const char* env = std::getenv("ARCHCOLLAGE_IMPORT_SPAWN_FROM"); env && *env) from = std::strtoull(env, nullptr, 10);
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  return !ec && size >= from;
}

// Starts the worker executable with the pipe's write end as its standard
// output and /dev/null as its input. Returns its pid, or -1 with `err` set.
pid_t spawn_worker(const fs::path& worker, int write_fd, const fs::path& path, const ImportOptions& options,
                   std::uint64_t memory, int& err) {
  char tolerance[64];
  std::snprintf(tolerance, sizeof tolerance, "%.17g", options.weld_tolerance);
  const ImportLimits& l = options.limits;
  std::vector<std::string> args = {worker.string(),
                                   path.string(),
                                   tolerance,
                                   std::to_string(l.max_node_depth),
                                   std::to_string(l.max_instances),
                                   std::to_string(l.max_faces),
                                   std::to_string(l.max_texture_pixels),
                                   std::to_string(memory)};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string& program = args.front();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, write_fd, 1);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  // A large model's worker keeps its heap on transparent huge pages: a fresh
  // process faults in every page it touches, and on this project's VM a
  // fault costs ~14 µs; 2 MB pages cut that by up to 512x (measured: the
  // 100k-face OBJ 692 -> 213 ms). Zeroing a 2 MB page costs more than a small
  // import saves, so files under kHugePagesFrom keep 4 KB pages. The memory
  // goes when the worker exits, so the larger pages cost nothing that lasts.
  std::error_code ec;
  const bool huge_pages = fs::file_size(path, ec) >= kHugePagesFrom && !ec;
  std::vector<std::string> env_text;
  bool tunables = !huge_pages;
  for (char** e = environ; e && *e; ++e) {
    std::string entry = *e;
    if (huge_pages && entry.starts_with("GLIBC_TUNABLES=")) {
      entry += entry.size() > 15 ? ":glibc.malloc.hugetlb=1" : "glibc.malloc.hugetlb=1";
      tunables = true;
    }
    env_text.push_back(std::move(entry));
  }
  if (!tunables) env_text.emplace_back("GLIBC_TUNABLES=glibc.malloc.hugetlb=1");
  std::vector<char*> envp;
  for (std::string& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = -1;
  err = ::posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  return err == 0 ? pid : -1;
}

std::string reader_name(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::toupper(c)); });
  if (ext == ".DAE") return "COLLADA reader";
  if (ext == ".GLTF" || ext == ".GLB") return "glTF reader";
  if (ext.size() > 1) return ext.substr(1) + " reader";
  return "model reader";
}

std::uint64_t default_memory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || page <= 0) return 0;
  return std::uint64_t(pages) * std::uint64_t(page) / 4 * 3;
}

}  // namespace

ImportedModel import_mesh_isolated(const fs::path& path, const ImportOptions& options, const IsolationLimits& limits) {
  // What import_mesh checks first (missing, a folder, empty) needs no worker.
  std::error_code ec;
  if (!fs::exists(path, ec)) return import_mesh(path, options);  // its own clear error
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw MeshIoError(path, std::string("cannot start the import: ") + std::strerror(errno));
  const std::uint64_t memory = limits.memory_bytes ? limits.memory_bytes : default_memory();
  pid_t pid = -1;
  int err = 0;
  if (const auto worker = spawns_worker(path) ? detail::import_worker_executable() : std::nullopt) {
    pid = spawn_worker(*worker, fds[1], path, options, memory, err);
  } else {
    pid = ::fork();
    err = errno;
    if (pid == 0) {
      ::close(fds[0]);
      detail::serve_import(fds[1], path, options, memory);
    }
  }
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw MeshIoError(path, std::string("cannot start the import: ") + std::strerror(err));
  }
  ::close(fds[1]);

  // Read everything the worker sends, until it closes the pipe or the time is up.
  std::vector<std::uint8_t> bytes;
  const auto deadline = std::chrono::steady_clock::now() + limits.time;
  bool timed_out = false;
  std::uint8_t buffer[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, int(std::min<long long>(left.count(), 1000)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) continue;
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    bytes.insert(bytes.end(), buffer, buffer + n);
  }
  ::close(fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out)
    throw MeshIoError(path, "the " + reader_name(path) + " gave up: it had not finished after " +
                                std::to_string(limits.time.count() / 1000) +
                                " s (the file is probably damaged; nothing was read)");
  if (WIFSIGNALED(status))
    throw MeshIoError(path, "the " + reader_name(path) + " crashed on it (" + strsignal(WTERMSIG(status)) +
                                "): the file is damaged or uses something the reader mishandles; nothing was read");
  try {
    In in{bytes};
    const auto kind = in.get<std::uint8_t>();
    if (kind == kOk) return decode_model(in);
    const std::string what = in.get_string();
    if (kind == kMeshIoError) throw MeshIoError(path, what);
    throw MeshIoError(path, "import failed: " + what);
  } catch (const MeshIoError&) {
    throw;
  } catch (const std::exception&) {
    // Ended without a whole result: a crash caught by a handler of its own
    // (AddressSanitizer's, in a sanitizer build) or memory ran out mid-way.
    throw MeshIoError(path, "the " + reader_name(path) +
                                " crashed or ran out of memory on it (it ended without a result): the file is "
                                "damaged or too large; nothing was read");
  }
}

}  // namespace tools
