#include <gtest/gtest.h>

#include <filesystem>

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
