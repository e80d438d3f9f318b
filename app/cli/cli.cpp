#include <iostream>

#include "commands.hpp"

namespace app {

const std::vector<Subcommand>& subcommands() {
  static const std::vector<Subcommand> all = {
      {gui_spec, run_gui},
      {view_spec, run_view},
      {render_spec, run_render},
      {info_spec, run_info},
      {cut_spec, run_cut},
      {snap_spec, run_snap},
      {compose_spec, run_compose},
      {deform_spec, run_deform},
      {collage_spec, run_collage},
      {library_add_spec, run_library_add},
      {library_list_spec, run_library_list},
      {library_show_spec, run_library_show},
      {library_relabel_spec, run_library_relabel},
      {library_remove_spec, run_library_remove},
      {library_export_spec, run_library_export},
      {library_build_builtin_spec, run_library_build_builtin},
  };
  return all;
}

namespace {

void print_overview(std::ostream& out) {
  out << "archcollage - rapid architecture prototyping by 3D collage\n\n"
         "usage: archcollage COMMAND [options]\n"
         "       archcollage              open the composer window\n\n"
         "commands:\n";
  for (const Subcommand& c : subcommands()) {
    std::string name = "  " + c.spec().name;
    name.resize(24, ' ');
    out << name << c.spec().summary << "\n";
  }
  out << "\nRun 'archcollage COMMAND --help' for the options of one command.\n";
}

}  // namespace

int run_cli(std::span<const std::string> args) {
  if (!args.empty() && (args[0] == "--help" || args[0] == "-h" || args[0] == "help")) {
    print_overview(std::cout);
    return 0;
  }
  // Two-word commands ("library add") are looked up by both words.
  std::string name = args.empty() ? std::string("gui") : args[0];
  std::size_t skip = 1;
  if (name == "library" && args.size() > 1 && args[1].rfind("-", 0) != 0) {
    name += " " + args[1];
    skip = 2;
  }
  const Subcommand* command = nullptr;
  for (const Subcommand& c : subcommands())
    if (c.spec().name == name) command = &c;
  if (!command) {
    std::cerr << "archcollage: unknown command '" << name << "'\n\n";
    print_overview(std::cerr);
    return 2;
  }
  const CommandSpec& spec = command->spec();
  try {
    const ParsedArgs parsed(spec, args.size() < skip ? args : args.subspan(skip));
    if (parsed.help()) {
      std::cout << help_text(spec);
      return 0;
    }
    return command->run(parsed);
  } catch (const UsageError& e) {
    std::cerr << "archcollage " << spec.name << ": " << e.what() << "\n"
              << "Run 'archcollage " << spec.name << " --help' for usage.\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "archcollage " << spec.name << ": error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace app
