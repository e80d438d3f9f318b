#include "autosave.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>

#include "tools/atomic_file.hpp"

namespace app {

namespace fs = std::filesystem;

namespace {

constexpr const char* kPrefix = "session-";

fs::path recovery_file(const fs::path& folder, pid_t pid) {
  return folder / (kPrefix + std::to_string(pid) + ".archcollage");
}

// The document path travels beside the recovery file, so the composition
// format needs no field for it.
fs::path note_file(const fs::path& recovery) {
  fs::path p = recovery;
  p.replace_extension(".path");
  return p;
}

std::optional<pid_t> pid_of(const fs::path& file) {
  const std::string name = file.filename().string();
  if (!name.starts_with(kPrefix) || file.extension() != ".archcollage") return std::nullopt;
  const std::string digits = file.stem().string().substr(std::string(kPrefix).size());
  if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  try {
    return static_cast<pid_t>(std::stol(digits));
  } catch (...) {
    return std::nullopt;
  }
}

// A killed composer stays a zombie until its parent reaps it: that is gone too.
bool process_alive(pid_t pid) {
  if (pid <= 0 || (::kill(pid, 0) != 0 && errno != EPERM)) return false;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return true;
  const auto close = line.rfind(')');
  return close == std::string::npos || close + 2 >= line.size() || line[close + 2] != 'Z';
}

}  // namespace

AutosavePolicy autosave_policy_from_environment() {
  AutosavePolicy p;
  auto number = [](const char* name) -> long {
    const char* v = std::getenv(name);
    if (!v || !*v) return 0;
    char* end = nullptr;
    const long n = std::strtol(v, &end, 10);
    return end && *end == '\0' && n > 0 ? n : 0;
  };
  if (const long n = number("ARCHCOLLAGE_AUTOSAVE_EDITS")) p.edits = std::size_t(n);
  if (const long s = number("ARCHCOLLAGE_AUTOSAVE_SECONDS")) p.interval = std::chrono::seconds(s);
  return p;
}

fs::path autosave_folder() {
  if (const char* p = std::getenv("ARCHCOLLAGE_AUTOSAVE_DIR"); p && *p) return p;
  if (const char* x = std::getenv("XDG_DATA_HOME"); x && *x) return fs::path(x) / "archcollage" / "autosave";
  if (const char* h = std::getenv("HOME"); h && *h) return fs::path(h) / ".local" / "share" / "archcollage" / "autosave";
  return fs::path("archcollage-autosave");
}

Autosave::Autosave(AutosavePolicy policy, fs::path folder)
    : policy_(policy), folder_(std::move(folder)), file_(recovery_file(folder_, ::getpid())) {}

Autosave::~Autosave() { remove_file(); }

void Autosave::remove_file() {
  std::error_code ec;
  fs::remove(file_, ec);
  fs::remove(note_file(file_), ec);
}

std::optional<std::string> Autosave::tick(const Composition& doc, std::uint64_t revision,
                                          const std::optional<fs::path>& document_path) {
  if (!last_revision_) {
    last_revision_ = revision;
    return std::nullopt;
  }
  if (revision != *last_revision_) {
    last_revision_ = revision;
    ++changes_;
    if (!first_change_) first_change_ = std::chrono::steady_clock::now();
  }
  if (changes_ == 0) return std::nullopt;
  const bool enough_edits = changes_ >= policy_.edits;
  const bool long_enough = first_change_ && std::chrono::steady_clock::now() - *first_change_ >= policy_.interval;
  if (!enough_edits && !long_enough) return std::nullopt;
  return flush(doc, document_path);
}

std::optional<std::string> Autosave::flush(const Composition& doc, const std::optional<fs::path>& document_path) {
  changes_ = 0;
  first_change_.reset();
  try {
    std::error_code ec;
    fs::create_directories(folder_, ec);
    const std::string note = document_path ? fs::absolute(*document_path).string() : std::string();
    tools::write_file_atomically(note_file(file_), std::span<const char>(note.data(), note.size()));
    save_composition(doc, file_);
    ++saves_;
  } catch (const std::exception& e) {
    return std::string("autosave failed (your work is not lost, but is not safe against a crash): ") + e.what();
  }
  return std::nullopt;
}

void Autosave::saved(std::uint64_t revision) {
  last_revision_ = revision;
  changes_ = 0;
  first_change_.reset();
  remove_file();
}

std::vector<RecoverableWork> find_recoverable_work(const fs::path& folder) {
  std::vector<RecoverableWork> out;
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const auto pid = pid_of(it->path());
    if (!pid || process_alive(*pid)) continue;
    try {
      RecoverableWork w;
      w.file = it->path();
      w.saved_at = fs::last_write_time(w.file);
      w.instances = load_composition(w.file).instances().size();
      std::error_code note_ec;
      if (fs::exists(note_file(w.file), note_ec)) {
        const std::string note = tools::read_file(note_file(w.file), 1 << 16);
        if (!note.empty()) w.document = note;
      }
      out.push_back(std::move(w));
    } catch (const std::exception&) {
      // Damaged: not offered, not removed (someone may want to look at it).
    }
  }
  std::sort(out.begin(), out.end(), [](const RecoverableWork& a, const RecoverableWork& b) { return a.saved_at > b.saved_at; });
  return out;
}

Composition load_recovered(const RecoverableWork& work) { return load_composition(work.file); }

void discard_recoverable(const RecoverableWork& work) {
  std::error_code ec;
  fs::remove(work.file, ec);
  fs::remove(note_file(work.file), ec);
}

}  // namespace app
