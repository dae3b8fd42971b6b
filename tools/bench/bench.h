#pragma once
/// @file
/// `aerocosim bench`: whole runs per scenario, as real-time factors (sim s / wall s, from tick 0
/// to the end, as the plant measures it) and peak resident memory:
///  - inprocess:    every component in one process (`run --inprocess`, logger on);
///  - multiprocess: four processes over udpm in a private network namespace (`run --netns`; where
///                  none can be made, the host's loopback multicast, and the output says so);
///  - floor:        the protocol floor: the multi-process run again with components that do no
///                  math (cosim/protocol_floor.h: the in-process run's messages republished);
///  - compute:      the compute floor: the same plant model, sensors and controller stepped in a
///                  plain loop, no lockstep, no logger (their messages handed over directly);
/// and what a user waits for: the whole `aerocosim run` as a command (in- and multi-process),
/// `analyze` and the Python reader's arrays() on its log [MB/s], a 16-run sweep with --jobs 2
/// against --jobs 1, and with --plans `plan throw` for RC and EC.

#include <string>
#include <vector>

namespace aerocosim {

struct BenchOptions {
  std::vector<std::string> scenarios;  ///< names or paths; default rc_tracking, ec_tracking, eg_tracking, omni_pjd2
  double duration_s = 0.0;             ///< sim seconds per run (0: the scenario's own)
  int repeats = 1;                     ///< runs per figure; the best is reported (a busy machine is noisy)
  bool json = false;
  bool plans = false;  ///< also time `plan throw` (RC and EC, minutes each)
};

/// Exit code: 0, 1 if a run failed, 2 bad input.
int benchCommand(const BenchOptions& options);

}  // namespace aerocosim
