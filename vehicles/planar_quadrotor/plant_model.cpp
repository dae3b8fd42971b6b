#include "vehicles/planar_quadrotor/plant_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Core>

#include "cosim/state_runaway.h"
#include "models/planar_quadrotor/dynamics.h"
#include "models/planar_quadrotor/model.h"
#include "vehicles/planar_quadrotor/true_parameters.h"

namespace aerocosim::planar_quadrotor {

Plant::Plant(const Scenario& s) : config_(configOf(s)), truth_(trueParameters(s)) {}

void Plant::initialState(double* x, double* u) const {
  std::fill(x, x + kStateSize, 0.0);
  x[0] = config_.trajectory.start[0];
  x[1] = config_.trajectory.start[1];
  const Eigen::Vector2d hover = hoverInput(truth_);
  u[0] = hover[0];
  u[1] = hover[1];
}

void Plant::derivatives(double /*t*/, const double* x, const double* u, double* xdot) const {
  for (int i = 0; i < kNq; ++i) xdot[i] = x[kNq + i];
  accelerations(truth_, x, u, xdot + kNq);
  // The work of each input is integrated with the state, so a run's energy balance (work in =
  // energy change) holds to the integrator's accuracy, not to a sampling one.
  inputPower(x, x + kNq, u, xdot + 2 * kNq);
}

void Plant::applyLimits(const double* u_cmd, double* u_applied, int8_t* saturated) const {
  const Limits& L = config_.limits;
  const double lo[2] = {L.thrust_min_n, -L.torque_max_nm}, hi[2] = {L.thrust_max_n, L.torque_max_nm};
  for (int j = 0; j < 2; ++j) {
    u_applied[j] = std::clamp(u_cmd[j], lo[j], hi[j]);
    saturated[j] = u_applied[j] != u_cmd[j];
  }
}

bool Plant::afterStep(double t, double* x) {
  for (int i = 0; i < 2 * kNq; ++i)
    if (runsAway(x[i])) {
      const std::string what = i < kNq ? configurationNames()[i] : velocityNames()[i - kNq];
      throw stateRunawayError({t, what, x[i]});
    }
  return false;  // nothing to project: the attitude is an angle
}

void Plant::fillState(const double* x, const double* u_applied, plant_state_t& m) const {
  m.nq = m.nv = kNq;
  m.q.assign(x, x + kNq);
  m.v.assign(x + kNq, x + 2 * kNq);
  const Eigen::Map<const Eigen::Vector3d> q(x), qd(x + kNq);
  m.kinetic_energy = kineticEnergy(truth_, qd);
  m.gravity_energy = potentialEnergy(truth_, q);
  m.elastic_energy = 0.0;
  m.energy = m.kinetic_energy + m.gravity_energy;
  m.input_power.resize(2);
  inputPower(x, x + kNq, u_applied, m.input_power.data());
  m.work.assign(x + 2 * kNq, x + 2 * kNq + 2);
  m.internal_work = 0.0;  // a rigid body without friction: only the inputs do work
  m.n_extra = 0;
  m.extra.clear();
}

std::vector<std::string> Plant::inputNames() const { return {"u_t[N]", "u_r[Nm]"}; }
std::vector<std::string> Plant::configurationNames() const { return {"x[m]", "z[m]", "theta[rad]"}; }
std::vector<std::string> Plant::velocityNames() const { return {"x_dot[m/s]", "z_dot[m/s]", "theta_dot[rad/s]"}; }
std::vector<std::string> Plant::extraNames() const { return {}; }

}  // namespace aerocosim::planar_quadrotor
