// Command-line parsing shared by every subcommand.
//
// Each subcommand declares its options up front (name, whether it takes a
// value, help text); parsing then rejects anything undeclared, so a typo is
// an error the user sees rather than an option silently ignored.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace app {

/// A mistake in how the program was called: printed with a pointer to --help, exit code 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct OptionSpec {
  std::string name;          ///< without the leading dashes, e.g. "out"
  std::string value_name;    ///< empty for a flag, e.g. "FILE"
  std::string help;
  bool repeatable = false;
};

struct CommandSpec {
  std::string name;          ///< e.g. "render"
  std::string usage;         ///< e.g. "MODEL --out FILE.png [options]"
  std::string summary;       ///< one line for the top-level help
  std::string description;   ///< shown by `archcollage NAME --help`
  std::vector<OptionSpec> options;
  std::size_t min_positionals = 0;
  std::size_t max_positionals = 0;
};

class ParsedArgs {
 public:
  ParsedArgs(const CommandSpec& spec, std::span<const std::string> args);

  /// True when --help was given; the caller prints help_text() and exits 0.
  [[nodiscard]] bool help() const { return help_; }
  [[nodiscard]] bool flag(const std::string& name) const;
  [[nodiscard]] std::optional<std::string> value(const std::string& name) const;
  [[nodiscard]] std::vector<std::string> values(const std::string& name) const;
  [[nodiscard]] const std::vector<std::string>& positionals() const { return positionals_; }

 private:
  const CommandSpec& spec_;
  bool help_ = false;
  std::vector<std::pair<std::string, std::string>> given_;  // (name, value or "")
  std::vector<std::string> positionals_;
};

[[nodiscard]] std::string help_text(const CommandSpec& spec);

/// Prints "note: ..." lines to stderr, at most five and then how many more:
/// a model with dozens of missing textures should not bury the output.
void print_notes(const std::vector<std::string>& notes);
/// The files a model named that the importer did not read (outside its
/// folder, not regular, too large, no image), as notes naming the model.
void print_refused_files(const std::filesystem::path& model, const std::vector<std::string>& refused);

/// A length for people: "4017 m", "40.2 m", "0.55 m".
[[nodiscard]] std::string metres_text(double metres);
/// A model's unit in a sentence: "the centimetre", or "units of 10.0 m".
[[nodiscard]] std::string unit_phrase(double metres_per_unit);

// Value parsers: each throws UsageError starting with `what` (the option as
// typed, "--plane", or the action or argument it is part of) and saying what
// was expected.
[[nodiscard]] double parse_number(const std::string& what, const std::string& text);
[[nodiscard]] int parse_int(const std::string& what, const std::string& text, int min, int max);
/// "a,b,c,..." with exactly n finite numbers.
[[nodiscard]] std::vector<double> parse_numbers(const std::string& what, const std::string& text, std::size_t n);
/// "WxH", each in [1, 16384].
[[nodiscard]] std::array<int, 2> parse_size(const std::string& what, const std::string& text);

}  // namespace app
