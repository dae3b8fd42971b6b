#include "tools/run/run_commands.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "cosim/process_main.h"
#include "tools/run/launcher.h"
#include "tools/run/rerun_controller.h"
#include "tools/run/scenario_catalog.h"
#include "tools/run/scenario_overrides.h"

namespace aerocosim {
namespace {

void registerRun(CLI::App& app, Commands& commands, int argc, char** argv) {
  struct Options {
    RunOptions run;
    std::string seed_text;
    std::vector<std::string> set_texts;
  };
  auto o = std::make_shared<Options>();
  RunOptions& run = o->run;
  auto* cmd = app.add_subcommand("run", "run a scenario (plant, sensor, controller, logger)");
  cmd->add_option("scenario", run.scenario_path,
                  "scenario YAML, or a scenario's name (e.g. rc_tracking; `aerocosim scenarios` lists them)")
      ->required();
  cmd->add_option("--out", run.out_dir, "run directory (default runs/<name>-seed<seed>)");
  auto* seed_opt =
      cmd->add_option("--seed", o->seed_text, "override the scenario's seed (an integer >= 0; same as --set seed=N)");
  cmd->add_option("--set", o->set_texts,
                  "KEY=VALUE: override a key of the resolved scenario (repeatable; the keys of `sweep --vary`), "
                  "e.g. --set vehicle.params.d1[0]=0.05 --set duration_s=2")
      ->allow_extra_args(false);  // one KEY=VALUE each: a scenario after it stays the scenario
  cmd->add_flag("--inprocess", run.inprocess,
                "all components in one process (direct in-process transport: memq's order, no syscalls)");
  cmd->add_flag("--netns", run.netns, "run in a private network namespace (root)");
  cmd->add_option("--lcm-url", run.lcm_url, "LCM URL of a multi-process run");
  cmd->add_flag(
      "--no-progress", [&run](int64_t) { run.progress = false; }, "no progress line");
  cmd->add_option("--components", run.components,
                  "multi-host: start only these of plant,sensor,controller,logger here (docs/multi_host.md)")
      ->delimiter(',')
      ->allow_extra_args(false);
  cmd->add_option("--run-id", run.run_id, "with --components: the run id every host of the split run uses (> 0)")
      ->check(CLI::PositiveNumber);
  auto* pace_opt =
      cmd->add_option("--pace", run.pace, "lockstep at most this many times real time (1: live, for lcm-spy)")
          ->check(finiteNonNegative());
  auto* realtime_opt = cmd->add_flag("--realtime", run.realtime,
                                     "real time: the plant paced to the wall clock, the others free; late commands "
                                     "held and counted, tick jitter in summary.json (docs/realtime.md)");
  realtime_opt->excludes(pace_opt);
  cmd->add_option("--speed", run.speed, "real time: sim seconds per wall second (default 1)")
      ->check(CLI::PositiveNumber)
      ->needs(realtime_opt);
  cmd->add_option("--rt-priority", run.rt_priority,
                  "real time: the plant under SCHED_FIFO at this priority, sensor and controller one below, memory "
                  "locked (root; lower jitter on a loaded machine)")
      ->check(CLI::Range(1, 99))
      ->needs(realtime_opt);
  cmd->add_option("--unstable-error", run.lost_error_m,
                  "[m] the position error past which the vehicle counts as lost (exit 3; default 0.5, as sweep's)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--expect-lost", run.expect_lost,
                "a lost vehicle is the expected outcome: exit 0 (the verdict is still in summary.json)");
  cmd->add_option("--named-hz", run.named_hz,
                  "the vehicle's state with named fields (PVTOL_STATE, OMNI_STATE: lcm-spy reads x_m, theta12, ...) "
                  "at this rate of sim time (default 50; 0: off, as in sweeps)")
      ->check(finiteNonNegative());
  cmd->add_option("--foxglove", run.foxglove_port,
                  "serve the run's bus to Foxglove on ws://127.0.0.1:PORT while it runs (multi-process; "
                  "`aerocosim foxglove`), e.g. with --pace 1 to watch")
      ->check(CLI::Range(1, 65535));
  cmd->add_option("--controller-cmd", run.controller_cmds,
                  "shell command run in the controller's place (multi-process; told the bus and run by AEROCOSIM_* "
                  "variables; docs/messages.md), e.g. examples/java; law=CMD, reference=CMD, outer=CMD: in that "
                  "part's place of a split controller (controller.processes: split); may be given once per part")
      ->allow_extra_args(false);
  commands.push_back({cmd,
                      [o, seed_opt, argc, argv] {
                        RunOptions& run = o->run;
                        // What the command line says is checked before anything is started: bad input is exit 2.
                        run.scenario_path = findScenario(run.scenario_path);
                        for (const auto& t : o->set_texts) run.overrides.push_back(parseOverride(t, "--set"));
                        if (*seed_opt && o->seed_text.empty())
                          throw std::invalid_argument("--seed needs an integer >= 0, e.g. --seed 3");
                        if (*seed_opt) run.overrides.push_back(Override{"seed", o->seed_text});
                        run.argv.assign(argv, argv + argc);
                        return runCommand(run);
                      },
                      2, 2});
}

void registerScenarios(CLI::App& app, Commands& commands) {
  auto* cmd = app.add_subcommand("scenarios", "list the scenarios `run NAME` finds, with their descriptions");
  commands.push_back({cmd, [] {
                        const auto all = listScenarios();
                        std::size_t width = 0;
                        for (const auto& e : all) width = std::max(width, e.name.size());
                        // Descriptions whole, wrapped at 100 columns under their own column.
                        const std::size_t text_width = std::max<std::size_t>(40, 100 - width - 2);
                        for (const auto& e : all) {
                          std::printf("%-*s", static_cast<int>(width), e.name.c_str());
                          std::string line;
                          std::istringstream words(e.description);
                          bool first = true;
                          auto flush = [&] {
                            std::printf("%s%s\n", first ? "  " : std::string(width + 2, ' ').c_str(), line.c_str());
                            first = false;
                            line.clear();
                          };
                          for (std::string w; words >> w;) {
                            if (!line.empty() && line.size() + 1 + w.size() > text_width) flush();
                            line += (line.empty() ? "" : " ") + w;
                          }
                          if (!line.empty() || first) flush();
                        }
                        if (all.empty()) {
                          std::string where;
                          for (const auto& d : scenarioDirectories()) where += " " + d;
                          std::cerr << "aerocosim scenarios: no scenario found in:" << where << std::endl;
                          return 1;
                        }
                        return 0;
                      }});
}

void registerRerunController(CLI::App& app, Commands& commands) {
  struct Options {
    std::string dir;
    std::vector<std::string> sets;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("rerun-controller",
                                 "feed a run's logged measurements to its controller again and "
                                 "compare the commands with the logged ones");
  cmd->add_option("dir", o->dir, "run directory (log.lcm and scenario.yaml)")->required();
  cmd->add_option("--set", o->sets,
                  "KEY=VALUE: change the run's scenario for the rerun (repeatable; e.g. a "
                  "gain, to see what it changes)")
      ->allow_extra_args(false);
  cmd->footer(
      "The controller of this build, made from DIR/scenario.yaml, runs in lockstep on a private memq://\n"
      "bus fed the log's ticks and measurements. Prints the max |difference| per command entry and\n"
      "the first differing tick. Exit 0: byte-identical outputs; 1: they differ; 2: bad input or a\n"
      "rerun that could not be completed.");
  commands.push_back({cmd,
                      [o] {
                        std::vector<Override> overrides;
                        for (const auto& t : o->sets) overrides.push_back(parseOverride(t, "--set"));
                        return rerunControllerCommand(o->dir, overrides);
                      },
                      2, 2});
}

}  // namespace

void registerRunCommands(CLI::App& app, Commands& commands, int argc, char** argv) {
  registerRun(app, commands, argc, argv);
  registerScenarios(app, commands);
  registerRerunController(app, commands);
}

}  // namespace aerocosim
