#include "vehicles/pvtol_arm/pvtol_plant_model.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "models/pvtol_arm/pvtol_arm_dynamics.h"
#include "models/pvtol_arm/pvtol_arm_model.h"
#include "vehicles/pvtol_arm/pvtol_true_parameters.h"

namespace aerocosim {

std::vector<std::string> pvtolCoordinateNames(int nq, const std::string& suffix, const char* linear_unit,
                                              const char* angular_unit) {
  static const char* names[5] = {"x_m", "z_m", "theta1", "theta12", "theta1m"};
  std::vector<std::string> v;
  for (int i = 0; i < nq; ++i) v.push_back(names[i] + suffix + "[" + (i < 2 ? linear_unit : angular_unit) + "]");
  return v;
}

PvtolPlantModel::PvtolPlantModel(const Scenario& s)
    : config_(pvtolConfig(s)), truth_(trueParameters(s)), nq_(truth_.nq()) {}

void PvtolPlantModel::initialState(double* x, double* u) const {
  const pvtol::Equilibrium eq =
      pvtol::hoverEquilibrium(truth_, config_.trajectory.start, config_.referenceIsCenterOfMass());
  std::fill(x, x + stateSize(), 0.0);
  for (int i = 0; i < nq_; ++i) x[i] = eq.q[i];
  for (int j = 0; j < 3; ++j) u[j] = eq.u[j];
}

void PvtolPlantModel::derivatives(double /*t*/, const double* x, const double* u, double* xdot) const {
  const int n = nq_;
  for (int i = 0; i < n; ++i) xdot[i] = x[n + i];
  pvtol::forwardDynamics(truth_, x, x + n, u, xdot + n);
  // The work of each input is integrated with the state, so the energy balance of a run
  // (work in = energy change) holds to the integrator's accuracy, not a sampling one.
  pvtol::inputPower(truth_, x, x + n, u, xdot + 2 * n);
}

void PvtolPlantModel::applyLimits(const double* u_cmd, double* u_applied, int8_t* saturated) const {
  const ActuatorLimits& L = config_.limits;
  const double lo[3] = {L.ut_min, -L.ur_max, -L.tau_max}, hi[3] = {L.ut_max, L.ur_max, L.tau_max};
  for (int j = 0; j < 3; ++j) {
    u_applied[j] = std::clamp(u_cmd[j], lo[j], hi[j]);
    saturated[j] = u_applied[j] != u_cmd[j];
  }
}

bool PvtolPlantModel::afterStep(double t, double* x) {
  for (int i = 0; i < 2 * nq_; ++i)
    if (!std::isfinite(x[i]) || std::fabs(x[i]) > 1e4) {
      const std::string what = i < nq_ ? configurationNames()[i] : velocityNames()[i - nq_];
      throw std::runtime_error("plant: the state diverged at t = " + std::to_string(t) + " s (" + what + " = " +
                               std::to_string(x[i]) + ")");
    }
  return false;
}

void PvtolPlantModel::fillState(const double* x, const double* u_applied, plant_state_t& m) const {
  m.nq = m.nv = nq_;
  m.q.assign(x, x + nq_);
  m.v.assign(x + nq_, x + 2 * nq_);
  const Eigen::Map<const Eigen::VectorXd> q(x, nq_), qd(x + nq_, nq_);
  m.kinetic_energy = pvtol::kineticEnergy(truth_, q, qd);
  const bool elastic = truth_.joint == JointType::Elastic;
  const double deflection = elastic ? q[3] - q[4] : 0.0;
  const double spring_torque = elastic ? truth_.ke * deflection : 0.0;
  m.elastic_energy = 0.5 * spring_torque * deflection;
  m.gravity_energy = pvtol::potentialEnergy(truth_, q) - m.elastic_energy;
  m.energy = m.kinetic_energy + m.gravity_energy + m.elastic_energy;
  m.input_power.resize(3);
  pvtol::inputPower(truth_, x, x + nq_, u_applied, m.input_power.data());
  m.work.assign(x + 2 * nq_, x + 2 * nq_ + 3);
  m.internal_work = 0.0;  // no friction; the joint spring has its potential
  m.n_extra = 2;
  m.extra = {deflection, spring_torque};
}

std::vector<std::string> PvtolPlantModel::inputNames() const { return {"u_t[N]", "u_r[Nm]", "tau[Nm]"}; }
std::vector<std::string> PvtolPlantModel::configurationNames() const { return pvtolCoordinateNames(nq_, "", "m", "rad"); }
std::vector<std::string> PvtolPlantModel::velocityNames() const {
  return pvtolCoordinateNames(nq_, "_dot", "m/s", "rad/s");
}
std::vector<std::string> PvtolPlantModel::extraNames() const {
  // The spring acts with -k_e psi on the link and +k_e psi on the motor (0 for a rigid joint).
  return {"spring_deflection[rad]", "spring_torque[Nm]"};
}

}  // namespace aerocosim
