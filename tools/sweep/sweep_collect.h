#pragma once
/// @file
/// A sweep's tables from its points' results: sweep.csv and sweep.json (one row per run: the
/// axes, the seed, the status, the vehicle's headline metrics, effort and saturation), and
/// aggregate.csv (one row per grid point: how many runs were stable, unstable, diverged or
/// failed, and each metric's mean, standard deviation, minimum and maximum over its seeds: the
/// envelope of a Monte-Carlo). Failed runs keep their row, with why, and are listed.

#include <string>

#include "tools/sweep/sweep_plan.h"

namespace aerocosim {

/// Writes the tables into the sweep directory and prints a table and the failed runs.
/// Returns 0 when no run failed, 1 when one did (or had no result) or a table could not be written.
int collectSweep(const SweepPlan& plan);

}  // namespace aerocosim
