/// @file
/// aerocosim: the command line (run, scenarios, info, analyze, export, report, compare, diff, sweep, model,
/// plan, spy, replay, logplayer-gui, rerun-controller).
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "cosim/process_main.h"
#include "cosim/provenance.h"
#include "cosim/verbosity.h"
#include "tools/bench.h"
#include "tools/cli_util.h"
#include "tools/compare.h"
#include "tools/java_tool.h"
#include "tools/launcher.h"
#include "tools/log_analysis.h"
#include "tools/log_compare.h"
#include "tools/log_export.h"
#include "tools/report.h"
#include "tools/replay.h"
#include "tools/rerun_controller.h"
#include "tools/run_info.h"
#include "tools/scenario_catalog.h"
#include "tools/sweep.h"
#include "tools/sweep_file.h"
#include "cosim/vehicle_commands.h"
#include "cosim/vehicle_registry.h"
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

}  // namespace

int main(int argc, char** argv) {
  aerocosim::registerBuiltinVehicles();
  aerocosim::registerBuiltinVehicleCommands();
  CLI::App app{"aerocosim: co-simulation of aerial manipulators over LCM"};
  app.require_subcommand(1);
  // -v / -q anywhere on the line: every process of a run says as much (cosim/verbosity.h).
  int verbose = 0;
  bool quiet = false;
  app.add_flag("-v,--verbose", verbose, "say more on stderr, in every process of a run (twice: trace)");
  app.add_flag("-q", quiet, "only errors and warnings on stderr, in every process of a run");
  app.fallthrough();
  app.set_version_flag("--version", "aerocosim " + versionLine(), "print the version, git revision and build, then exit");

  RunOptions run;
  std::string seed_text;
  std::vector<std::string> set_texts;
  auto* run_cmd = app.add_subcommand("run", "run a scenario (plant, sensor, controller, logger)");
  run_cmd->add_option("scenario", run.scenario_path,
                      "scenario YAML, or a scenario's name (e.g. rc_tracking; `aerocosim scenarios` lists them)")
      ->required();
  run_cmd->add_option("--out", run.out_dir, "run directory (default runs/<name>-seed<seed>)");
  auto* seed_opt = run_cmd->add_option("--seed", seed_text, "override the scenario's seed (an integer >= 0; same as --set seed=N)");
  run_cmd->add_option("--set", set_texts,
                      "KEY=VALUE: override a key of the resolved scenario (repeatable; the keys of `sweep --vary`), "
                      "e.g. --set vehicle.params.d1[0]=0.05 --set duration_s=2")
      ->allow_extra_args(false);  // one KEY=VALUE each: a scenario after it stays the scenario
  run_cmd->add_flag("--inprocess", run.inprocess, "all components in one process (direct in-process transport: memq's order, no syscalls)");
  run_cmd->add_flag("--netns", run.netns, "run in a private network namespace (root)");
  run_cmd->add_option("--lcm-url", run.lcm_url, "LCM URL of a multi-process run");
  run_cmd->add_flag("--no-progress", [&](int64_t) { run.progress = false; }, "no progress line");
  run_cmd->add_option("--components", run.components,
                      "multi-host: start only these of plant,sensor,controller,logger here (docs/multi_host.md)")
      ->delimiter(',')
      ->allow_extra_args(false);
  run_cmd->add_option("--run-id", run.run_id, "with --components: the run id every host of the split run uses (> 0)")
      ->check(CLI::PositiveNumber);
  auto* pace_opt = run_cmd->add_option("--pace", run.pace, "lockstep at most this many times real time (1: live, for lcm-spy)")
      ->check(finiteNonNegative());
  auto* realtime_opt = run_cmd->add_flag("--realtime", run.realtime,
                                         "real time: the plant paced to the wall clock, the others free; late commands "
                                         "held and counted, tick jitter in summary.json (docs/realtime.md)");
  realtime_opt->excludes(pace_opt);
  run_cmd->add_option("--speed", run.speed, "real time: sim seconds per wall second (default 1)")
      ->check(CLI::PositiveNumber)
      ->needs(realtime_opt);
  run_cmd->add_option("--rt-priority", run.rt_priority,
                      "real time: the plant under SCHED_FIFO at this priority, sensor and controller one below, memory "
                      "locked (root; lower jitter on a loaded machine)")
      ->check(CLI::Range(1, 99))
      ->needs(realtime_opt);
  run_cmd->add_option("--controller-cmd", run.controller_cmd,
                      "shell command run in the controller's place (multi-process; told the bus and run by AEROCOSIM_* "
                      "variables; docs/messages.md), e.g. examples/java");

  auto* scenarios_cmd = app.add_subcommand("scenarios", "list the scenarios `run NAME` finds, with their descriptions");

  std::string info_dir;
  bool info_json = false;
  auto* info_cmd =
      app.add_subcommand("info", "what a run directory holds: vehicle, scenario, seed, status, channels, provenance");
  info_cmd->footer("Status: complete, failed or stopped (summary.json), truncated (the log ends early or mid-event).\n"
                   "Exit 0: complete; 1: any other status, or no aerocosim log (what can be read is printed);\n"
                   "2: DIR is no directory or holds no log.lcm.");
  info_cmd->add_option("dir", info_dir, "run directory")->required();
  info_cmd->add_flag("--json", info_json, "print JSON");

  // Each vehicle's own commands (cosim/vehicle_commands.h): its planners under `plan`, its
  // probes under `model <type>`.
  std::vector<VehicleCommand> vehicle_commands;
  auto* plan_cmd = app.add_subcommand("plan", "optimal trajectories of a vehicle (e.g. the PVTOL's throw)");
  plan_cmd->require_subcommand(1);
  auto* model_cmd = app.add_subcommand("model", "probe a vehicle's model: `aerocosim model TYPE --help` lists its probes");
  model_cmd->require_subcommand(1);
  for (const auto& type : vehicleTypes()) {
    const VehicleCommands* commands = findVehicleCommands(type);
    if (!commands) continue;
    for (auto& c : commands->addPlanners(*plan_cmd)) vehicle_commands.push_back(std::move(c));
    auto* vehicle_model = model_cmd->add_subcommand(type, findVehicle(type)->description());
    vehicle_model->require_subcommand(1);
    auto probes = commands->addModelProbes(*vehicle_model);
    if (probes.empty()) model_cmd->remove_subcommand(vehicle_model);
    for (auto& c : probes) vehicle_commands.push_back(std::move(c));
  }

  std::string analyze_dir;
  bool analyze_json = false;
  auto* analyze_cmd = app.add_subcommand("analyze", "metrics of a run directory");
  analyze_cmd->add_option("dir", analyze_dir, "run directory")->required();
  analyze_cmd->add_flag("--json", analyze_json, "print JSON");

  std::string export_dir, export_out, export_csv_dir;
  ExportOptions export_options;
  auto* export_cmd = app.add_subcommand(
      "export", "a run's time series as tidy CSV: one row per plant tick, name[unit] headers (docs/export.md)");
  export_cmd->add_option("dir", export_dir, "run directory")->required();
  auto* export_out_opt = export_cmd->add_option("--out", export_out, "CSV file to write (default: standard output)");
  export_cmd->add_option("--csv", export_csv_dir,
                         "directory to write ticks.csv, one <CHANNEL>.csv per sensor channel and events.csv into")
      ->excludes(export_out_opt);
  export_cmd->add_option("--channels", export_options.columns_regex,
                         "REGEX: keep the columns (and, with --csv, the sensor channels) whose name matches; "
                         "t and tick always, e.g. --channels '^(x_m|z_m|e_)'");
  export_cmd->add_option("--every", export_options.every, "keep every N-th plant tick (default 1)")
      ->check(CLI::PositiveNumber);
  export_cmd->footer("Exit 0: written; 1: the log is missing, unreadable or incomplete (what was read is written);\n"
                     "2: bad options, or an output file that exists (nothing is overwritten).");

  ReportOptions report;
  auto* report_cmd = app.add_subcommand(
      "report", "an HTML page comparing runs (and sweeps): figures by gnuplot, metrics side by side, aliasing");
  report_cmd->add_option("runs", report.inputs, "run directories and sweep directories (of one vehicle)")->required();
  report_cmd->add_option("--out", report.out_dir, "directory to write index.html, plots/ and data/ into (new or empty)")
      ->required();
  report_cmd->add_option("--title", report.title, "the page's title (default: the runs' names)");
  report_cmd->footer("Open DIR/index.html in a browser; nothing is fetched from the network (docs/report.md).\n"
                     "Exit 0: written; 1: a log is unreadable or incomplete (the report shows what was logged),\n"
                     "or gnuplot is missing or failed; 2: bad input (nothing written).");

  std::vector<std::string> compare_dirs;
  bool compare_json = false;
  auto* compare_cmd = app.add_subcommand("compare", "runs of one vehicle side by side: errors, effort, peak rates");
  compare_cmd->add_option("runs", compare_dirs, "run directories")->required();
  compare_cmd->add_flag("--json", compare_json, "print JSON");
  std::string compare_table;
  std::string table_help = "a table of the runs' vehicle instead of its side-by-side one:";
  for (const auto& type : vehicleTypes())
    if (const VehicleCommands* commands = findVehicleCommands(type))
      for (const auto& t : commands->compareTables()) table_help += "\n  " + t.name + " (" + type + "): " + t.description;
  compare_cmd->add_option("--table", compare_table, table_help);

  std::string diff_a, diff_b;
  auto* diff_cmd = app.add_subcommand("diff", "are two runs' messages identical, channel by channel (HEALTH aside)?");
  diff_cmd->add_option("run_a", diff_a, "run directory")->required();
  diff_cmd->add_option("run_b", diff_b, "run directory")->required();

  SweepOptions sweep;
  std::string sweep_input, sweep_seeds, sweep_dir;
  std::vector<std::string> sweep_axes, sweep_sets;
  long sweep_index = -1;
  auto* sweep_cmd = app.add_subcommand(
      "sweep", "Monte-Carlo over seeds and grids over scenario keys: runs in parallel (or a Slurm job array), tabulated");
  sweep_cmd->footer(
      "  aerocosim sweep SWEEP.yaml [--out DIR] [options]           a sweep file (docs/sweep.md)\n"
      "  aerocosim sweep SCENARIO --vary KEY=V1,V2 [--seeds N] --out DIR [options]\n"
      "  aerocosim sweep ... --slurm [--no-submit | --wait]          as a Slurm job array\n"
      "  aerocosim sweep collect DIR                                 the tables from DIR's results\n"
      "Writes DIR/sweep.csv and sweep.json (a row per run), DIR/aggregate.csv (per grid point: counts and each\n"
      "metric's mean, std, min, max over the seeds), a directory per run. Exit 0: every run ran (stable,\n"
      "unstable or diverged); 1: a run failed (listed, and kept in the tables); 2: bad input (nothing run).");
  sweep_cmd->add_option("input", sweep_input, "a SWEEP.yaml, or a scenario YAML or name (with --vary / --seeds)");
  sweep_cmd->add_option("--vary", sweep_axes, "KEY=V1,V2,... (repeat for a grid), e.g. vehicle.params.d1[0]=-0.08,0,0.08")
      ->allow_extra_args(false);
  sweep_cmd->add_option("--set", sweep_sets, "KEY=VALUE on every run (repeatable), e.g. duration_s=2")
      ->allow_extra_args(false);
  sweep_cmd->add_option("--seeds", sweep_seeds,
                        "Monte-Carlo: N seeds from --base-seed (default the scenario's), or a list S1,S2,...");
  uint64_t sweep_base_seed = 0;
  auto* base_seed_opt = sweep_cmd->add_option("--base-seed", sweep_base_seed, "first seed of --seeds N");
  sweep_cmd->add_option("--out", sweep.out_dir, "sweep directory (must not exist)");
  auto* jobs_opt = sweep_cmd->add_option("--jobs", sweep.jobs, "runs at a time (default: the number of cores)")
                       ->check(CLI::PositiveNumber);
  sweep_cmd->add_flag("--multiprocess", sweep.spec.multiprocess, "four processes per run, each run on its own LCM URL");
  sweep_cmd->add_flag("--netns", sweep.spec.netns, "with --multiprocess: each run in a private network namespace (root)");
  sweep_cmd->add_flag("--keep-logs", sweep.spec.keep_logs, "keep every run's log.lcm (for `aerocosim report` envelopes)");
  sweep_cmd->add_flag("--no-progress", [&](int64_t) { sweep.progress = false; }, "no progress bar");
  auto* unstable_opt = sweep_cmd->add_option("--unstable-error", sweep.spec.unstable_error_m,
                                             "max position error [m] that marks a run unstable (default 0.5)");
  sweep_cmd->add_flag("--slurm", sweep.slurm, "write DIR/slurm/sweep.sbatch, a job array of one task a run, and submit it");
  sweep_cmd->add_flag("--no-submit", sweep.no_submit, "with --slurm: only write the script");
  sweep_cmd->add_flag("--wait", sweep.wait, "with --slurm: wait until every task has ended, then collect");
  sweep_cmd->add_option("--sbatch", sweep.sbatch_args, "with --slurm: an #SBATCH option (repeatable), e.g. --partition=big")
      ->allow_extra_args(false);
  auto* collect_cmd = sweep_cmd->add_subcommand("collect", "the tables of a sweep directory from its runs' results");
  collect_cmd->add_option("dir", sweep_dir, "sweep directory")->required();
  collect_cmd->footer("Writes sweep.csv, aggregate.csv and sweep.json as a local sweep does. Exit 0: every run ran;\n"
                      "1: a run failed or has no result yet (listed); 2: DIR holds no plan.json.");
  auto* run_point_cmd =
      sweep_cmd->add_subcommand("run-point", "run one point of a planned sweep (what each Slurm task does)");
  run_point_cmd->add_option("dir", sweep_dir, "sweep directory")->required();
  run_point_cmd->add_option("index", sweep_index, "the point (0 to N-1; a Slurm task's SLURM_ARRAY_TASK_ID)")->required();
  run_point_cmd->footer("Writes the point's run/, run.txt and point.json. Exit: the run's (2: no plan, no such point).");
  sweep.jobs = static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));

  BenchOptions bench;
  auto* bench_cmd = app.add_subcommand(
      "bench", "real-time factors and peak memory: in-process, multi-process, protocol floor, compute floor");
  bench_cmd->add_option("--scenario", bench.scenarios,
                        "scenario name or file (repeatable; default rc_tracking ec_tracking eg_tracking omni_pjd2)");
  bench_cmd->add_option("--duration", bench.duration_s, "sim seconds per run (default: the scenario's)")
      ->check(CLI::PositiveNumber);
  bench_cmd->add_option("--repeat", bench.repeats, "runs per figure, the best reported (default 1)")
      ->check(CLI::Range(1, 100));
  bench_cmd->add_flag("--json", bench.json, "JSON per scenario: inprocess_rtf, multiprocess_rtf, floor_rtf, compute_rtf, peak_rss_mb");

  std::string spy_url;
  auto* spy_cmd = app.add_subcommand("spy", "lcm-spy with every aerocosim channel decoded");
  spy_cmd->add_option("--lcm-url", spy_url, "LCM URL to watch");

  ReplayOptions replay;
  auto* replay_cmd = app.add_subcommand("replay", "publish a run's log back onto the bus, with its timing (for lcm-spy, "
                                                  "or to drive a component from logged data)");
  replay_cmd->add_option("dir", replay.run_dir, "run directory (or a .lcm file)")->required();
  replay_cmd->add_option("--speed", replay.speed, "times the run's simulated pace (the log's time stamps); 0: as fast "
                                                  "as possible")
      ->check(finiteNonNegative())
      ->capture_default_str();
  replay_cmd->add_option("--channels", replay.channels, "only channels whose whole name matches this regular expression, "
                                                        "e.g. 'PLANT_STATE|SENSOR_.*'");
  replay_cmd->add_option("--lcm-url", replay.lcm_url, std::string("LCM URL to publish on (default ") + kDefaultLcmUrl +
                                                          ": this host only)");
  replay_cmd->add_flag("--allow-routed", replay.allow_routed, "accept a udpm ttl above 1 (routers may forward the replay "
                                                              "beyond this link)");
  replay_cmd->footer("Never off the host by default: memq:// is refused (no other process would hear it), udpm ttl=1\n"
                     "reaches this link's hosts (said once), ttl>1 needs --allow-routed, tcpq only to loopback.\n"
                     "Exit 0: replayed; 1: the log could not be read or no channel matched; 2: bad input; 130/143: stopped.");

  std::string gui_dir, gui_url, gui_channels;
  bool gui_paused = false, gui_allow_routed = false;
  auto* gui_cmd = app.add_subcommand("logplayer-gui", "lcm-logplayer-gui on a run's log (Debian's wrapper dies on Java 17)");
  gui_cmd->add_option("dir", gui_dir, "run directory (or a .lcm file)")->required();
  gui_cmd->add_option("--lcm-url", gui_url, std::string("LCM URL to play onto (default ") + kDefaultLcmUrl + ")");
  gui_cmd->add_option("--channels", gui_channels, "play only channels matching this regular expression");
  gui_cmd->add_flag("--paused", gui_paused, "start paused");
  gui_cmd->add_flag("--allow-routed", gui_allow_routed, "accept a udpm ttl above 1");

  std::string rerun_dir;
  std::vector<std::string> rerun_sets;
  auto* rerun_cmd = app.add_subcommand("rerun-controller", "feed a run's logged measurements to its controller again and "
                                                           "compare the commands with the logged ones");
  rerun_cmd->add_option("dir", rerun_dir, "run directory (log.lcm and scenario.yaml)")->required();
  rerun_cmd->add_option("--set", rerun_sets, "KEY=VALUE: change the run's scenario for the rerun (repeatable; e.g. a "
                                             "gain, to see what it changes)")
      ->allow_extra_args(false);
  rerun_cmd->footer("The controller of this build, made from DIR/scenario.yaml, runs in lockstep on a private memq://\n"
                    "bus fed the log's ticks and measurements. Prints the max |difference| per command entry and\n"
                    "the first differing tick. Exit 0: byte-identical outputs; 1: they differ; 2: bad input or a\n"
                    "rerun that could not be completed.");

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

  if (*bench_cmd) return benchCommand(bench);
  if (*run_cmd) {
    try {
      run.scenario_path = findScenario(run.scenario_path);
      for (const auto& t : set_texts) run.overrides.push_back(parseOverride(t, "--set"));
      if (*seed_opt && seed_text.empty()) throw std::invalid_argument("--seed needs an integer >= 0, e.g. --seed 3");
      if (*seed_opt) run.overrides.push_back(Override{"seed", seed_text});
    } catch (const std::exception& e) {
      std::cerr << "aerocosim run: " << e.what() << std::endl;
      return 2;
    }
    run.argv.assign(argv, argv + argc);
    return runCommand(run);
  }
  if (*scenarios_cmd) {
    const auto all = listScenarios();
    std::size_t width = 0;
    for (const auto& e : all) width = std::max(width, e.name.size());
    for (const auto& e : all) std::printf("%-*s  %s\n", static_cast<int>(width), e.name.c_str(), e.description.c_str());
    if (all.empty()) {
      std::string where;
      for (const auto& d : scenarioDirectories()) where += " " + d;
      std::cerr << "aerocosim scenarios: no scenario found in:" << where << std::endl;
      return 1;
    }
    return 0;
  }
  if (*info_cmd) return infoCommand(info_dir, info_json);
  for (const auto& c : vehicle_commands)
    if (c.command->parsed()) return c.run();
  if (*analyze_cmd) {
    try {
      const RunMetrics m = analyzeRun(analyze_dir);
      if (analyze_json)
        std::cout << toJson(m).dump(2) << "\n";
      else
        std::cout << humanSummary(m);
      if (!toJson(m).value("complete", true)) {
        std::cerr << "aerocosim analyze: " << analyze_dir << " holds an incomplete run (its metrics cover only "
                  << "the ticks logged)" << std::endl;
        return 1;
      }
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "aerocosim analyze: " << e.what() << std::endl;
      return 1;
    }
  }
  if (*compare_cmd) return compareCommand(compare_dirs, compare_json, compare_table);
  if (*report_cmd) return reportCommand(report);
  if (*export_cmd) {
    try {
      if (!export_csv_dir.empty()) {
        int files = 0;
        try {
          files = exportRunCsvDirectory(export_dir, export_csv_dir, export_options);
        } catch (const std::invalid_argument& e) {
          std::cerr << "aerocosim export: " << e.what() << std::endl;
          return 2;
        }
        std::cerr << "aerocosim export: " << files << " files in " << export_csv_dir << std::endl;
        return 0;
      }
      if (export_out.empty()) {
        exportRunCsv(export_dir, std::cout, export_options);
        return 0;
      }
      if (::access(export_out.c_str(), F_OK) == 0) {
        std::cerr << "aerocosim export: " << export_out << " exists; choose another --out (nothing was overwritten)" << std::endl;
        return 2;
      }
      // The file appears only once the log was read: a bad run directory leaves nothing behind;
      // an incomplete log keeps the rows it had (and says so).
      OutputFile out(export_out);
      long rows = 0;
      try {
        rows = exportRunCsv(export_dir, out.stream(), export_options);
      } catch (const IncompleteLog&) {
        out.commit();
        throw;
      } catch (const std::invalid_argument& e) {
        std::cerr << "aerocosim export: " << e.what() << std::endl;
        return 2;
      }
      out.commit();
      std::cerr << "aerocosim export: " << rows << " rows in " << export_out << std::endl;
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "aerocosim export: " << e.what() << std::endl;
      return 1;
    }
  }
  if (*sweep_cmd) {
    if (*collect_cmd) return sweepCollectCommand(sweep_dir);
    if (*run_point_cmd) return sweepRunPointCommand(sweep_dir, sweep_index);
    try {
      if (sweep_input.empty()) throw std::invalid_argument("give a SWEEP.yaml or a scenario (`aerocosim sweep --help`)");
      if (isSweepFile(sweep_input)) {
        SweepFile f = readSweepFile(sweep_input);
        const SweepOptions given = sweep;
        sweep.spec = f.spec;
        // The command line adds to the file, or wins over it.
        if (f.jobs && jobs_opt->count() == 0) sweep.jobs = *f.jobs;
        if (sweep.out_dir.empty()) sweep.out_dir = f.out_dir;
        sweep.spec.multiprocess |= given.spec.multiprocess;
        sweep.spec.netns |= given.spec.netns;
        sweep.spec.keep_logs |= given.spec.keep_logs;
        if (unstable_opt->count()) sweep.spec.unstable_error_m = given.spec.unstable_error_m;
      } else {
        sweep.spec.scenario_path = findScenario(sweep_input);
      }
      for (const auto& a : sweep_axes) sweep.spec.axes.push_back(parseSweepAxis(a));
      for (const auto& t : sweep_sets) sweep.spec.fixed.push_back(parseOverride(t, "--set"));
      if (!sweep_seeds.empty()) {
        const auto count = [&](const std::string& v) {  // a whole number >= 0, or a clear error
          if (v.empty() || v.size() > 18 || v.find_first_not_of("0123456789") != std::string::npos)
            throw std::invalid_argument("--seeds " + sweep_seeds + ": '" + v + "' is not a whole number >= 0 (--seeds "
                                        "takes N or S1,S2,...)");
          return std::stoull(v);
        };
        if (sweep_seeds.find(',') != std::string::npos) {
          if (base_seed_opt->count()) throw std::invalid_argument("--base-seed goes with --seeds N, not with a list");
          sweep.spec.seeds.clear();
          for (const auto& v : parseSweepAxis("seed=" + sweep_seeds).values) sweep.spec.seeds.push_back(count(v));
        } else {
          const auto n = count(sweep_seeds);
          if (n < 1 || n > 100000) throw std::invalid_argument("--seeds " + sweep_seeds + ": give 1 to 100000");
          sweep.spec.seeds = consecutiveSeeds(
              base_seed_opt->count() ? sweep_base_seed
                                     : loadScenarioWithOverrides(sweep.spec.scenario_path, sweep.spec.fixed).seed,
              static_cast<int>(n));
        }
      } else if (base_seed_opt->count()) {
        throw std::invalid_argument("--base-seed needs --seeds N");
      }
      if (sweep.out_dir.empty()) throw std::invalid_argument("give --out DIR (or out: in the sweep file)");
      if ((sweep.no_submit || sweep.wait || !sweep.sbatch_args.empty()) && !sweep.slurm)
        throw std::invalid_argument("--no-submit, --wait and --sbatch go with --slurm");
      if (sweep.spec.netns && !sweep.spec.multiprocess)
        throw std::invalid_argument("--netns goes with --multiprocess (an in-process run uses no network)");
    } catch (const std::exception& e) {
      std::cerr << "aerocosim sweep: " << e.what() << std::endl;
      return 2;
    }
    return sweepCommand(sweep);
  }
  if (*diff_cmd) {
    try {
      const LogComparison c = compareLogs(logPathOf(diff_a), logPathOf(diff_b), {"HEALTH"});
      if (c.identical) {
        std::cout << "identical: " << c.messages_compared << " messages\n";
        return 0;
      }
      std::cout << "different: " << c.first_difference << "\n";
      return 1;
    } catch (const std::exception& e) {
      std::cerr << "aerocosim diff: " << e.what() << std::endl;
      return 2;
    }
  }
  if (*spy_cmd) {
    std::vector<std::string> args;
    if (!spy_url.empty()) args = {"--lcm-url", spy_url};
    return execJava({"/usr/share/java/lcm.jar", "/usr/share/java/jchart2d.jar", typesJarPath()}, "lcm.spy.Spy", args,
                    "aerocosim spy");
  }
  if (*replay_cmd) return replayCommand(replay);
  if (*gui_cmd) {
    const std::string url = gui_url.empty() ? kDefaultLcmUrl : gui_url;
    if (const std::string why = replayUrlProblem(url, gui_allow_routed); !why.empty()) {
      std::cerr << "aerocosim logplayer-gui: --lcm-url " << url << ": " << why << std::endl;
      return 2;
    }
    const std::string log = replaySourceLog(gui_dir);
    if (log.empty()) {
      std::cerr << "aerocosim logplayer-gui: " << gui_dir << ": no log here (give a run directory or a .lcm file)" << std::endl;
      return 2;
    }
    // "--lcm-url URL" as two words: LogPlayer's option parser cuts "--lcm-url=URL" at the URL's
    // own '=' ("?ttl=0" becomes "?ttl", silently the default).
    std::vector<std::string> args = {"--lcm-url", url};
    if (gui_paused) args.push_back("--paused");
    if (!gui_channels.empty()) args.insert(args.end(), {"--filter", gui_channels, "--invert-filter"});
    args.push_back(log);
    return execJava({"/usr/share/java/lcm.jar"}, "lcm.logging.LogPlayer", args, "aerocosim logplayer-gui");
  }
  if (*rerun_cmd) {
    std::vector<Override> overrides;
    try {
      for (const auto& t : rerun_sets) overrides.push_back(parseOverride(t, "--set"));
    } catch (const std::exception& e) {
      std::cerr << "aerocosim rerun-controller: " << e.what() << std::endl;
      return 2;
    }
    return rerunControllerCommand(rerun_dir, overrides);
  }
  return 0;
}
