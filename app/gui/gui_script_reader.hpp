// Reading a composer script (see gui_script.hpp for the actions): lines into
// words, each line's action and argument count checked. Kept apart from the
// runner so that it needs no window, engine or composer (the fuzz target
// builds it alone).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace app {

struct ScriptLine {
  int number = 0;  ///< in the file, from 1
  std::vector<std::string> words;
};

/// The lines of a script's text; `name` (the file) prefixes every message.
/// \throw std::runtime_error naming the file and line for an unknown action or a wrong argument count.
[[nodiscard]] std::vector<ScriptLine> parse_gui_script(std::string_view text, const std::string& name);

/// parse_gui_script of the file's contents.
/// \throw std::runtime_error also when the file cannot be read.
[[nodiscard]] std::vector<ScriptLine> read_gui_script(const std::filesystem::path& path);

}  // namespace app
