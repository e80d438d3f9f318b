// Cut planes as users write them: the input is tried as a cut file (JSON)
// and as a --plane argument. Either gives planes that pass check_cut_plane
// or the documented error (std::runtime_error / UsageError naming the file
// or option).
#include <string>

#include "cli_args.hpp"
#include "cut_spec.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = fuzz::write_input(data, size, "cuts.json");
  try {
    for (const auto& plane : app::read_cut_file(path)) app::check_cut_plane(plane, "read back");
  } catch (const app::UsageError& e) {
    if (std::string(e.what()).starts_with("read back")) fuzz::fail(std::string("accepted a bad plane: ") + e.what());
  } catch (const std::runtime_error&) {
  }
  try {
    app::check_cut_plane(app::parse_cut_argument("plane", std::string(reinterpret_cast<const char*>(data), size)),
                         "read back");
  } catch (const app::UsageError& e) {
    if (std::string(e.what()).starts_with("read back")) fuzz::fail(std::string("accepted a bad plane: ") + e.what());
  }
  return 0;
}
