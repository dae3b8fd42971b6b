#pragma once
/// @file
/// How a command of `aerocosim` is made: a registerXCommands(app, commands) function adds its
/// CLI11 subcommand with its options (kept alive by the run function it returns) and says what
/// runs it once the command line is parsed. tools/cli/main.cpp only lists those functions, parses
/// and runs the one given, with one mapping of what escapes a command to an exit code.

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace aerocosim {

struct Command {
  CLI::App* app = nullptr;   ///< the subcommand (a leaf: what was typed last)
  std::function<int()> run;  ///< returns the exit code
  /// The exit codes when run throws: std::invalid_argument (bad input), anything else (the
  /// input was good but the work failed; 2 where any failure means bad input, as for `diff`).
  int bad_input_exit = 2;
  int failure_exit = 1;
};

using Commands = std::vector<Command>;

/// `aerocosim A B` for a Command's app: its name with its parents' (for messages).
std::string commandPath(const CLI::App& app);

/// Runs the command: its exit code, or the mapping above for an exception (said on stderr,
/// after the command's path).
int runCommandGuarded(const Command& command);

}  // namespace aerocosim
