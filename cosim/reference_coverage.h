#pragma once
/// @file
/// Whether the references a controller published cover a run well enough to measure tracking
/// against them. A controller that publishes none, or stops, leaves a tracking error that is
/// no error at all: such a metric fails (named in "failed_metrics"), it is never a zero.

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace aerocosim {

/// References further apart than this many controller periods and this share of the run (or as
/// far from the first or the last logged tick) leave the tracking unmeasured: a controller that
/// stalls for a few dozen ticks of a real-time run has still been measured, one that stopped
/// publishing has not.
constexpr int64_t kMaxReferenceGapPeriods = 10;
constexpr double kMaxReferenceGapShare = 0.05;

/// "" when the references at `ticks` (the plant ticks they were compared at, sorted) reach from
/// tick 0 to `last_tick` without a gap wider than both kMaxReferenceGapPeriods controller periods
/// and kMaxReferenceGapShare of the run; else why not.
inline std::string referenceCoverageProblem(const std::vector<int64_t>& ticks, int64_t last_tick,
                                            int64_t controller_period_ticks, const std::string& channel) {
  if (ticks.empty()) return "no " + channel + " message in the log (the controller published no reference)";
  const int64_t limit = std::max<int64_t>(kMaxReferenceGapPeriods * controller_period_ticks,
                                          static_cast<int64_t>(kMaxReferenceGapShare * static_cast<double>(last_tick)));
  int64_t previous = 0, widest = 0, widest_from = 0;
  for (const int64_t tick : ticks) {
    if (tick - previous > widest) {
      widest = tick - previous;
      widest_from = previous;
    }
    previous = tick;
  }
  if (last_tick - previous > widest) {
    widest = last_tick - previous;
    widest_from = previous;
  }
  if (widest <= limit) return "";
  return "no " + channel + " from tick " + std::to_string(widest_from) + " to " + std::to_string(widest_from + widest) +
         " (" + std::to_string(widest) + " ticks; at most " + std::to_string(limit) +
         ", the larger of 10 controller periods and 5 % of the run, may pass without one): the references are stale";
}

/// Records a failed metric in a run's metrics: {"name", "why"} in "failed_metrics".
inline void addFailedMetric(nlohmann::json& metrics, const std::string& name, const std::string& why) {
  metrics["failed_metrics"].push_back({{"name", name}, {"why", why}});
}

/// A vehicle analyzer's last step: when its references do not cover the run (`compared`: the
/// ticks a reference was compared at, in any order), its tracking figures are no figures: the
/// "rms_error" and "max_error" entries, "tracking_error_m" and the headline entries
/// `is_tracking` names become null, and the metric "tracking" fails, saying why.
template <typename IsTracking>
void failTrackingUnlessCovered(nlohmann::json& metrics, std::vector<int64_t> compared, int64_t last_tick,
                               int64_t controller_period_ticks, const std::string& channel, IsTracking is_tracking) {
  std::sort(compared.begin(), compared.end());
  const std::string why = referenceCoverageProblem(compared, last_tick, controller_period_ticks, channel);
  if (why.empty()) return;
  for (const char* kind : {"rms_error", "max_error"})
    for (auto& v : metrics[kind]) v = nullptr;
  metrics["tracking_error_m"] = nullptr;
  for (auto& h : metrics["headline"])
    if (is_tracking(h["name"].template get<std::string>())) h["value"] = nullptr;
  addFailedMetric(metrics, "tracking", why);
}

}  // namespace aerocosim
