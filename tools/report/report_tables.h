#pragma once
/// @file
/// The report's tables: the runs' metrics side by side (from `aerocosim analyze`) with
/// differences and ratios to the first run, and the aliasing check (each vibration mode of the
/// vehicle against each sensor's Nyquist frequency, the controller's and its delay).

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/analysis/run_series.h"

namespace aerocosim {

/// One metric of every run (NaN where a run has none), with its unit.
struct MetricRow {
  std::string name, unit;
  std::vector<double> values;
};

/// The metrics of analyzeRun() of each run, in display order: the vehicle's headline, its
/// other tracking figures, then effort, saturation, work and energy per input and the run's
/// own figures. `input_units` maps an input's name to its unit (effort is in unit^2 s).
std::vector<MetricRow> sideBySide(const std::vector<nlohmann::json>& metrics,
                                  const std::map<std::string, std::string>& input_units);

struct AliasingRow {
  std::string mode;  ///< e.g. "elastic joint"
  double mode_hz;
  std::string sampler;  ///< a sensor channel, or "controller"
  double rate_hz, nyquist_hz;
  double alias_hz;       ///< where the mode appears in the samples (= mode_hz when resolved)
  double delay_s;        ///< the controller's delay (NaN for a sensor)
  double phase_lag_deg;  ///< of that delay at the mode (NaN for a sensor)
  std::string verdict;   ///< "resolved", "near Nyquist", "ALIASED", "delay costs ... "
};

/// Every mode of the run's vehicle (LogTabulator::modes) against each sensor channel and the
/// controller; empty when the vehicle has none.
std::vector<AliasingRow> aliasingCheck(const RunSeries& run);

}  // namespace aerocosim
