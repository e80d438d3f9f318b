// The subcommands of `archcollage`. Each has a spec (for parsing and --help)
// and a run function taking the arguments after the subcommand name.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "cli_args.hpp"

namespace app {

struct Subcommand {
  const CommandSpec& (*spec)();
  int (*run)(const ParsedArgs& args);
};

/// Every subcommand, in the order --help lists them.
const std::vector<Subcommand>& subcommands();

/// Runs `archcollage ARGS...`: dispatch, --help, and the error policy (usage
/// errors exit 2, every other failure exits 1 with one line on stderr).
int run_cli(std::span<const std::string> args);

// One per cmd_*.cpp.
const CommandSpec& info_spec();
int run_info(const ParsedArgs& args);

}  // namespace app
