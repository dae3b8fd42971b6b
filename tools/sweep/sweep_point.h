#pragma once
/// @file
/// One point of a sweep: its run (`aerocosim run` on the point's scenario-in.yaml, in its own
/// process, output in run.txt, the run directory in run/) and its result (point.json: exit
/// code and wall time), the same whether the local sweep or a Slurm task runs it.

#include <sys/types.h>

#include <string>

#include "tools/sweep/sweep_plan.h"

namespace aerocosim {

/// Starts point `i`'s run in a child process (which dies with the caller); returns its pid.
/// Throws std::runtime_error when it cannot fork.
pid_t startPoint(const SweepPlan& plan, std::size_t i);

/// After its run ended with `wait_status` (waitpid's) in `wall_s`: writes point.json and, unless
/// the sweep keeps logs, drops the run's log.lcm. Returns the run's exit code.
int finishPoint(const SweepPlan& plan, std::size_t i, int wait_status, double wall_s);

}  // namespace aerocosim
