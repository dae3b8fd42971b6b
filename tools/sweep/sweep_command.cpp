#include "tools/sweep/sweep_command.h"

#include <unistd.h>

#include <algorithm>
#include <memory>

#include "tools/run/scenario_catalog.h"
#include "tools/run/scenario_overrides.h"
#include "tools/sweep/sweep.h"
#include "tools/sweep/sweep_file.h"

namespace aerocosim {
namespace {

struct SweepCommandOptions {
  SweepOptions sweep;
  std::string input, seeds, dir;
  std::vector<std::string> axes, sets;
  long index = -1;
  uint64_t base_seed = 0;
  CLI::Option* base_seed_opt = nullptr;
  CLI::Option* jobs_opt = nullptr;
  CLI::Option* unstable_opt = nullptr;
};

/// The sweep the command line (and its SWEEP.yaml) describes; std::invalid_argument for bad input.
void resolveSweep(SweepCommandOptions& o) {
  SweepOptions& sweep = o.sweep;
  if (o.input.empty()) throw std::invalid_argument("give a SWEEP.yaml or a scenario (`aerocosim sweep --help`)");
  if (isSweepFile(o.input)) {
    SweepFile f = readSweepFile(o.input);
    const SweepOptions given = sweep;
    sweep.spec = f.spec;
    // The command line adds to the file, or wins over it.
    if (f.jobs && o.jobs_opt->count() == 0) sweep.jobs = *f.jobs;
    if (sweep.out_dir.empty()) sweep.out_dir = f.out_dir;
    sweep.spec.multiprocess |= given.spec.multiprocess;
    sweep.spec.netns |= given.spec.netns;
    sweep.spec.keep_logs |= given.spec.keep_logs;
    if (!given.spec.controller_cmd.empty()) sweep.spec.controller_cmd = given.spec.controller_cmd;
    if (given.spec.realtime > 0) sweep.spec.realtime = given.spec.realtime;
    if (o.unstable_opt->count()) sweep.spec.unstable_error_m = given.spec.unstable_error_m;
  } else {
    sweep.spec.scenario_path = findScenario(o.input);
  }
  for (const auto& a : o.axes) sweep.spec.axes.push_back(parseSweepAxis(a));
  for (const auto& t : o.sets) sweep.spec.fixed.push_back(parseOverride(t, "--set"));
  if (!o.seeds.empty()) {
    const auto count = [&](const std::string& v) {  // a whole number >= 0, or a clear error
      if (v.empty() || v.size() > 18 || v.find_first_not_of("0123456789") != std::string::npos)
        throw std::invalid_argument("--seeds " + o.seeds + ": '" + v +
                                    "' is not a whole number >= 0 (--seeds "
                                    "takes N or S1,S2,...)");
      return std::stoull(v);
    };
    if (o.seeds.find(',') != std::string::npos) {
      if (o.base_seed_opt->count()) throw std::invalid_argument("--base-seed goes with --seeds N, not with a list");
      sweep.spec.seeds.clear();
      for (const auto& v : parseSweepAxis("seed=" + o.seeds).values) sweep.spec.seeds.push_back(count(v));
    } else {
      const auto n = count(o.seeds);
      if (n < 1 || n > kMaxSweepPoints)
        throw std::invalid_argument("--seeds " + o.seeds + ": give 1 to " + std::to_string(kMaxSweepPoints));
      sweep.spec.seeds = consecutiveSeeds(
          o.base_seed_opt->count() ? o.base_seed
                                   : loadScenarioWithOverrides(sweep.spec.scenario_path, sweep.spec.fixed).seed,
          static_cast<int>(n));
    }
  } else if (o.base_seed_opt->count()) {
    throw std::invalid_argument("--base-seed needs --seeds N");
  }
  if (sweep.out_dir.empty()) throw std::invalid_argument("give --out DIR (or out: in the sweep file)");
  if ((sweep.no_submit || sweep.wait || !sweep.sbatch_args.empty()) && !sweep.slurm)
    throw std::invalid_argument("--no-submit, --wait and --sbatch go with --slurm");
  if (!sweep.spec.controller_cmd.empty()) sweep.spec.multiprocess = true;  // its own process at every run
  if (sweep.spec.realtime > 0) sweep.spec.multiprocess = true;  // real time paces processes against the wall clock
  if (sweep.spec.netns && !sweep.spec.multiprocess)
    throw std::invalid_argument("--netns goes with --multiprocess (an in-process run uses no network)");
}

}  // namespace

void registerSweepCommands(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<SweepCommandOptions>();
  SweepOptions& sweep = o->sweep;
  auto* cmd = app.add_subcommand(
      "sweep",
      "Monte-Carlo over seeds and grids over scenario keys: runs in parallel (or a Slurm job array), tabulated");
  cmd->footer(
      "  aerocosim sweep SWEEP.yaml [--out DIR] [options]           a sweep file (docs/sweep.md)\n"
      "  aerocosim sweep SCENARIO --vary KEY=V1,V2 [--seeds N] --out DIR [options]\n"
      "  aerocosim sweep ... --slurm [--no-submit | --wait]          as a Slurm job array\n"
      "  aerocosim sweep collect DIR                                 the tables from DIR's results\n"
      "Writes DIR/sweep.csv and sweep.json (a row per run), DIR/aggregate.csv (per grid point: counts and each\n"
      "metric's mean, std, min, max over the seeds), a directory per run. Exit 0: every run ran (stable,\n"
      "unstable or diverged); 1: a run failed (listed, and kept in the tables); 2: bad input (nothing run).");
  cmd->add_option("input", o->input, "a SWEEP.yaml, or a scenario YAML or name (with --vary / --seeds)");
  cmd->add_option("--vary", o->axes, "KEY=V1,V2,... (repeat for a grid), e.g. vehicle.params.d1[0]=-0.08,0,0.08")
      ->allow_extra_args(false);
  cmd->add_option("--set", o->sets, "KEY=VALUE on every run (repeatable), e.g. duration_s=2")->allow_extra_args(false);
  cmd->add_option("--seeds", o->seeds,
                  "Monte-Carlo: N seeds from --base-seed (default the scenario's), or a list S1,S2,...");
  o->base_seed_opt = cmd->add_option("--base-seed", o->base_seed, "first seed of --seeds N");
  cmd->add_option("--out", sweep.out_dir, "sweep directory (must not exist)");
  o->jobs_opt = cmd->add_option("--jobs", sweep.jobs, "runs at a time (default: the number of cores)")
                    ->check(CLI::PositiveNumber);
  cmd->add_flag("--multiprocess", sweep.spec.multiprocess, "four processes per run, each run on its own LCM URL");
  cmd->add_flag("--netns", sweep.spec.netns, "with --multiprocess: each run in a private network namespace (root)");
  cmd->add_option("--controller-cmd", sweep.spec.controller_cmd,
                  "CMD in the controller's place at every run (as `run --controller-cmd`; implies --multiprocess)");
  cmd->add_option("--realtime", sweep.spec.realtime,
                  "every run in real time at SPEED (sim s per wall s; as `run --realtime --speed`; implies "
                  "--multiprocess; give --jobs 1 unless the cores are many)")
      ->check(CLI::Range(1e-3, 1e3));
  cmd->add_flag("--keep-logs", sweep.spec.keep_logs, "keep every run's log.lcm (for `aerocosim report` envelopes)");
  cmd->add_flag(
      "--no-progress", [&sweep](int64_t) { sweep.progress = false; }, "no progress bar");
  o->unstable_opt = cmd->add_option("--unstable-error", sweep.spec.unstable_error_m,
                                    "max position error [m] that marks a run unstable (default 0.5)");
  cmd->add_flag("--slurm", sweep.slurm, "write DIR/slurm/sweep.sbatch, a job array of one task a run, and submit it");
  cmd->add_flag("--no-submit", sweep.no_submit, "with --slurm: only write the script");
  cmd->add_flag("--wait", sweep.wait, "with --slurm: wait until every task has ended, then collect");
  cmd->add_option("--sbatch", sweep.sbatch_args, "with --slurm: an #SBATCH option (repeatable), e.g. --partition=big")
      ->allow_extra_args(false);
  sweep.jobs = static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));

  auto* collect_cmd = cmd->add_subcommand("collect", "the tables of a sweep directory from its runs' results");
  collect_cmd->add_option("dir", o->dir, "sweep directory")->required();
  collect_cmd->footer(
      "Writes sweep.csv, aggregate.csv and sweep.json as a local sweep does. Exit 0: every run ran;\n"
      "1: a run failed or has no result yet (listed); 2: DIR holds no plan.json.");
  auto* run_point_cmd =
      cmd->add_subcommand("run-point", "run one point of a planned sweep (what each Slurm task does)");
  run_point_cmd->add_option("dir", o->dir, "sweep directory")->required();
  run_point_cmd->add_option("index", o->index, "the point (0 to N-1; a Slurm task's SLURM_ARRAY_TASK_ID)")->required();
  run_point_cmd->footer(
      "Writes the point's run/, run.txt and point.json. Exit: the run's (2: no plan, no such point).");

  // The leaves first: a parsed `sweep collect` is also a parsed `sweep`.
  commands.push_back({collect_cmd, [o] { return sweepCollectCommand(o->dir); }});
  commands.push_back({run_point_cmd, [o] { return sweepRunPointCommand(o->dir, o->index); }});
  commands.push_back({cmd, [o] {
                        try {
                          resolveSweep(*o);
                        } catch (const std::exception& e) {  // a sweep file that cannot be read is bad input too
                          throw std::invalid_argument(e.what());
                        }
                        return sweepCommand(o->sweep);
                      }});
}

}  // namespace aerocosim
