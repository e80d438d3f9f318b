#include "gui_script_reader.hpp"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace app {

namespace {

// Action -> (min, max) argument count.
const std::map<std::string, std::pair<std::size_t, std::size_t>>& actions() {
  static const std::map<std::string, std::pair<std::size_t, std::size_t>> all = {
      {"add", {1, 1}},     {"select", {1, 1}}, {"drag", {3, 3}},       {"release", {0, 0}},
      {"make-master", {0, 1}}, {"swap", {0, 1}}, {"snap", {0, 1}},     {"remove", {0, 1}},
      {"undo", {0, 0}},    {"redo", {0, 0}},   {"mode", {1, 1}},       {"paint", {2, 2}},
      {"deform", {3, 4}},  {"auto-resize", {1, 1}}, {"save", {1, 1}},  {"open", {1, 1}},
      {"export", {1, 1}},  {"screenshot", {1, 1}}, {"frame", {0, 1}},  {"wait", {1, 1}},
      {"quit", {0, 0}},    {"touch", {1, 1}},   {"new", {0, 0}},    {"discard", {1, 1}},  {"await", {1, 1}},
      {"preview", {1, 1}}, {"find", {0, 8}},    {"turn", {2, 2}},      {"scale", {2, 2}},
      {"segment-open", {1, 1}}, {"segment-cut", {2, 8}}, {"segment-add", {1, 1}},
      {"file-panel", {1, 1}}, {"browse", {1, 1}}, {"browse-ok", {0, 0}}, {"key", {1, 2}},
      {"recover", {0, 0}}, {"decline-recovery", {0, 0}},
      {"collage-target", {1, 12}}, {"collage-elements", {1, 4}}, {"collage-param", {2, 2}}, {"collage-run", {0, 0}},
      {"collage-wait", {0, 0}}, {"collage-cancel", {0, 0}}, {"collage-keep", {0, 1}}, {"collage-swap", {1, 2}},
      {"collage-adjust", {0, 1}}, {"collage-navigate", {2, 2}}, {"collage-disregard", {0, 1}}, {"style", {1, 1}},
  };
  return all;
}

}  // namespace

std::vector<ScriptLine> parse_gui_script(std::string_view text, const std::string& name) {
  std::vector<ScriptLine> out;
  std::istringstream lines{std::string(text)};
  std::string line_text;
  for (int n = 1; std::getline(lines, line_text); ++n) {
    std::istringstream words(line_text);
    ScriptLine line{n, {}};
    for (std::string w; words >> w;) line.words.push_back(w);
    if (line.words.empty() || line.words[0][0] == '#') continue;
    const auto it = actions().find(line.words[0]);
    const std::string where = name + ":" + std::to_string(n) + ": ";
    if (it == actions().end()) throw std::runtime_error(where + "unknown action '" + line.words[0] + "'");
    const std::size_t args = line.words.size() - 1;
    if (args < it->second.first || args > it->second.second)
      throw std::runtime_error(where + "wrong number of arguments for '" + line.words[0] + "'");
    out.push_back(std::move(line));
  }
  return out;
}

std::vector<ScriptLine> read_gui_script(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read script " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error("cannot read script " + path.string());
  return parse_gui_script(text.str(), path.string());
}

}  // namespace app
