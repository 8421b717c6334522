// The command-line parser shared by every subcommand: `--name value` and `--name=value` (a value
// may start with '-', so `--start -15,48,1.15` works), flags without a value, `--help`, and help
// text generated from the option table. Usage errors are api::InputError (code invalid_option,
// path = the option), which main turns into exit code 2.
#pragma once

#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace swingfree::cli {

struct OptionSpec {
  std::string name;        // without the leading "--"
  std::string value_name;  // e.g. "SLEW,LUFF,HOIST"; empty for a flag
  std::string help;        // what it means, its unit and its default
  bool required{false};
  // Takes every following argument up to the next one that starts with "--" (at least one),
  // e.g. `--runs r1.csv r2.csv`; read with ParsedArgs::get_list.
  bool multiple{false};
};

struct CommandSpec {
  std::string name;     // the subcommand, e.g. "simulate"
  std::string summary;  // one line
  std::vector<OptionSpec> options;
  std::string details;  // free text after the option list (rules, examples)
  // The name of the arguments that are not options, e.g. "SHARD.db" (read with
  // ParsedArgs::positional); empty: the command takes none.
  std::string positional{};
};

class ParsedArgs {
 public:
  bool help_requested() const { return help_; }
  bool has(std::string_view name) const { return values_.count(std::string(name)) > 0; }
  // The value given for an option, or nullopt.
  std::optional<std::string> get(std::string_view name) const;
  // Every value of a `multiple` option, in order; empty when absent.
  std::vector<std::string> get_list(std::string_view name) const;
  // The arguments that are not options, in order (CommandSpec::positional).
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  friend ParsedArgs parse_args(const CommandSpec& spec, std::span<const std::string> args);
  bool help_{false};
  std::map<std::string, std::string> values_;  // flags map to ""
  std::map<std::string, std::vector<std::string>> lists_;  // values of `multiple` options
  std::vector<std::string> positional_;
};

// Parses the arguments after the subcommand name. With --help, required options may be absent.
ParsedArgs parse_args(const CommandSpec& spec, std::span<const std::string> args);

// "Usage: swingfree <name> [options]", the summary, every option with its help, and details.
std::string help_text(const CommandSpec& spec);

// A finite number from an option value; InputError naming the option otherwise.
double parse_number(std::string_view text, const std::string& option);

// Exactly `count` comma-separated finite numbers.
std::vector<double> parse_number_list(std::string_view text, std::size_t count,
                                      const std::string& option);

}  // namespace swingfree::cli
