#pragma once
/// @file
/// A sweep past one machine: a Slurm job array whose task i runs point i of the plan
/// (`aerocosim sweep run-point DIR i`) on whichever node Slurm gives it; the sweep directory and
/// this build must be at the same paths on every node (a shared file system).
/// `aerocosim sweep collect DIR` then makes the tables, as a local sweep does.

#include <string>
#include <vector>

#include "tools/sweep/sweep_plan.h"

namespace aerocosim {

/// Writes DIR/slurm/sweep.sbatch (sbatch --array=0-(N-1)); `sbatch_args` become `#SBATCH`
/// lines. Returns its path; throws std::runtime_error naming the file when it cannot be written.
std::string writeSlurmArray(const SweepPlan& plan, const std::vector<std::string>& sbatch_args);

/// Submits the script with sbatch (and with `wait`, until every task has ended). Returns the job
/// id; throws std::runtime_error with sbatch's own words when sbatch is missing or refuses.
std::string submitSlurmArray(const std::string& script, bool wait);

}  // namespace aerocosim
