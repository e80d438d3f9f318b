#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "test_support.hpp"
#include "tools/atomic_file.hpp"

TEST(AtomicFile, ReplacesContentAndLeavesNoTemporaries) {
  const auto dir = testsupport::scratch_dir("atomic_replace");
  const auto path = dir / "doc.json";
  const std::string first = "first", second = "second version";
  tools::write_file_atomically(path, first);
  tools::write_file_atomically(path, second);
  EXPECT_EQ(tools::read_file(path), second);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
}

TEST(AtomicFile, FailedWriterKeepsTheOldFile) {
  const auto dir = testsupport::scratch_dir("atomic_fail");
  const auto path = dir / "doc.json";
  tools::write_file_atomically(path, std::string("precious"));
  EXPECT_THROW(tools::replace_file_atomically(path,
                                              [](const std::filesystem::path& tmp) {
                                                tools::write_file_atomically(tmp, std::string("half"));
                                                throw std::runtime_error("crashed half way");
                                              }),
               std::runtime_error);
  EXPECT_EQ(tools::read_file(path), "precious");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1) << "temporary file left behind";
}

TEST(AtomicFile, ErrorsNameTheFile) {
  const auto dir = testsupport::scratch_dir("atomic_errors");
  try {
    tools::write_file_atomically(dir / "missing-folder" / "x.json", std::string("x"));
    FAIL();
  } catch (const tools::FileError& e) {
    EXPECT_NE(std::string(e.what()).find("missing-folder"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)tools::read_file(dir / "nope.json"), tools::FileError);
  EXPECT_THROW((void)tools::read_file(dir), tools::FileError);
}

// --- hostile targets and failing disks ---------------------------------------------

#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tools/mesh_io.hpp"

namespace {

std::size_t entries(const std::filesystem::path& dir) {
  return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(dir), {}));
}

// Runs `body` in a child whose files may grow to `limit` bytes at most (what a
// full disk looks like to write()); returns the child's exit code.
int in_child_with_file_limit(rlim_t limit, const std::function<int()>& body) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);  // the failed write returns EFBIG instead of killing the child
    rlimit r{limit, limit};
    ::setrlimit(RLIMIT_FSIZE, &r);
    int code = 99;
    try {
      code = body();
    } catch (...) {
      code = 98;
    }
    ::_exit(code);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(AtomicFile, FullDiskFailsAndKeepsTheOldFile) {
  const auto dir = testsupport::scratch_dir("atomic_full_disk");
  const auto path = dir / "doc.json";
  tools::write_file_atomically(path, std::string("precious"));
  const int code = in_child_with_file_limit(1000, [&] {
    try {
      tools::write_file_atomically(path, std::string(5000, 'x'));
      return 1;  // claimed success
    } catch (const tools::FileError& e) {
      return std::string(e.what()).find("writing failed") != std::string::npos ? 0 : 2;
    }
  });
  EXPECT_EQ(code, 0) << "1: the failed write was reported as success; 2: the error did not say writing failed";
  EXPECT_EQ(tools::read_file(path), "precious");
  EXPECT_EQ(entries(dir), 1u) << "temporary files left behind";
}

TEST(AtomicFile, ExporterWriteErrorsAreReportedAndKeepTheOldFile) {
  const auto dir = testsupport::scratch_dir("atomic_export_full");
  const auto path = dir / "part.obj";
  tools::write_file_atomically(path, std::string("old model"));
  tools::PolygonMesh mesh;
  for (int i = 0; i < 2000; ++i) {
    const double x = i;
    const auto a = mesh.add_vertex({x, 0, 0}), b = mesh.add_vertex({x + 1, 0, 0}), c = mesh.add_vertex({x, 1, 0});
    mesh.add_face({a, b, c});
  }
  const int code = in_child_with_file_limit(4096, [&] {
    try {
      tools::export_mesh(mesh, path);
      return 1;
    } catch (const tools::MeshIoError&) {
      return 0;
    }
  });
  EXPECT_EQ(code, 0) << "Assimp's failed writes were reported as success";
  EXPECT_EQ(tools::read_file(path), "old model");
  EXPECT_EQ(entries(dir), 1u);
}

TEST(AtomicFile, PlantedLinkIsNotFollowed) {
  const auto dir = testsupport::scratch_dir("atomic_link");
  const auto victim = dir / "victim.txt";
  tools::write_file_atomically(victim, std::string("owned by someone else"));
  std::filesystem::create_symlink(victim, dir / "out.json");
  EXPECT_THROW(tools::write_file_atomically(dir / "out.json", std::string("attacker's")), tools::FileError);
  EXPECT_EQ(tools::read_file(victim), "owned by someone else");
  EXPECT_TRUE(std::filesystem::is_symlink(dir / "out.json"));
}

