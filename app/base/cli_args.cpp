#include "cli_args.hpp"

#include "tools/model_units.hpp"

#include <iostream>

#include <charconv>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace app {

namespace {

const OptionSpec* find_option(const CommandSpec& spec, const std::string& name) {
  for (const OptionSpec& o : spec.options)
    if (o.name == name) return &o;
  return nullptr;
}

}  // namespace

ParsedArgs::ParsedArgs(const CommandSpec& spec, std::span<const std::string> args) : spec_(spec) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      help_ = true;
      return;
    }
    if (a.size() > 2 && a.rfind("--", 0) == 0) {
      std::string name = a.substr(2);
      std::optional<std::string> inline_value;
      if (auto eq = name.find('='); eq != std::string::npos) {
        inline_value = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      const OptionSpec* o = find_option(spec, name);
      if (!o) throw UsageError("unknown option --" + name + " for '" + spec.name + "'");
      if (!o->repeatable && flag(name)) throw UsageError("option --" + name + " given twice");
      if (o->value_name.empty()) {
        if (inline_value) throw UsageError("option --" + name + " takes no value");
        given_.emplace_back(name, "");
      } else if (inline_value) {
        given_.emplace_back(name, *inline_value);
      } else {
        if (i + 1 >= args.size()) throw UsageError("option --" + name + " needs a value (" + o->value_name + ")");
        given_.emplace_back(name, args[++i]);
      }
    } else if (a.size() > 1 && a[0] == '-' && !std::isdigit(static_cast<unsigned char>(a[1])) && a[1] != '.') {
      throw UsageError("unknown option " + a + " for '" + spec.name + "'");
    } else {
      positionals_.push_back(a);
    }
  }
  if (positionals_.size() < spec.min_positionals)
    throw UsageError("'" + spec.name + "' needs " + spec.usage.substr(0, spec.usage.find(' ')) + " (usage: archcollage " +
                     spec.name + " " + spec.usage + ")");
  if (positionals_.size() > spec.max_positionals)
    throw UsageError("unexpected argument '" + positionals_[spec.max_positionals] + "' for '" + spec.name + "'");
}

bool ParsedArgs::flag(const std::string& name) const {
  for (const auto& [n, v] : given_)
    if (n == name) return true;
  return false;
}

std::optional<std::string> ParsedArgs::value(const std::string& name) const {
  for (const auto& [n, v] : given_)
    if (n == name) return v;
  return std::nullopt;
}

std::vector<std::string> ParsedArgs::values(const std::string& name) const {
  std::vector<std::string> out;
  for (const auto& [n, v] : given_)
    if (n == name) out.push_back(v);
  return out;
}

std::string help_text(const CommandSpec& spec) {
  std::ostringstream s;
  s << "usage: archcollage " << spec.name << " " << spec.usage << "\n\n" << spec.description << "\n";
  if (!spec.options.empty()) {
    s << "\noptions:\n";
    for (const OptionSpec& o : spec.options) {
      std::string left = "  --" + o.name + (o.value_name.empty() ? "" : " " + o.value_name);
      if (left.size() < 28) left.resize(28, ' ');
      else left += "\n" + std::string(28, ' ');
      s << left << o.help << (o.repeatable ? " (repeatable)" : "") << "\n";
    }
  }
  s << "  --help                    show this help\n";
  return s.str();
}

double parse_number(const std::string& option, const std::string& text) {
  double v = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last || !std::isfinite(v))
    throw UsageError(option + ": '" + text + "' is not a finite number");
  return v;
}

int parse_int(const std::string& option, const std::string& text, int min, int max) {
  int v = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || v < min || v > max)
    throw UsageError(option + ": '" + text + "' is not a whole number in [" + std::to_string(min) + ", " +
                     std::to_string(max) + "]");
  return v;
}

std::vector<double> parse_numbers(const std::string& option, const std::string& text, std::size_t n) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    out.push_back(parse_number(option, text.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (out.size() != n)
    throw UsageError(option + ": expected " + std::to_string(n) + " comma-separated numbers, got '" + text + "'");
  return out;
}

std::array<int, 2> parse_size(const std::string& what, const std::string& text) {
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos) throw UsageError(what + ": expected WxH, e.g. 1280x720, got '" + text + "'");
  return {parse_int(what, text.substr(0, x), 1, 16384), parse_int(what, text.substr(x + 1), 1, 16384)};
}

void print_refused_files(const std::filesystem::path& model, const std::vector<std::string>& refused) {
  for (const std::string& r : refused) std::cerr << "note: " << model.string() << ": not read: " << r << "\n";
}

void print_notes(const std::vector<std::string>& notes) {
  for (std::size_t k = 0; k < notes.size() && k < 5; ++k) std::cerr << "note: " << notes[k] << "\n";
  if (notes.size() > 5) std::cerr << "note: and " << notes.size() - 5 << " more like these\n";
}

std::string metres_text(double metres) {
  std::ostringstream out;
  if (metres >= 1e5 || (metres > 0.0 && metres < 1e-3))
    out << std::setprecision(2);  // 1.3e+03 km is no building's size anyway
  else if (metres >= 100.0)
    out << std::fixed << std::setprecision(0);
  else if (metres >= 1.0)
    out << std::fixed << std::setprecision(1);
  else
    out << std::setprecision(2);
  out << metres << " m";
  return out.str();
}

std::string unit_phrase(double metres_per_unit) {
  const std::string d = tools::describe_unit(metres_per_unit);
  return d.starts_with("1 unit") ? "units of " + metres_text(metres_per_unit) : "the " + d;
}

}  // namespace app
