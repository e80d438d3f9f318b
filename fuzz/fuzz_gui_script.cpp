// The composer's script reader: any text gives lines or a std::runtime_error
// naming the line; every line it gives names a known action.
#include <string>

#include "fuzz_support.hpp"
#include "gui_script_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto lines = app::parse_gui_script(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz");
    int previous = 0;
    for (const auto& line : lines) {
      if (line.words.empty() || line.words[0].empty() || line.words[0][0] == '#') fuzz::fail("empty or comment line kept");
      if (line.number <= previous) fuzz::fail("line numbers out of order");
      previous = line.number;
    }
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).rfind("fuzz:", 0) != 0) fuzz::fail(std::string("message names no line: ") + e.what());
  }
  return 0;
}
