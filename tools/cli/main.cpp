/// @file
/// aerocosim: the command line. Each command registers itself (tools/cli/command.h); this file
/// lists them, parses, turns a refused command line into a hint, and runs the command given.
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

#include <CLI/CLI.hpp>

#include "cosim/provenance.h"
#include "cosim/verbosity.h"
#include "tools/analysis/analysis_commands.h"
#include "tools/animate/animate_command.h"
#include "tools/bench/bench_command.h"
#include "tools/cli/cli_util.h"
#include "tools/cli/command.h"
#include "tools/cli/help_formatter.h"
#include "tools/cli/vehicle_commands.h"
#include "tools/live/live_commands.h"
#include "tools/report/report_command.h"
#include "tools/reproduce/reproduce_command.h"
#include "tools/run/run_commands.h"
#include "tools/sweep/sweep_command.h"
#include "vehicles/builtin_vehicle_commands.h"
#include "vehicles/builtin_vehicles.h"

namespace {

using namespace aerocosim;

std::vector<std::string> subcommandNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const auto* sub : app.get_subcommands([](const CLI::App*) { return true; })) names.push_back(sub->get_name());
  return names;
}

/// A command line CLI11 refused: its message, then what was probably meant (a command or an
/// option with a typo), on stderr; exit code 2.
int usageError(const CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
  // Commands: each word names a subcommand of the one before, until one without subcommands.
  const CLI::App* node = &app;
  std::string path = "aerocosim";
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') continue;
    const auto names = subcommandNames(*node);
    if (names.empty()) break;
    if (std::find(names.begin(), names.end(), word) == names.end()) {
      if (node->get_require_subcommand_min() == 0) break;  // a positional (sweep SCENARIO, beside sweep collect)
      std::cerr << path << ": '" << word << "' is not a command" << didYouMean(word, names) << "; `" << path
                << " --help` lists them" << std::endl;
      return 2;
    }
    node = node->get_subcommand(word);
    path += " " + word;
  }
  std::cerr << path << ": " << e.what() << std::endl;
  // Options: each --word that the command does not know, with the nearest one it does.
  std::vector<std::string> known;
  for (const auto* opt : node->get_options())
    for (const auto& n : opt->get_lnames()) known.push_back("--" + n);
  for (int i = 1; i < argc; ++i) {
    std::string word = argv[i];
    if (word.rfind("--", 0) != 0 || word.size() == 2) continue;
    word = word.substr(0, word.find('='));
    if (node->get_option_no_throw(word) || app.get_option_no_throw(word)) continue;
    std::cerr << "  " << word << " is not an option of `" << path << "`" << didYouMean(word, known) << std::endl;
  }
  std::cerr << "  `" << path << " --help` says what it takes" << std::endl;
  return 2;
}

/// A command's output that never reached its file (`> full/m.json` on a full disk) is a failure:
/// the last buffer is flushed and the stream closed here, and an error exits 1 naming it.
int withStandardOutputClosed(int code) {
  std::cout.flush();
  const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout) != 0;
  const int err = errno;
  if (std::fclose(stdout) != 0 || failed) {
    std::cerr << "aerocosim: cannot write standard output: " << std::strerror(failed ? err : errno)
              << " (the output is incomplete)" << std::endl;
    return code == 0 ? 1 : code;
  }
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  aerocosim::registerBuiltinVehicles();
  aerocosim::registerBuiltinVehicleCommands();
  CLI::App app{"aerocosim: co-simulation of aerial manipulators over LCM"};
  app.formatter(std::make_shared<aerocosim::HelpFormatter>());  // inherited by every subcommand
  app.require_subcommand(1);
  // -v / -q anywhere on the line: every process of a run says as much (cosim/verbosity.h).
  int verbose = 0;
  bool quiet = false;
  app.add_flag("-v,--verbose", verbose, "say more on stderr, in every process of a run (twice: trace)");
  app.add_flag("-q", quiet,
               "only errors and warnings, in every process of a run (a run's summary is left to summary.json)");
  app.fallthrough();
  app.set_version_flag("--version", "aerocosim " + versionLine(),
                       "print the version, git revision and build, then exit");

  Commands commands;
  registerRunCommands(app, commands, argc, argv);
  registerAnalysisCommands(app, commands);
  registerReportCommand(app, commands);
  registerAnimateCommand(app, commands);
  registerReproduceCommand(app, commands);
  registerSweepCommands(app, commands);
  registerVehicleHookCommands(app, commands);
  registerBenchCommand(app, commands);
  registerLiveCommands(app, commands);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return usageError(app, e, argc, argv);
  }
  setVerbosity(verbose, quiet);
  // The command typed last: parsed, with no parsed subcommand of its own (`sweep collect`, not `sweep`).
  int code = 0;
  for (const auto& c : commands)
    if (c.app->parsed() && c.app->get_subcommands().empty()) {
      code = runCommandGuarded(c);
      break;
    }
  return withStandardOutputClosed(code);
}
