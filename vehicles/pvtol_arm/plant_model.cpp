#include "vehicles/pvtol_arm/plant_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <Eigen/Core>

#include "cosim/state_runaway.h"
#include "models/pvtol_arm/dynamics.h"
#include "models/pvtol_arm/grasp.h"
#include "models/pvtol_arm/model.h"
#include "vehicles/pvtol_arm/true_parameters.h"

namespace aerocosim::pvtol_arm {

std::vector<std::string> coordinateNames(int nq, const std::string& suffix, const char* linear_unit,
                                         const char* angular_unit) {
  static const char* names[5] = {"x_m", "z_m", "theta1", "theta12", "theta1m"};
  std::vector<std::string> v;
  for (int i = 0; i < nq; ++i) v.push_back(names[i] + suffix + "[" + (i < 2 ? linear_unit : angular_unit) + "]");
  return v;
}

Plant::Plant(const Scenario& s)
    : config_(configOf(s)),
      truth_(trueParameters(s)),
      nq_(truth_.nq()),
      grasped_(pvtol_arm::withGraspedObject(
          truth_, config_.throwing.enabled ? config_.throwing.loaded->object_mass_kg : config_.grasp.object_mass_kg)),
      holding_(config_.throwing.enabled) {}

void Plant::initialState(double* x, double* u) const {
  const pvtol_arm::Equilibrium eq =
      pvtol_arm::hoverEquilibrium(now(), config_.trajectory.start, config_.referenceIsCenterOfMass());
  std::fill(x, x + stateSize(), 0.0);
  for (int i = 0; i < nq_; ++i) x[i] = eq.q[i];
  for (int j = 0; j < 3; ++j) u[j] = eq.u[j];
}

void Plant::derivatives(double /*t*/, const double* x, const double* u, double* xdot) const {
  const int n = nq_;
  for (int i = 0; i < n; ++i) xdot[i] = x[n + i];
  // One sincos per angle for the dynamics and the input powers (the same values either computes).
  const pvtol_arm::Angles<double> an = pvtol_arm::anglesOf(x);
  if (impact_)
    pvtol_arm::forwardDynamicsWithEndEffectorForce(now(), x, x + n, u, impact_force_, xdot + n);
  else
    pvtol_arm::forwardDynamics(now(), an, x, x + n, u, xdot + n);
  // The work of each input is integrated with the state, so the energy balance of a run
  // (work in = energy change) holds to the integrator's accuracy, not a sampling one.
  pvtol_arm::inputPower(now(), an.s1, an.c1, x + n, u, xdot + 2 * n);
  if (tracksInternalWork()) {
    // The impact force's power F . v_E is internal work (between the robot and the object);
    // v_E = v_M + R'(theta12) (d2 + de) theta12' (as in pvtol_arm::points).
    double power = 0.0;
    if (impact_) {
      const pvtol_arm::Rotated<double> e =
          pvtol_arm::rotate(std::sin(x[3]), std::cos(x[3]), Eigen::Vector2d(now().d2 + now().de));
      power = impact_force_.dot(Eigen::Vector2d(x[n] + e.dx * x[n + 3], x[n + 1] + e.dz * x[n + 3]));
    }
    xdot[2 * n + 3] = power;
  }
}

void Plant::applyLimits(const double* u_cmd, double* u_applied, int8_t* saturated) const {
  const ActuatorLimits& L = config_.limits;
  const double lo[3] = {L.ut_min, -L.ur_max, -L.tau_max}, hi[3] = {L.ut_max, L.ur_max, L.tau_max};
  for (int j = 0; j < 3; ++j) {
    u_applied[j] = std::clamp(u_cmd[j], lo[j], hi[j]);
    saturated[j] = u_applied[j] != u_cmd[j];
  }
}

bool Plant::afterStep(double t, double* x) {
  for (int i = 0; i < 2 * nq_; ++i)
    if (runsAway(x[i])) {
      const std::string what = i < nq_ ? configurationNames()[i] : velocityNames()[i - nq_];
      throw stateRunawayError({t, what, x[i]});
    }
  if (config_.grasp.enabled) return afterGraspStep(t, x);
  if (config_.throwing.enabled) return afterThrowStep(t, x);
  return false;
}

namespace {
constexpr double kOnTick = 0.5e-9;  // [s] rounding of t; event times are on ticks (checked when the scenario is read)
}

bool Plant::afterThrowStep(double t, double* x) {
  const FlatOutputPlan& plan = *config_.throwing.loaded;
  const Eigen::Map<const Eigen::VectorXd> q(x, nq_), qd(x + nq_, nq_);
  if (!released_ && t >= plan.release_time_s - kOnTick) {
    const pvtol_arm::Points pts = pvtol_arm::points(grasped_, q, qd);
    const double energy_before = pvtol_arm::totalEnergy(grasped_, q, qd);
    holding_ = false;
    released_ = true;
    // The object takes its kinetic and potential energy with it: internal work of the release.
    x[2 * nq_ + 3] += pvtol_arm::totalEnergy(truth_, q, qd) - energy_before;
    // Ballistic flight in NED (z down), erratum 9: z_e + zdot_e s + g s^2 / 2 = z_g.
    const double g = truth_.g, ze = pts.p_e.y(), vz = pts.v_e.y();
    const double flight = (-vz + std::sqrt(vz * vz + 2.0 * g * (plan.z_ground_m - ze))) / g;
    release_x_e_ = pts.p_e.x();
    landing_t_ = t + flight;
    landing_x_ = pts.p_e.x() + pts.v_e.x() * flight;
    char detail[200];
    std::snprintf(detail, sizeof(detail),
                  "end effector lets %.3f kg go at (%.3f, %.3f) m with (%.3f, %.3f) m/s; it lands at x = %.3f m after "
                  "%.3f s",
                  plan.object_mass_kg, pts.p_e.x(), ze, pts.v_e.x(), vz, landing_x_, flight);
    events_.push_back({"release", detail, landing_x_ - release_x_e_});
    return true;
  }
  if (released_ && !landed_ && t >= landing_t_ - kOnTick) {
    landed_ = true;
    char detail[160];
    std::snprintf(detail, sizeof(detail),
                  "the thrown object reached z_g = %.3f m at t = %.4f s, x = %.4f m (%.4f m "
                  "past the end effector at the release)",
                  plan.z_ground_m, landing_t_, landing_x_, landing_x_ - release_x_e_);
    events_.push_back({"landing", detail, landing_x_ - release_x_e_});
  }
  return false;
}

bool Plant::afterGraspStep(double t, double* x) {
  const Grasp& g = config_.grasp;
  const double on_tick = kOnTick;
  const Eigen::Map<const Eigen::VectorXd> q(x, nq_), qd(x + nq_, nq_);
  if (!holding_ && t >= g.t_g_s - on_tick) {
    const Eigen::Vector2d v_e = pvtol_arm::points(truth_, q, qd).v_e;
    const double energy_before = pvtol_arm::totalEnergy(truth_, q, qd);
    holding_ = impact_ = true;
    impact_force_ = pvtol_arm::graspImpactForce(g.object_mass_kg, v_e, Eigen::Vector2d::Zero(), g.impact_time_s);
    // The switch gives the object the end effector's motion at once: that energy comes from
    // no input, so it is internal work (the impact force then takes its share back).
    x[2 * nq_ + 3] += pvtol_arm::totalEnergy(grasped_, q, qd) - energy_before;
    char detail[200];
    std::snprintf(detail, sizeof(detail),
                  "end effector takes %.3f kg at (%.3f, %.3f) m/s; impact force (%.2f, %.2f) N for %.3f s",
                  g.object_mass_kg, v_e.x(), v_e.y(), impact_force_.x(), impact_force_.y(), g.impact_time_s);
    events_.push_back({"grasp", detail, t});
    return true;
  }
  if (impact_ && t >= g.t_g_s + g.impact_time_s - on_tick) {
    impact_ = false;
    events_.push_back({"impact_end", "the object moves with the end effector", t});
    return true;
  }
  return false;
}

std::vector<PlantModel::Event> Plant::takeEvents() {
  std::vector<Event> out;
  out.swap(events_);
  return out;
}

void Plant::fillState(const double* x, const double* u_applied, plant_state_t& m) const {
  m.nq = m.nv = nq_;
  m.q.assign(x, x + nq_);
  m.v.assign(x + nq_, x + 2 * nq_);
  const Eigen::Map<const Eigen::VectorXd> q(x, nq_), qd(x + nq_, nq_);
  const Params& p = now();
  const pvtol_arm::Angles<double> an = pvtol_arm::anglesOf(x);  // one sincos per angle for the energies and powers
  m.kinetic_energy = pvtol_arm::kineticEnergy(p, an, q, qd);
  const bool elastic = p.joint == JointType::Elastic;
  const double deflection = elastic ? q[3] - q[4] : 0.0;
  const double spring_torque = elastic ? p.ke * deflection : 0.0;
  m.elastic_energy = 0.5 * spring_torque * deflection;
  m.gravity_energy = pvtol_arm::potentialEnergy(p, an, q) - m.elastic_energy;
  m.energy = m.kinetic_energy + m.gravity_energy + m.elastic_energy;
  m.input_power.resize(3);
  pvtol_arm::inputPower(p, an.s1, an.c1, x + nq_, u_applied, m.input_power.data());
  m.work.assign(x + 2 * nq_, x + 2 * nq_ + 3);
  // No friction and the joint spring has its potential: only a grasp or a release does internal work.
  m.internal_work = tracksInternalWork() ? x[2 * nq_ + 3] : 0.0;
  m.n_extra = 2;
  m.extra = {deflection, spring_torque};
}

std::vector<std::string> Plant::inputNames() const { return {"u_t[N]", "u_r[Nm]", "tau[Nm]"}; }
std::vector<std::string> Plant::configurationNames() const { return coordinateNames(nq_, "", "m", "rad"); }
std::vector<std::string> Plant::velocityNames() const { return coordinateNames(nq_, "_dot", "m/s", "rad/s"); }
std::vector<std::string> Plant::extraNames() const {
  // The spring acts with -k_e psi on the link and +k_e psi on the motor (0 for a rigid joint).
  return {"spring_deflection[rad]", "spring_torque[Nm]"};
}

}  // namespace aerocosim::pvtol_arm
