// Assimp's file access, routed through the project's rules.
//
// Reading: a model names other files (OBJ's mtllib, glTF's buffer URIs,
// COLLADA's images) and Assimp opens whatever it is told. ConfinedReadIo
// opens only regular files inside the model's folder, of a bounded size, so
// a model can neither read /etc/passwd into its vertices nor hang on a FIFO
// nor read /dev/zero until memory runs out.
//
// Writing: Assimp's exporters ignore failed writes (a full disk gives a
// truncated file and success). CheckedWriteIo creates files only inside the
// folder it is given, never over an existing one, and remembers the first
// failed write so the export can be refused.
#pragma once

#include <assimp/IOSystem.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace tools {

class ConfinedReadIo : public Assimp::IOSystem {
 public:
  ConfinedReadIo(std::filesystem::path folder, std::uint64_t max_bytes);
  bool Exists(const char* file) const override;
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode) override;
  void Close(Assimp::IOStream* stream) override;
  /// The first file refused (and why), for the error the import reports.
  [[nodiscard]] const std::string& refused() const { return refused_; }

 private:
  std::filesystem::path folder_;
  std::uint64_t max_bytes_;
  std::string refused_;
};

class CheckedWriteIo : public Assimp::IOSystem {
 public:
  explicit CheckedWriteIo(std::filesystem::path folder);
  bool Exists(const char* file) const override;
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode) override;
  void Close(Assimp::IOStream* stream) override;
  /// Empty when every write and close succeeded, else what failed first.
  [[nodiscard]] const std::string& failure() const { return *failure_; }

 private:
  std::filesystem::path folder_;
  std::shared_ptr<std::string> failure_;
};

}  // namespace tools
