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
const CommandSpec& render_spec();
int run_render(const ParsedArgs& args);
const CommandSpec& gui_spec();
int run_gui(const ParsedArgs& args);
const CommandSpec& view_spec();
int run_view(const ParsedArgs& args);
const CommandSpec& library_add_spec();
int run_library_add(const ParsedArgs& args);
const CommandSpec& library_list_spec();
int run_library_list(const ParsedArgs& args);
const CommandSpec& library_show_spec();
int run_library_show(const ParsedArgs& args);
const CommandSpec& library_remove_spec();
int run_library_remove(const ParsedArgs& args);
const CommandSpec& library_export_spec();
int run_library_export(const ParsedArgs& args);
const CommandSpec& library_relabel_spec();
int run_library_relabel(const ParsedArgs& args);
const CommandSpec& library_build_builtin_spec();
int run_library_build_builtin(const ParsedArgs& args);
const CommandSpec& snap_spec();
int run_snap(const ParsedArgs& args);
const CommandSpec& compose_spec();
int run_compose(const ParsedArgs& args);
const CommandSpec& deform_spec();
int run_deform(const ParsedArgs& args);
const CommandSpec& cut_spec();
int run_cut(const ParsedArgs& args);
const CommandSpec& collage_spec();
int run_collage(const ParsedArgs& args);

}  // namespace app
