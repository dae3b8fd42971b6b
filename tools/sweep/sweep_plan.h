#pragma once
/// @file
/// A sweep's plan: every run (point) it will make, each point's directory with the resolved
/// scenario it runs (scenario-in.yaml), and DIR/plan.json, from which any host that sees the
/// directory can run a point (`sweep run-point`, a Slurm task) or collect the results.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tools/sweep/sweep.h"

namespace aerocosim {

struct PlannedPoint {
  std::string name;                 ///< its directory in the sweep directory: point-000, ...
  std::size_t grid_point = 0;       ///< the grid point it is a seed of (index into the grid)
  std::vector<std::string> values;  ///< one per axis
  std::optional<uint64_t> seed;     ///< when the sweep is a Monte-Carlo over seeds
  std::string lcm_url;              ///< multi-process runs: an LCM URL no other point uses
};

struct SweepPlan {
  std::string dir;  ///< the sweep directory, absolute
  SweepSpec spec;
  std::vector<PlannedPoint> points;  ///< grid point major, seed minor
  std::size_t grid_points = 0;
  std::string pointDir(std::size_t i) const { return dir + "/" + points[i].name; }
};

/// Validates every point (each scenario as it will run) and only then writes the sweep
/// directory: the point directories with their scenario-in.yaml, and plan.json. Throws
/// ScenarioError naming the point and key, or std::invalid_argument (no axis nor seeds, the
/// directory exists), before writing anything.
SweepPlan planSweep(const SweepSpec& spec, const std::string& out_dir);

/// Reads DIR/plan.json; throws std::runtime_error naming the file when it is missing or bad.
SweepPlan loadSweepPlan(const std::string& dir);

/// udpm URL (ttl=0) of point `index` of a sweep whose URLs start at `base`: group and port
/// differ from those of every other point, so parallel multi-process points never hear each other.
std::string pointLcmUrl(uint64_t base, std::size_t index);

}  // namespace aerocosim
