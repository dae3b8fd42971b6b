#pragma once
/// @file
/// `aerocosim sweep`: runs a scenario over a grid of values (cartesian product of the axes)
/// and, for a Monte-Carlo, over seeds at every grid point; each run an `aerocosim run` in its
/// own process (in-process, or multi-process on an LCM URL of its own), several at a time or as
/// a Slurm job array; then tabulates every run (sweep.csv, sweep.json) and, per grid point, the
/// spread of each metric over the seeds (aggregate.csv). The steps are apart so that Slurm
/// can run them on other machines: plan (sweep_plan.h), run a point (sweep_point.h), collect
/// (sweep_collect.h).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tools/run/scenario_overrides.h"

namespace aerocosim {

/// One axis: a key of the resolved scenario ("vehicle.params.ke", "vehicle.params.d1[0]") and its values
/// (YAML scalars or flow sequences).
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

/// The most points a sweep may have (grid points times seeds): a sweep of more is refused before
/// anything is allocated or written (a sweep file with `seeds: 1000000000` would need gigabytes).
constexpr std::size_t kMaxSweepPoints = 100000;

/// What a sweep is: from the command line (`--vary`), from a SWEEP.yaml (sweep_file.h), or both
/// (the command line wins).
struct SweepSpec {
  std::string scenario_path;
  std::vector<SweepAxis> axes;
  std::vector<Override> fixed;  ///< set on every run (SWEEP.yaml `set:`)
  std::vector<uint64_t> seeds;  ///< the Monte-Carlo axis; empty: the scenario's seed only
  bool multiprocess = false;    ///< four processes per run, each run on its own LCM URL
  bool netns = false;           ///< multi-process runs each in a private network namespace (root)
  bool keep_logs = false;
  /// A command in the controller's place at every run (`aerocosim run --controller-cmd`);
  /// implies multiprocess. Empty: aerocosim-controller.
  std::string controller_cmd;
  /// Real time at this speed (sim s per wall s) at every run (`aerocosim run --realtime
  /// --speed`); implies multiprocess. 0: lockstep.
  double realtime = 0.0;
  double unstable_error_m = 0.5;  ///< a run whose max position error exceeds this is unstable
};

struct SweepOptions {
  SweepSpec spec;
  std::string out_dir;
  int jobs = 2;
  bool progress = true;  ///< a progress bar on a terminal
  bool slurm = false;    ///< write a Slurm job array (and submit it unless no_submit)
  bool no_submit = false;
  bool wait = false;                     ///< --slurm: wait for the array to end, then collect
  std::vector<std::string> sbatch_args;  ///< extra `#SBATCH` options (--partition=..., --time=...)
};

/// "vehicle.params.d1[0]=-0.08,0,0.08" -> axis; throws std::invalid_argument naming the problem.
SweepAxis parseSweepAxis(const std::string& text);

/// Seeds base, base+1, ..., base+n-1.
std::vector<uint64_t> consecutiveSeeds(uint64_t base, int n);

/// Plans, runs (here, or through Slurm) and collects. Returns the exit code: 0 when every run
/// ran (stable, unstable or diverged), 1 when a run failed (crashed, killed, an error: listed,
/// and kept in the tables) or the sweep itself failed, 2 on bad input (nothing run or written).
int sweepCommand(const SweepOptions& options);

/// `aerocosim sweep run-point DIR INDEX` (a Slurm array task): runs one planned point. Returns
/// the run's exit code (2 when DIR holds no plan or INDEX is out of range).
int sweepRunPointCommand(const std::string& dir, long index);

/// `aerocosim sweep collect DIR`: the tables from the points' results. Same exit codes as
/// sweepCommand (a point with no result counts as failed).
int sweepCollectCommand(const std::string& dir);

}  // namespace aerocosim
