// Runs the archcollage executable the way a user does, with Vulkan
// validation on and a private library, and captures what it prints.
#pragma once

#include <filesystem>
#include <string>

namespace clitest {

struct RunResult {
  int exit_code = -1;
  std::string out, err;
};

/// Runs `archcollage ARGS` (ARGS is a shell-quoted string) with
/// ARCHCOLLAGE_VALIDATION=1 and ARCHCOLLAGE_LIBRARY pointing into `scratch`.
RunResult run(const std::string& args, const std::filesystem::path& scratch);

/// Single-quotes a path for the shell.
std::string quote(const std::filesystem::path& p);

/// Writes `path`: an OBJ (a format without units) of a box sx by sy by sz
/// from the origin, six quads facing out. Returns the path.
std::filesystem::path write_box_obj(const std::filesystem::path& path, double sx, double sy, double sz);

/// Writes box.obj in `dir`: a unit box with a material textured from
/// box.png, one colour throughout (as a model textured from a file is), so
/// that a view or thumbnail showing that colour shows the texture.
/// Returns the OBJ's path.
std::filesystem::path write_textured_box(const std::filesystem::path& dir, unsigned char r, unsigned char g,
                                         unsigned char b);
/// The same box as box.gltf with its texture embedded in the file (a data
/// URI, which materials name "*0"), as glTF and FBX downloads often have it.
std::filesystem::path write_embedded_texture_box(const std::filesystem::path& dir, unsigned char r, unsigned char g,
                                                 unsigned char b);

}  // namespace clitest
