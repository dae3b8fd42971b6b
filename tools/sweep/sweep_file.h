#pragma once
/// @file
/// SWEEP.yaml: a sweep written down (docs/sweep.md):
///   scenario: rc_on_rg_tracking      # a file (relative to this one) or a scenario's name
///   grid:                            # axes: key of the resolved scenario -> values
///     vehicle.params.d1[0]: [-0.08, 0, 0.08]
///   set: {duration_s: 2}             # on every run
///   seeds: 8                         # a Monte-Carlo: 8 seeds from base_seed (or a list: [1, 5, 9])
///   base_seed: 100                   # default: the scenario's seed
///   jobs: 2                          # runs at a time (default: the cores)
///   multiprocess: false              # four processes per run, each run on its own LCM URL
///   netns: false                     # multi-process runs each in a private network namespace (root)
///   keep_logs: false
///   unstable_error_m: 0.5
///   out: runs/mc                     # the sweep directory (relative to the working directory)

#include <optional>
#include <string>

#include "tools/sweep/sweep.h"

namespace aerocosim {

struct SweepFile {
  SweepSpec spec;
  std::optional<int> jobs;
  std::string out_dir;  ///< "" when the file names none
};

/// Whether `path` is a YAML file whose top level has a `scenario:` key (a scenario has none).
bool isSweepFile(const std::string& path);

/// Reads and checks a SWEEP.yaml; throws ScenarioError naming the file, the key and what is
/// allowed (an unknown key, a value of the wrong kind, an empty axis).
SweepFile readSweepFile(const std::string& path);

}  // namespace aerocosim
