#pragma once
/// @file
/// A plant stops the run when its state runs away: a component that is not finite or past
/// kStateRunawayLimit. Its error names the time, the component and its value in one format, so
/// that a run's analysis can read it back from the plant's last status and judge the vehicle
/// lost by then (cosim/verdict.h), whatever the vehicle's own watch saw before.

#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

namespace aerocosim {

/// [state units] past this the state has run away (far beyond any vehicle's workspace or rates).
constexpr double kStateRunawayLimit = 1e4;

struct StateRunaway {
  double time_s = 0.0;
  std::string component;  ///< e.g. "vx[m/s]"
  double value = 0.0;
};

inline bool runsAway(double x) { return !std::isfinite(x) || std::fabs(x) > kStateRunawayLimit; }

/// "plant: the state diverged at t = 4.694000 s (vx[m/s] = -22439939820.413898)"
inline std::runtime_error stateRunawayError(const StateRunaway& r) {
  return std::runtime_error("plant: the state diverged at t = " + std::to_string(r.time_s) + " s (" + r.component +
                            " = " + std::to_string(r.value) + ")");
}

/// The runaway a text (an error, a status "failed: ...") reports, if it reports one.
inline std::optional<StateRunaway> parseStateRunaway(const std::string& text) {
  const std::size_t at = text.find("plant: the state diverged at t = ");
  if (at == std::string::npos) return std::nullopt;
  StateRunaway r;
  char component[128] = {0};
  if (std::sscanf(text.c_str() + at, "plant: the state diverged at t = %lf s (%127s = %lf)", &r.time_s, component,
                  &r.value) != 3)
    return std::nullopt;
  r.component = component;
  return r;
}

}  // namespace aerocosim
