#include "assimp_io.hpp"

#include <assimp/IOStream.hpp>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "open_beneath.hpp"
#include "tools/atomic_file.hpp"

namespace tools {

namespace fs = std::filesystem;

namespace {

fs::path absolute_of(const char* file) {
  std::error_code ec;
  return fs::absolute(fs::path(file), ec).lexically_normal();
}

class ReadStream : public Assimp::IOStream {
 public:
  explicit ReadStream(int fd) : fd_(fd) {
    struct stat st {};
    size_ = ::fstat(fd_, &st) == 0 ? std::size_t(st.st_size) : 0;
  }
  ~ReadStream() override { ::close(fd_); }
  size_t Read(void* buffer, size_t size, size_t count) override {
    if (size == 0 || count == 0) return 0;
    const size_t wanted = size * count;
    if (wanted / size != count) return 0;
    size_t done = 0;
    while (done < wanted) {
      const ssize_t n = ::pread(fd_, static_cast<char*>(buffer) + done, wanted - done, off_t(pos_ + done));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      done += size_t(n);
    }
    pos_ += done;
    return done / size;
  }
  size_t Write(const void*, size_t, size_t) override { return 0; }
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    size_t target = 0;
    switch (origin) {
      case aiOrigin_SET: target = offset; break;
      case aiOrigin_CUR: target = pos_ + offset; break;
      case aiOrigin_END: target = size_ - offset; break;
      default: return aiReturn_FAILURE;
    }
    if (target > size_) return aiReturn_FAILURE;
    pos_ = target;
    return aiReturn_SUCCESS;
  }
  size_t Tell() const override { return pos_; }
  size_t FileSize() const override { return size_; }
  void Flush() override {}

 private:
  int fd_;
  size_t size_ = 0;
  size_t pos_ = 0;
};

class WriteStream : public Assimp::IOStream {
 public:
  WriteStream(int fd, std::string name, std::shared_ptr<std::string> failure)
      : fd_(fd), name_(std::move(name)), failure_(std::move(failure)) {}
  ~WriteStream() override {
    if (::close(fd_) != 0) fail(errno);
  }
  size_t Read(void*, size_t, size_t) override { return 0; }
  size_t Write(const void* buffer, size_t size, size_t count) override {
    if (size == 0 || count == 0) return 0;
    const size_t wanted = size * count;
    size_t done = 0;
    while (done < wanted) {
      const ssize_t n = ::pwrite(fd_, static_cast<const char*>(buffer) + done, wanted - done, off_t(pos_ + done));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        fail(n < 0 ? errno : ENOSPC);
        break;
      }
      done += size_t(n);
    }
    pos_ += done;
    size_ = std::max(size_, pos_);
    return done / size;
  }
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    switch (origin) {
      case aiOrigin_SET: pos_ = offset; break;
      case aiOrigin_CUR: pos_ += offset; break;
      case aiOrigin_END: pos_ = size_ - offset; break;
      default: return aiReturn_FAILURE;
    }
    return aiReturn_SUCCESS;
  }
  size_t Tell() const override { return pos_; }
  size_t FileSize() const override { return size_; }
  void Flush() override {}

 private:
  void fail(int err) {
    if (failure_->empty()) *failure_ = "writing " + name_ + " failed: " + std::strerror(err);
  }
  int fd_;
  std::string name_;
  std::shared_ptr<std::string> failure_;
  size_t pos_ = 0;
  size_t size_ = 0;
};

}  // namespace

ConfinedReadIo::ConfinedReadIo(fs::path folder, std::uint64_t max_bytes)
    : folder_(std::move(folder)), max_bytes_(max_bytes) {}

bool ConfinedReadIo::Exists(const char* file) const {
  try {
    ::close(open_regular_file_beneath(folder_, absolute_of(file), max_bytes_));
    return true;
  } catch (const FileError&) {
    return false;
  }
}

Assimp::IOStream* ConfinedReadIo::Open(const char* file, const char* mode) {
  if (!mode || std::strchr(mode, 'w') || std::strchr(mode, 'a') || std::strchr(mode, '+')) {
    if (refused_.empty()) refused_ = std::string(file) + ": the importer asked to write it; refused";
    return nullptr;
  }
  try {
    return new ReadStream(open_regular_file_beneath(folder_, absolute_of(file), max_bytes_));
  } catch (const FileError& e) {
    // A file that is simply missing is the format reader's to report.
    if (refused_.empty() && std::string(e.what()).find("no such file") == std::string::npos) refused_ = e.what();
    return nullptr;
  }
}

void ConfinedReadIo::Close(Assimp::IOStream* stream) { delete stream; }

CheckedWriteIo::CheckedWriteIo(fs::path folder)
    : folder_(absolute_of(folder.c_str())), failure_(std::make_shared<std::string>()) {}

bool CheckedWriteIo::Exists(const char* file) const {
  struct stat st {};
  return ::lstat(absolute_of(file).c_str(), &st) == 0;
}

Assimp::IOStream* CheckedWriteIo::Open(const char* file, const char* mode) {
  const fs::path path = absolute_of(file);
  if (path.parent_path() != folder_) {
    if (failure_->empty()) *failure_ = "the exporter tried to write " + path.string() + ", outside its folder";
    return nullptr;
  }
  if (!mode || !std::strchr(mode, 'w')) {
    if (failure_->empty()) *failure_ = "the exporter tried to read " + path.string();
    return nullptr;
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (failure_->empty()) *failure_ = "cannot create " + path.filename().string() + ": " + std::strerror(errno);
    return nullptr;
  }
  return new WriteStream(fd, path.filename().string(), failure_);
}

void CheckedWriteIo::Close(Assimp::IOStream* stream) { delete stream; }

}  // namespace tools