TEST(AtomicFile, DevicesFoldersAndFifosAreNeverReplaced) {
  const auto dir = testsupport::scratch_dir("atomic_special");
  std::filesystem::create_directory(dir / "folder.png");
  ASSERT_EQ(::mkfifo((dir / "fifo.png").c_str(), 0600), 0);
  for (const auto& target : {std::filesystem::path(dir / "folder.png"), std::filesystem::path(dir / "fifo.png")})
    EXPECT_THROW(tools::write_file_atomically(target, std::string("x")), tools::FileError) << target;
  EXPECT_THROW(tools::check_replaceable("/dev/null"), tools::FileError);
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_TRUE(std::filesystem::is_directory(dir / "folder.png"));
}

TEST(AtomicFile, LeftoversOfKilledSavesAreCleanedUp) {
  const auto dir = testsupport::scratch_dir("atomic_leftovers");
  // A pid that has certainly exited: a child we reaped.
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const auto leftover = dir / (".doc.json.archcollage-" + std::to_string(dead) + "-a1B2c3");
  std::filesystem::create_directory(leftover);
  tools::write_file_atomically(leftover / "doc.json", std::string("half written"));
  // One of a save still running (this process) is left alone.
  const auto running = dir / (".other.json.archcollage-" + std::to_string(::getpid()) + "-zzzzzz");
  std::filesystem::create_directory(running);
  tools::write_file_atomically(dir / "doc.json", std::string("new"));
  EXPECT_FALSE(std::filesystem::exists(leftover));
  EXPECT_TRUE(std::filesystem::exists(running));
}

TEST(AtomicFile, SameFileForTwoOutputsIsRefused) {
  const auto dir = testsupport::scratch_dir("atomic_distinct");
  EXPECT_THROW(tools::check_distinct_outputs({dir / "a.obj", dir / "." / "sub" / ".." / "a.obj"}), tools::FileError);
  std::filesystem::create_symlink(dir / "a.obj", dir / "b.obj");
  tools::write_file_atomically(dir / "a.obj", std::string("x"));
  EXPECT_THROW(tools::check_distinct_outputs({dir / "a.obj", dir / "b.obj"}), tools::FileError);
  EXPECT_NO_THROW(tools::check_distinct_outputs({dir / "a.obj", dir / "c.obj"}));
}

#include <fstream>
#include <sstream>

#include "file_set_move.hpp"

namespace {

std::string text_of(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void put_text(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

}  // namespace

// An export is a set (model.obj, model.mtl, a texture): when a rename fails
// part-way, the folder holds the previous set, not new companions beside an
// old model. Every failing position is tried.
TEST(AtomicFile, AFileSetThatFailsPartWayLeavesThePreviousSet) {
  namespace fs = std::filesystem;
  using tools::detail::StagedMove;
  const std::vector<std::string> names = {"tex.png", "model.mtl", "model.obj"};  // companions first, as the writer moves them
  for (std::size_t fail_at = 0; fail_at < names.size(); ++fail_at) {
    SCOPED_TRACE("rename " + std::to_string(fail_at) + " fails");
    const fs::path dir = testsupport::scratch_dir("atomic_file_set_" + std::to_string(fail_at));
    const fs::path staging = dir / ".staging", backups = staging / ".previous";
    fs::create_directories(backups);
    // Before: an older export without a texture.
    put_text(dir / "model.mtl", "old mtl");
    put_text(dir / "model.obj", "old obj");
    std::vector<StagedMove> moves;
    for (const std::string& n : names) {
      put_text(staging / n, "new " + n);
      moves.push_back({staging / n, dir / n});
    }
    int calls = 0;
    auto failing_rename = [&](const fs::path& from, const fs::path& to) {
      if (calls++ == static_cast<int>(fail_at))
        throw fs::filesystem_error("injected", from, to, std::make_error_code(std::errc::io_error));
      fs::rename(from, to);
    };
    EXPECT_THROW(tools::detail::move_file_set(moves, backups, failing_rename), fs::filesystem_error);
    EXPECT_FALSE(fs::exists(dir / "tex.png")) << "a file the old set did not have stayed";
    EXPECT_EQ(text_of(dir / "model.mtl"), "old mtl");
    EXPECT_EQ(text_of(dir / "model.obj"), "old obj");
  }
  // And when nothing fails, the whole new set is in place.
  const fs::path dir = testsupport::scratch_dir("atomic_file_set_ok");
  const fs::path staging = dir / ".staging";
  fs::create_directories(staging / ".previous");
  put_text(dir / "model.obj", "old obj");
  std::vector<StagedMove> moves;
  for (const std::string& n : names) {
    put_text(staging / n, "new " + n);
    moves.push_back({staging / n, dir / n});
  }
  tools::detail::move_file_set(moves, staging / ".previous",
                               [](const fs::path& from, const fs::path& to) { fs::rename(from, to); });
  for (const std::string& n : names) EXPECT_EQ(text_of(dir / n), "new " + n);
}
