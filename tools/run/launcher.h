#pragma once
/// @file
/// `aerocosim run`: starts the plant, sensor, controller and logger (as processes over
/// udpm, or in one process over memq), waits for the lockstep run to end, stops
/// everything if one of them dies, then analyses the log and writes summary.json.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cosim/verdict.h"
#include "tools/run/scenario_overrides.h"

namespace aerocosim {

struct RunOptions {
  std::string scenario_path;
  std::string out_dir;              ///< default runs/<name>-seed<seed>
  std::string lcm_url;              ///< default: host-local multicast (multi-process)
  std::vector<Override> overrides;  ///< --set KEY=VALUE and --seed, applied in order
  bool inprocess = false;
  bool netns = false;     ///< run inside a private network namespace (root)
  bool progress = true;   ///< on a terminal only
  double pace = 0.0;      ///< at most this many times real time (0: as fast as possible)
  bool realtime = false;  ///< real time (docs/realtime.md): the plant paced, the others free
  double speed = 1.0;     ///< real time: sim seconds per wall second
  int rt_priority = 0;    ///< real time: SCHED_FIFO priority of every process of ours (0: none)
  /// Multi-process: shell commands that take a controller component's place (docs/messages.md),
  /// told the bus and the run by AEROCOSIM_* environment variables: "CMD" (the controller, the
  /// law of a split one), "law=CMD", or "<stage>=CMD" (reference=, outer=: a split controller's
  /// first stage).
  std::vector<std::string> controller_cmds;
  std::vector<std::string> argv;  ///< the original command line (for --netns re-exec)
  /// Multi-host (docs/multi_host.md): only these of plant, sensor, controller (and a split
  /// controller's stage), logger start here (empty: all); the rest run elsewhere on the same LCM URL, with the same run
  /// id.
  std::vector<std::string> components;
  int64_t run_id = 0;  ///< --run-id: the id every host of a split run uses (0: a fresh one)
  /// --unstable-error: the position error past which the vehicle counts as lost [m].
  double lost_error_m = VerdictLimits{}.position_error_m;
  bool expect_lost = false;  ///< --expect-lost: a lost vehicle is the run's expected outcome (exit 0)
  /// --foxglove PORT: the run's bus served to Foxglove on ws://127.0.0.1:PORT while it runs (0: no).
  int foxglove_port = 0;
  /// --named-hz: the vehicle's state with named fields on the bus (and in the log) at this rate
  /// of sim time, for lcm-spy (cosim/named_state.h; 0: off, as in sweeps).
  double named_hz = 50.0;
};

/// Returns the process exit code: 0 success, 1 a run failure, 2 bad input, 3 the vehicle was
/// lost (summary.json "verdict"; 0 with --expect-lost).
int runCommand(const RunOptions& options);

/// Directory holding this executable (the process executables live beside it).
std::string executableDir();

}  // namespace aerocosim
