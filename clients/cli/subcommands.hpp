// The subcommands of `swingfree`. Adding one: a line in SWINGFREE_SUBCOMMANDS, its
// `<name>_command.cpp` defining `int run_<name>(std::span<const std::string> args)`, and that file
// in CMakeLists.txt. A run function returns the exit code (0 ok); it throws api::InputError for
// bad input (exit 2) and anything else for an internal failure (exit 1).
#pragma once

#include <span>
#include <string>

// X(name, one-line summary)
#define SWINGFREE_SUBCOMMANDS(X) \
  X(simulate, "simulate a crane run from joint-rate commands or a bang-coast-bang spec") \
  X(optimize, "optimize a swing-free maneuver from a request JSON file")                 \
  X(reproduce, "reproduce the seed paper's experiment (Tables 4-7, Figs 5-8, report)")  \
  X(request, "submit an optimization request to a swingfree-server (remote)")            \
  X(job, "show or cancel a job of a swingfree-server (remote)")                         \
  X(precompute, "compute a grid of maneuvers into a maneuver database (offline)")    \
  X(merge, "union maneuver databases (precompute shards) into one")                  \
  X(diagnose, "find where measured runs depart from a model, which effect causes it")

namespace swingfree::cli {

#define SWINGFREE_DECLARE_SUBCOMMAND(name, summary) \
  int run_##name(std::span<const std::string> args);
SWINGFREE_SUBCOMMANDS(SWINGFREE_DECLARE_SUBCOMMAND)
#undef SWINGFREE_DECLARE_SUBCOMMAND

}  // namespace swingfree::cli
