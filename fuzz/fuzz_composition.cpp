// The composition loader (File > Open, render/info/compose --from): any file
// loads or gives a CompositionError (or a FileError from reading it); a
// composition it loads passes the forest check and survives a round trip
// through its JSON form.
#include "composition.hpp"
#include "fuzz_support.hpp"
#include "tools/atomic_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto path = fuzz::write_input(data, size, "input.archcollage");
  app::Composition doc;
  try {
    doc = app::load_composition(path);
  } catch (const app::CompositionError&) {
    return 0;
  } catch (const tools::FileError&) {
    return 0;
  }
  try {
    app::check_forest(doc.state());
    (void)app::composition_from_json(app::composition_to_json(doc));
  } catch (const std::exception& e) {
    fuzz::fail(std::string("a loaded composition does not round-trip: ") + e.what());
  }
  return 0;
}
