#include "vehicles/pvtol_arm/config.h"

#include <cctype>
#include <cmath>
#include <filesystem>

#include "controller/pvtol_arm/dfl_structure.h"
#include "cosim/number_text.h"

namespace aerocosim {

// ChannelGains is the shared control math's (aerocosim::): its field list is found beside it.
template <typename V>
void visitFields(V& v, ChannelGains& g) {
  v.field("pole_radps", g.pole_radps, Check::positive());
  v.field("integral", g.integral);
}

}  // namespace aerocosim

namespace aerocosim::pvtol_arm {

// ---- the one list of the PVTOL section's fields, shared by FieldReader and FieldWriter ----

template <typename V>
void visitFields(V& v, Params& p) {
  v.field("m1", p.m1, Check::positive());
  v.field("mm", p.mm, Check::positive());
  v.field("m2", p.m2, Check::positive());
  v.field("J1", p.J1, Check::positive());
  v.field("Jm", p.Jm, Check::positive());
  v.field("J2", p.J2, Check::positive());
  v.field("d1", p.d1);
  v.field("d2", p.d2);
  v.field("de", p.de);
  v.field("dG", p.dG);
  v.field("ke", p.ke, Check::positive());
  v.field("g", p.g, Check::positive());
}
template <typename V>
void visitFields(V& v, ActuatorLimits& l) {
  v.field("thrust_min_n", l.ut_min, Check::nonNegative());
  v.field("thrust_max_n", l.ut_max, Check::positive());
  v.field("pvtol_torque_max_nm", l.ur_max, Check::positive());
  v.field("motor_torque_max_nm", l.tau_max, Check::positive());
}
template <typename V>
void visitFields(V& v, Deviations& d) {
  v.field("enabled", d.enabled);
  v.field("mass_pct", d.mass_pct, Check::range(0.0, 50.0));
  v.field("inertia_pct", d.inertia_pct, Check::range(0.0, 50.0));
  v.field("d2_m", d.d2_m, Check::range(0.0, 0.1));
  v.field("dG_m", d.dG_m, Check::range(0.0, 0.1));
  v.field("stiffness_pct", d.stiffness_pct, Check::range(0.0, 50.0));
}
template <typename V>
void visitFields(V& v, Noise& n) {
  v.field("enabled", n.enabled);
  v.field("position_3sigma_m", n.position_m, Check::nonNegative());
  v.field("velocity_3sigma_mps", n.velocity_mps, Check::nonNegative());
  v.field("theta1_3sigma_rad", n.theta1_rad, Check::nonNegative());
  v.field("theta1_dot_3sigma_radps", n.theta1_dot_radps, Check::nonNegative());
  v.field("joint_3sigma_rad", n.joint_rad, Check::nonNegative());
  v.field("joint_dot_3sigma_radps", n.joint_dot_radps, Check::nonNegative());
}
template <typename V>
void visitFields(V& v, SensorRates& r) {
  v.field("position_hz", r.position_hz, Check::positive());
  v.field("attitude_hz", r.attitude_hz, Check::positive());
  v.field("joint_hz", r.joint_hz, Check::positive());
}
template <typename V>
void visitFields(V& v, ControllerConfig& c) {
  v.field("type", c.type, Check::oneOf({"rc_dfl", "rg_dfl", "ec_dfl", "eg_dfl"}));
  v.section("x_m", c.x_m);
  v.section("z_m", c.z_m);
  v.section("theta12", c.theta12);
  v.field("thrust_guard_n", c.thrust_guard_n, Check::positive());
  v.field("compensator_Jr", c.compensator_Jr, Check::positive());
  v.field("compensator_kr", c.compensator_kr, Check::positive());
}
template <typename V>
void visitFields(V& v, TrajectoryMove& m) {
  v.field("output", m.output, Check::oneOf({"x_m", "z_m", "theta12"}));
  v.field("t0_s", m.t0_s, Check::nonNegative());
  v.field("t1_s", m.t1_s, Check::nonNegative());
  v.field("delta", m.delta);
}
template <typename V>
void visitFields(V& v, TrajectorySine& s) {
  v.field("output", s.output, Check::oneOf({"x_m", "z_m", "theta12"}));
  v.field("t0_s", s.t0_s, Check::nonNegative());
  v.field("t1_s", s.t1_s, Check::nonNegative());
  v.field("amplitude", s.amplitude);
  v.field("frequency_hz", s.frequency_hz, Check::positive());
  v.field("fade_s", s.fade_s, Check::positive());
}
template <typename V>
void visitFields(V& v, TrajectoryConfig& t) {
  v.field("start", t.start);
  v.list("moves", t.moves);
  v.list("sines", t.sines);
}
template <typename V>
void visitFields(V& v, Grasp& g) {
  v.field("enabled", g.enabled);
  v.field("t_g_s", g.t_g_s, Check::positive());
  v.field("object_mass_kg", g.object_mass_kg, Check::positive());
  v.field("impact_time_s", g.impact_time_s, Check::positive());
  v.field("controller_knows_mass", g.controller_knows_mass);
}
template <typename V>
void visitFields(V& v, Throw& t) {
  v.field("enabled", t.enabled);
  v.field("plan", t.plan);
  v.field("controller_knows_mass", t.controller_knows_mass);
}
template <typename V>
void visitFields(V& v, Config& c) {
  v.field("case", c.plant_case);
  v.section("params", c.params);
  v.section("limits", c.limits);
  v.section("deviations", c.deviations);
  v.section("noise", c.noise);
  v.section("sensor_rates", c.sensor_rates);
  v.section("controller", c.controller);
  v.section("trajectory", c.trajectory);
  v.section("grasp", c.grasp);
  v.section("throw", c.throwing);
}

namespace {

/// The controller type derived for a case: its own DFL law.
std::string ownLaw(Case c) {
  std::string t = caseName(c) + "_dfl";
  for (char& ch : t) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return t;
}

/// Reads vehicle.throw.plan: a path (relative to the scenario file's folder) or the plan itself
/// as JSON text. The plan read is kept as its text, so the resolved scenario of a run directory
/// (and RUN_META) carries it: the run stands alone when the plan file moves or changes.
/// Starts the reference where the plan starts.
void loadThrowPlan(Config& c, const FieldReader& r) {
  std::string& plan = c.throwing.plan;
  if (plan.empty()) r.failAt("throw.plan", "is missing: name a trajectory.json of `aerocosim plan throw`");
  try {
    if (plan.front() == '{') {
      c.throwing.loaded = std::make_shared<const FlatOutputPlan>(parseFlatOutputPlan(plan, "the inline plan"));
    } else {
      std::filesystem::path path(plan);
      if (path.is_relative()) {
        const std::filesystem::path origin(r.origin());
        const std::filesystem::path base =
            std::filesystem::exists(origin) ? origin.parent_path() : std::filesystem::path();
        path = std::filesystem::absolute(base / path).lexically_normal();
      }
      c.throwing.loaded = std::make_shared<const FlatOutputPlan>(readFlatOutputPlan(path.string()));
    }
  } catch (const std::exception& e) {
    r.failAt("throw.plan", e.what());
  }
  plan = flatOutputPlanJsonLine(*c.throwing.loaded);
  const FlatOutputReference y0 = c.throwing.loaded->spline.at(c.throwing.loaded->spline.t0());
  c.trajectory.start = {y0.d[0][0], y0.d[0][1], y0.d[0][2]};
}

/// Checks that involve several fields.
void validateTogether(const Config& c, const Scenario& run, const FieldReader& r) {
  if (isCoinciding(c.plant_case) && c.params.d1.norm() != 0.0)
    r.failAt("params.d1", "must be [0, 0] for case " + caseName(c.plant_case) + " (joint at the PVTOL CoM); use case " +
                              (isElastic(c.plant_case) ? "EG" : "RG") + " for an offset");
  if (isElastic(c.controllerCase()) != isElastic(c.plant_case))
    r.failAt("controller.type", c.controller.type + " is for a" +
                                    (isElastic(c.controllerCase()) ? "n elastic" : " rigid") + " joint but case " +
                                    caseName(c.plant_case) + " is not; use " +
                                    (isElastic(c.plant_case) ? "ec_dfl or eg_dfl" : "rc_dfl or rg_dfl"));
  if (run.splitController() && dflStructure(c.controllerCase()).order() > 4)
    r.failAt("controller.type", c.controller.type +
                                    " needs the reference up to its 6th derivative and REFERENCE carries 4: the EG law "
                                    "runs with controller.processes: single");
  if (c.limits.ut_min >= c.limits.ut_max) r.failAt("limits.thrust_min_n", "must be below limits.thrust_max_n");
  const double hover = c.params.ms() * c.params.g;
  if (hover >= c.limits.ut_max)
    r.failAt("limits.thrust_max_n", "cannot hold the vehicle's weight; raise it above " + std::to_string(hover));
  const std::pair<const char*, double> sensorRates[] = {{"position_hz", c.sensor_rates.position_hz},
                                                        {"attitude_hz", c.sensor_rates.attitude_hz},
                                                        {"joint_hz", c.sensor_rates.joint_hz}};
  for (const auto& [key, hz] : sensorRates)
    if (hz > run.rates.plant_hz) r.failAt(std::string("sensor_rates.") + key, "cannot exceed rates.plant_hz");
  for (std::size_t i = 0; i < c.trajectory.moves.size(); ++i)
    if (c.trajectory.moves[i].t1_s <= c.trajectory.moves[i].t0_s)
      r.failAt("trajectory.moves[" + std::to_string(i) + "].t1_s", "must be after t0_s");
  if (c.grasp.enabled) {
    const double h = run.stepSeconds();
    const auto onTick = [h](double t) { return std::fabs(t / h - std::round(t / h)) < 1e-6; };
    if (!onTick(c.grasp.t_g_s))
      r.failAt("grasp.t_g_s", "must be a multiple of the plant step (" + std::to_string(h) + " s)");
    if (!onTick(c.grasp.impact_time_s) || c.grasp.impact_time_s < h)
      r.failAt("grasp.impact_time_s", "must be a whole number of plant steps (" + std::to_string(h) + " s)");
    if (c.grasp.t_g_s + c.grasp.impact_time_s > run.duration_s)
      r.failAt("grasp.t_g_s", "the grasp and its impact must end within duration_s");
  }
  if (c.throwing.enabled) {
    if (c.grasp.enabled) r.failAt("throw.enabled", "a run either grasps or throws; disable vehicle.grasp");
    if (!c.trajectory.moves.empty() || !c.trajectory.sines.empty())
      r.failAt("trajectory", "has moves or sines, but with vehicle.throw the plan is the reference; remove them");
    const double h = run.stepSeconds(), t_L = c.throwing.loaded->release_time_s;
    if (std::fabs(t_L / h - std::round(t_L / h)) > 1e-6)
      r.failAt("throw.plan", "the plan's release time " + std::to_string(t_L) + " s is not on a plant tick (" +
                                 std::to_string(h) + " s); plan with --tL on a tick");
    if (t_L >= run.duration_s) r.failAt("throw.plan", "the plan releases after duration_s; run longer");
    // A plan is the optimum of one model: flown by another it is a reference, not that optimum.
    const FlatOutputPlan& plan = *c.throwing.loaded;
    const bool elastic = isElastic(c.plant_case);
    const auto model = [](const std::string& name, bool with_spring, double ke) {
      return name + (with_spring ? " with k_e " + shortestNumber(ke) + " Nm/rad" : "");
    };
    if (plan.plant_case != caseName(c.plant_case) || (elastic && std::fabs(plan.ke - c.params.ke) > 1e-9))
      r.failAt("throw.plan", "was planned for " + model(plan.plant_case, plan.plant_case == "EC", plan.ke) +
                                 ", but the vehicle is " + model(caseName(c.plant_case), elastic, c.params.ke) +
                                 "; plan for this vehicle (`aerocosim plan throw --case " + caseName(c.plant_case) +
                                 (elastic ? " --ke " + shortestNumber(c.params.ke) : "") +
                                 "`) or set vehicle.case and vehicle.params.ke to the plan's");
  }
  for (std::size_t i = 0; i < c.trajectory.sines.size(); ++i) {
    const auto& sn = c.trajectory.sines[i];
    if (sn.t1_s - sn.t0_s < 2.0 * sn.fade_s)
      r.failAt("trajectory.sines[" + std::to_string(i) + "]", "t1_s - t0_s must be at least 2 * fade_s");
  }
}

}  // namespace

Case Config::controllerCase() const {
  const std::string& t = controller.type;
  if (t == "rg_dfl") return Case::RG;
  if (t == "ec_dfl") return Case::EC;
  if (t == "eg_dfl") return Case::EG;
  return Case::RC;
}

void Config::write(FieldWriter& w) const {
  Config copy = *this;
  visitFields(w, copy);
}

std::shared_ptr<const Config> Config::read(FieldReader& section, const Scenario& run) {
  auto c = std::make_shared<Config>();
  // The case decides the defaults (joint type, d1, the controller's law), so read it first.
  section.peek("case", c->plant_case);
  c->params = nominalParams(c->plant_case);
  c->controller.type = ownLaw(c->plant_case);  // unless the scenario names another
  visitFields(section, *c);
  c->params.joint = isElastic(c->plant_case) ? JointType::Elastic : JointType::Rigid;
  if (c->throwing.enabled) loadThrowPlan(*c, section);
  validateTogether(*c, run, section);
  return c;
}

}  // namespace aerocosim::pvtol_arm
