#pragma once
/// @file
/// Whether a run kept its vehicle: "verdict" in a run's metrics is {"status": "tracked"}, or
/// {"status": "lost", "time_s", "quantity", "value", "limit"}: the first time a watched quantity
/// crossed its limit (a position error past `position_error_m`, an attitude past 90 deg). A run
/// whose vehicle was lost did not complete its experiment, whatever its log says.

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "cosim/state_runaway.h"

namespace aerocosim {

/// The limits the verdict is judged by, written into the metrics as "verdict_limits" by the
/// generic analysis before the vehicle's finish() reads them.
struct VerdictLimits {
  /// [m] the position error past which a vehicle counts as lost (a sweep point as unstable).
  double position_error_m = 0.5;
  /// [rad] the attitude (tilt from level, or attitude error) past which it counts as lost.
  double attitude_rad = M_PI / 2;
};

inline nlohmann::json toJson(const VerdictLimits& l) {
  return {{"position_error_m", l.position_error_m}, {"attitude_rad", l.attitude_rad}};
}
inline VerdictLimits verdictLimitsOf(const nlohmann::json& metrics) {
  VerdictLimits l;
  if (metrics.contains("verdict_limits")) {
    l.position_error_m = metrics["verdict_limits"].value("position_error_m", l.position_error_m);
    l.attitude_rad = metrics["verdict_limits"].value("attitude_rad", l.attitude_rad);
  }
  return l;
}

/// The first crossing of a limit.
struct LostVehicle {
  double time_s;
  std::string quantity;  ///< "position error", "attitude", ...
  double value, limit;
};

/// The earlier of two crossings (either may be none).
inline std::optional<LostVehicle> earlier(const std::optional<LostVehicle>& a, const std::optional<LostVehicle>& b) {
  if (!a) return b;
  if (!b) return a;
  return b->time_s < a->time_s ? b : a;
}

inline void writeVerdict(nlohmann::json& metrics, const std::optional<LostVehicle>& lost) {
  if (!lost) {
    metrics["verdict"] = {{"status", "tracked"}};
    return;
  }
  metrics["verdict"] = {{"status", "lost"},
                        {"time_s", lost->time_s},
                        {"quantity", lost->quantity},
                        {"value", lost->value},
                        {"limit", lost->limit}};
}

/// A plant that stopped the run for a runaway state (its last status, e.g. "failed: plant: the
/// state diverged at t = ..."): the vehicle is lost by then, if the vehicle's watch (a limit it
/// may never reach: an attitude error that starts near 90 deg, a blow-up within a few ticks) did
/// not see it earlier.
inline void judgeRunaway(nlohmann::json& metrics, const std::string& plant_status) {
  const std::optional<StateRunaway> r = parseStateRunaway(plant_status);
  if (!r) return;
  const nlohmann::json v = metrics.value("verdict", nlohmann::json::object());
  if (v.value("status", "") == "lost" && v.value("time_s", r->time_s) <= r->time_s) return;
  writeVerdict(metrics,
               LostVehicle{r->time_s, "plant state " + r->component + " (ran away)",
                           std::isfinite(r->value) ? std::fabs(r->value) : kStateRunawayLimit, kStateRunawayLimit});
}

/// "lost at t = 1.234 s: position error 0.61 over 0.5", "" for a tracked run.
inline std::string verdictText(const nlohmann::json& metrics) {
  if (!metrics.contains("verdict") || metrics["verdict"].value("status", "") != "lost") return "";
  const auto& v = metrics["verdict"];
  char line[256];
  std::snprintf(line, sizeof(line), "the vehicle was lost at t = %.3f s: %s %.4g over its limit %.4g",
                v["time_s"].get<double>(), v["quantity"].get<std::string>().c_str(), v["value"].get<double>(),
                v["limit"].get<double>());
  return line;
}

}  // namespace aerocosim
