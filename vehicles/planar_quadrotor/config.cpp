#include "vehicles/planar_quadrotor/config.h"

#include <string>
#include <utility>

#include "cosim/number_text.h"

namespace aerocosim::planar_quadrotor {

// ---- the one list of the section's fields, shared by FieldReader and FieldWriter ----

template <typename V>
void visitFields(V& v, Params& p) {
  v.field("m", p.m, Check::positive());
  v.field("J", p.J, Check::positive());
  v.field("g", p.g, Check::positive());
}
template <typename V>
void visitFields(V& v, Limits& l) {
  v.field("thrust_min_n", l.thrust_min_n, Check::nonNegative());
  v.field("thrust_max_n", l.thrust_max_n, Check::positive());
  v.field("torque_max_nm", l.torque_max_nm, Check::positive());
}
template <typename V>
void visitFields(V& v, Deviations& d) {
  v.field("enabled", d.enabled);
  v.field("mass_pct", d.mass_pct, Check::range(0.0, 50.0));
  v.field("inertia_pct", d.inertia_pct, Check::range(0.0, 50.0));
}
template <typename V>
void visitFields(V& v, Noise& n) {
  v.field("enabled", n.enabled);
  v.field("position_3sigma_m", n.position_m, Check::nonNegative());
  v.field("velocity_3sigma_mps", n.velocity_mps, Check::nonNegative());
  v.field("attitude_3sigma_rad", n.attitude_rad, Check::nonNegative());
  v.field("rate_3sigma_radps", n.rate_radps, Check::nonNegative());
}
template <typename V>
void visitFields(V& v, SensorRates& r) {
  v.field("position_hz", r.position_hz, Check::positive());
  v.field("attitude_hz", r.attitude_hz, Check::positive());
}
template <typename V>
void visitFields(V& v, OutputLoop& l) {
  v.field("pole_radps", l.pole_radps, Check::positive());
  v.field("integral", l.integral);
}
template <typename V>
void visitFields(V& v, ControllerConfig& c) {
  v.section("x", c.x);
  v.section("z", c.z);
  v.field("thrust_guard_n", c.thrust_guard_n, Check::positive());
}
template <typename V>
void visitFields(V& v, MoveConfig& m) {
  v.field("output", m.output, Check::oneOf({"x", "z"}));
  v.field("t0_s", m.t0_s, Check::nonNegative());
  v.field("t1_s", m.t1_s, Check::nonNegative());
  v.field("delta", m.delta);
}
template <typename V>
void visitFields(V& v, TrajectoryConfig& t) {
  v.field("start", t.start);
  v.list("moves", t.moves);
}
template <typename V>
void visitFields(V& v, Config& c) {
  v.section("params", c.params);
  v.section("limits", c.limits);
  v.section("deviations", c.deviations);
  v.section("noise", c.noise);
  v.section("sensor_rates", c.sensor_rates);
  v.section("controller", c.controller);
  v.section("trajectory", c.trajectory);
}

namespace {

/// Checks that involve several fields.
void validateTogether(const Config& c, const Scenario& run, const FieldReader& r) {
  const Limits& L = c.limits;
  if (L.thrust_min_n >= L.thrust_max_n) r.failAt("limits.thrust_min_n", "must be below limits.thrust_max_n");
  // The heaviest true plant the deviations can draw must still be held up.
  const double heaviest = c.params.m * (1.0 + (c.deviations.enabled ? c.deviations.mass_pct / 100.0 : 0.0));
  const double hover = heaviest * c.params.g;
  if (hover >= L.thrust_max_n)
    r.failAt("limits.thrust_max_n", "cannot hold the vehicle's weight, " + shortestNumber(hover) + " N" +
                                        (c.deviations.enabled ? " for the heaviest mass the deviations can draw" : "") +
                                        "; raise it or lower params.m");
  if (c.params.m * c.params.g <= L.thrust_min_n)
    r.failAt("limits.thrust_min_n", "is above the hover thrust m g: the vehicle could never descend");
  if (c.controller.thrust_guard_n >= c.params.m * c.params.g)
    r.failAt("controller.thrust_guard_n", "must be below the hover thrust m g");
  const std::pair<const char*, double> rates[] = {{"position_hz", c.sensor_rates.position_hz},
                                                  {"attitude_hz", c.sensor_rates.attitude_hz}};
  for (const auto& [key, hz] : rates)
    if (hz > run.rates.plant_hz) r.failAt(std::string("sensor_rates.") + key, "cannot exceed rates.plant_hz");
  for (std::size_t i = 0; i < c.trajectory.moves.size(); ++i) {
    const MoveConfig& m = c.trajectory.moves[i];
    const std::string key = "trajectory.moves[" + std::to_string(i) + "]";
    if (m.t1_s <= m.t0_s) r.failAt(key + ".t1_s", "must be after t0_s");
    if (m.t1_s > run.duration_s) r.failAt(key + ".t1_s", "ends after duration_s; shorten the move or run longer");
  }
}

}  // namespace

void Config::write(FieldWriter& w) const {
  Config copy = *this;
  visitFields(w, copy);
}

std::shared_ptr<const Config> Config::read(FieldReader& section, const Scenario& run) {
  auto c = std::make_shared<Config>();
  visitFields(section, *c);
  validateTogether(*c, run, section);
  return c;
}

}  // namespace aerocosim::planar_quadrotor
