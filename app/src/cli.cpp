#include <iostream>

#include "commands.hpp"

namespace app {

const std::vector<Subcommand>& subcommands() {
  static const std::vector<Subcommand> all = {
      {info_spec, run_info},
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
    name.resize(14, ' ');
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
  const std::string name = args.empty() ? std::string("gui") : args[0];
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
    const ParsedArgs parsed(spec, args.empty() ? args : args.subspan(1));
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
