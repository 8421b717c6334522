// `swingfree`: dispatches to the subcommand named by the first argument. Exit codes: 0 ok,
// 2 bad input or usage (message on stderr naming the option, field or line), 1 internal error.
#include <array>
#include <exception>
#include <iostream>
#include <span>
#include <string>
#include <vector>

#include "subcommands.hpp"
#include "swingfree/api/input_error.hpp"

namespace {

struct Subcommand {
  const char* name;
  const char* summary;
  int (*run)(std::span<const std::string> args);
};

#define SWINGFREE_TABLE_ENTRY(name, summary) Subcommand{#name, summary, swingfree::cli::run_##name},
constexpr std::array kSubcommands = {SWINGFREE_SUBCOMMANDS(SWINGFREE_TABLE_ENTRY)};
#undef SWINGFREE_TABLE_ENTRY

void print_usage(std::ostream& out) {
  out << "Usage: swingfree <command> [options]\n\n"
         "Swing-free boom-crane maneuvers: simulation, optimization and the maneuver service.\n\n"
         "Commands:\n";
  for (const Subcommand& c : kSubcommands) {
    std::string name = c.name;
    name.resize(14, ' ');
    out << "  " << name << c.summary << "\n";
  }
  out << "\n'swingfree <command> --help' describes a command's options.\n";
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    print_usage(std::cerr);
    return 2;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_usage(std::cout);
    return 0;
  }
  for (const Subcommand& c : kSubcommands) {
    if (args[0] != c.name) continue;
    try {
      return c.run(std::span<const std::string>(args).subspan(1));
    } catch (const swingfree::api::InputError& e) {
      std::cerr << "swingfree " << c.name << ": error: " << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "swingfree " << c.name << ": internal error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "swingfree: unknown command '" << args[0] << "'\n\n";
  print_usage(std::cerr);
  return 2;
}
