#include "vehicles/omni_mav/config.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>
#include <yaml-cpp/yaml.h>

namespace aerocosim::omni_mav {

template <typename V>
void visitFields(V& v, Params& p) {
  v.field("m_p", p.m_p, Check::positive());
  v.field("m_a", p.m_a, Check::positive());
  v.field("m_b", p.m_b, Check::positive());
  v.field("a", p.a, Check::positive());
  v.field("c", p.c, Check::positive());
  v.field("g", p.g, Check::positive());
  v.field("I_px", p.I_px, Check::positive());
  v.field("I_py", p.I_py, Check::positive());
  v.field("I_pz", p.I_pz, Check::positive());
  v.field("I_bx", p.I_bx, Check::positive());
  v.field("I_by", p.I_by, Check::positive());
  v.field("I_bz", p.I_bz, Check::positive());
  v.field("b_fx", p.b_fx, Check::nonNegative());
  v.field("b_fy", p.b_fy, Check::nonNegative());
  v.field("k", p.k, Check::range(0.0, 1.0));
}
template <typename V>
void visitFields(V& v, Limits& l) {
  v.field("thrust_min_n", l.thrust_min_n);
  v.field("thrust_max_n", l.thrust_max_n, Check::positive());
  v.field("servo_rate_max_radps", l.servo_rate_max_radps, Check::positive());
}
template <typename V>
void visitFields(V& v, Deviations& d) {
  v.field("enabled", d.enabled);
  v.field("pct", d.pct, Check::range(-50.0, 50.0));
}
template <typename V>
void visitFields(V& v, ActuatorNoise& n) {
  v.field("enabled", n.enabled);
  v.field("l", n.l, Check::nonNegative());
  v.field("k", n.k, Check::positive());
  v.field("mu", n.mu);
}
template <typename V>
void visitFields(V& v, InitialState& s) {
  v.field("p", s.p);
  v.field("rpy_deg", s.rpy_deg, Check::range(-360.0, 360.0));
  v.field("q_t_rad", s.q_t_rad, Check::range(-1.5, 1.5));
  v.field("q_t_dot_radps", s.q_t_dot_radps, Check::range(-10.0, 10.0));
  v.field("q5_rad", s.q5_rad, Check::range(-1.5, 1.5));
  v.field("thrust_scale", s.thrust_scale, Check::range(0.0, 3.0));
}
template <typename V>
void visitFields(V& v, SensorRates& r) {
  v.field("position_hz", r.position_hz, Check::positive());
  v.field("attitude_hz", r.attitude_hz, Check::positive());
  v.field("joints_hz", r.joints_hz, Check::positive());
}
template <typename V>
void visitFields(V& v, SensorNoise& n) {
  v.field("enabled", n.enabled);
  v.field("position_3sigma_m", n.position_m, Check::nonNegative());
  v.field("velocity_3sigma_mps", n.velocity_mps, Check::nonNegative());
  v.field("attitude_3sigma_rad", n.attitude_rad, Check::nonNegative());
  v.field("angular_rate_3sigma_radps", n.angular_rate_radps, Check::nonNegative());
  v.field("joint_3sigma_rad", n.joint_rad, Check::nonNegative());
  v.field("joint_rate_3sigma_radps", n.joint_rate_radps, Check::nonNegative());
}
template <typename V>
void visitFields(V& v, ControllerConfig& c) {
  v.field("kp", c.kp, Check::positive());
  v.field("kd", c.kd, Check::positive());
  v.field("ka", c.ka, Check::positive());
  v.field("ki", c.ki, Check::nonNegative());
  v.field("integral", c.integral);
  v.field("disturbance_observer", c.disturbance_observer);
  v.field("guard_f5_min_n", c.guard_f5_min_n, Check::nonNegative());
  v.field("guard_rcond_min", c.guard_rcond_min, Check::range(0.0, 1.0));
}
template <typename V>
void visitFields(V& v, Phase& ph) {
  v.field("t0_s", ph.t0_s, Check::nonNegative());
  v.field("p", ph.p);
  v.field("rpy_deg", ph.rpy_deg, Check::range(-360.0, 360.0));
}
template <typename V>
void visitFields(V& v, Config& c) {
  v.field("design", c.design);
  v.section("params", c.params);
  v.section("limits", c.limits);
  v.section("deviations", c.deviations);
  v.section("actuator_noise", c.actuator_noise);
  v.section("initial", c.initial);
  v.section("sensor_rates", c.sensor_rates);
  v.section("noise", c.noise);
  v.section("controller", c.controller);
  v.list("phases", c.phases);
}

Eigen::Matrix3d rotationXyzDeg(const Eigen::Vector3d& rpy_deg) {
  const Eigen::Vector3d r = rpy_deg * M_PI / 180.0;
  return (Eigen::AngleAxisd(r[0], Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(r[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r[2], Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

Params trueParameters(const Config& c) {
  Params p = c.params;
  if (!c.deviations.enabled) return p;
  const double s = 1.0 + c.deviations.pct / 100.0;
  for (double* x : {&p.m_p, &p.m_a, &p.m_b, &p.a, &p.c, &p.I_px, &p.I_py, &p.I_pz, &p.I_bx, &p.I_by, &p.I_bz, &p.b_fx,
                    &p.b_fy, &p.k})
    *x *= s;  // g is a constant of nature, not a parameter of the vehicle
  return p;
}

void overrideParams(Params& p, const std::vector<std::string>& name_is_value) {
  YAML::Node node(YAML::NodeType::Map);
  for (const std::string& text : name_is_value) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("--param " + text + ": give NAME=VALUE, e.g. --param c=0.3");
    node[text.substr(0, eq)] = text.substr(eq + 1);
  }
  try {
    FieldReader r(node, "", "--param");
    visitFields(r, p);
    r.finish();
  } catch (const ScenarioError& e) {
    // The node is built here, not read from a file: its "(line 0)" would point nowhere.
    std::string what = e.what();
    if (const auto at = what.find(" (line 0)"); at != std::string::npos) what.erase(at, 9);
    throw std::invalid_argument(what);
  }
}

int Config::phaseAt(double t) const {
  int i = 0;
  while (i + 1 < static_cast<int>(phases.size()) && t + 1e-12 >= phases[i + 1].t0_s) ++i;
  return i;
}

void Config::write(FieldWriter& w) const {
  Config copy = *this;
  visitFields(w, copy);
}

std::shared_ptr<const Config> Config::read(FieldReader& section, const Scenario& run) {
  auto c = std::make_shared<Config>();
  section.peek("design", c->design);  // the design decides the defaults, so read it first
  c->params = omni_mav::nominalParams(c->design);
  visitFields(section, *c);
  c->params.design = c->design;
  if (c->phases.empty()) c->phases.push_back(Phase{0.0, c->initial.p, c->initial.rpy_deg});
  if (c->phases.front().t0_s != 0.0) section.failAt("phases[0].t0_s", "the first phase must start at 0");
  for (std::size_t i = 1; i < c->phases.size(); ++i)
    if (c->phases[i].t0_s <= c->phases[i - 1].t0_s)
      section.failAt("phases[" + std::to_string(i) + "].t0_s", "must be after the previous phase's t0_s");
  if (c->limits.thrust_min_n >= c->limits.thrust_max_n)
    section.failAt("limits.thrust_min_n", "must be below limits.thrust_max_n");
  if (4.0 * c->limits.thrust_max_n <= c->params.m_tot() * c->params.g)
    section.failAt("limits.thrust_max_n", "four propellers cannot hold the vehicle's weight; raise it above " +
                                              std::to_string(c->params.m_tot() * c->params.g / 4.0));
  const std::pair<const char*, double> rates[] = {{"position_hz", c->sensor_rates.position_hz},
                                                  {"attitude_hz", c->sensor_rates.attitude_hz},
                                                  {"joints_hz", c->sensor_rates.joints_hz}};
  for (const auto& [key, hz] : rates)
    if (hz > run.rates.plant_hz) section.failAt(std::string("sensor_rates.") + key, "cannot exceed rates.plant_hz");
  return c;
}

}  // namespace aerocosim::omni_mav
