#pragma once
/// @file
/// `aerocosim sweep`: runs a scenario over a grid of values (cartesian product of the axes),
/// each point an in-process run in its own process, several at a time, then tabulates the
/// metrics and whether each point stayed stable (sweep.csv, sweep.json).

#include <string>
#include <vector>

namespace aerocosim {

/// One axis: a key of the resolved scenario ("vehicle.params.ke", "vehicle.params.d1[0]") and its values
/// (YAML scalars or flow sequences).
struct SweepAxis {
  std::string key;
  std::vector<std::string> values;
};

struct SweepOptions {
  std::string scenario_path;
  std::string out_dir;
  std::vector<SweepAxis> axes;
  int jobs = 2;
  bool keep_logs = false;
  bool progress = true;  ///< "points done" on a terminal
  double unstable_error_m = 0.5;  ///< a point whose max position error exceeds this is unstable
};

/// "vehicle.params.d1[0]=-0.08,0,0.08" -> axis; throws std::invalid_argument naming the problem.
SweepAxis parseSweepAxis(const std::string& text);

/// Returns the exit code: 0 when every point ran (stable or not), 1 on a failure of the
/// sweep itself, 2 on bad input.
int sweepCommand(const SweepOptions& options);

}  // namespace aerocosim
