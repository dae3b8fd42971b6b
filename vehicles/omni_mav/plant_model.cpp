#include "vehicles/omni_mav/plant_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "cosim/run_identity.h"
#include "cosim/state_runaway.h"
#include "models/omni_mav/aba.h"
#include "models/omni_mav/kinematics.h"
#include "vehicles/omni_mav/initial_state.h"

namespace aerocosim::omni_mav {
namespace {

constexpr int kP = 0, kQuat = 3, kV = 7, kW = 10, kQt = 13, kQtd = 19, kQ5 = 25, kWork = 27, kInternal = 33, kBeta = 34;

}  // namespace

Plant::Plant(const Scenario& s)
    : config_(configOf(s)),
      truth_(trueParameters(config_)),
      step_s_(s.stepSeconds()),
      rng_(streamSeed(s.seed, "plant.actuator_noise")) {}

omni_mav::State Plant::stateOf(const double* x) {
  omni_mav::State s;
  s.p = Eigen::Map<const Eigen::Vector3d>(x + kP);
  s.R = omni_mav::rotationFromQuaternion<double>(Eigen::Map<const Eigen::Vector4d>(x + kQuat));
  s.v = Eigen::Map<const Eigen::Vector3d>(x + kV);
  s.w = Eigen::Map<const Eigen::Vector3d>(x + kW);
  s.qt = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(x + kQt);
  s.qtd = Eigen::Map<const Eigen::Matrix<double, 6, 1>>(x + kQtd);
  s.q5 = Eigen::Map<const Eigen::Vector2d>(x + kQ5);
  return s;
}

void Plant::initialState(double* x, double* u) const {
  std::fill(x, x + kStateSize, 0.0);
  const Start start = startOf(config_.initial, truth_);
  std::copy(start.x.begin(), start.x.end(), x);
  std::copy(start.u.begin(), start.u.end(), u);
}

void Plant::powers(const omni_mav::State& s, const double* u, double* input_power, double& internal_power) const {
  Terms<double> t;
  omni_mav::computeTerms<double>(truth_, s, Eigen::Vector4d(u[0], u[1], u[2], u[3]), t, s.p);
  powers(s, t, u, input_power, internal_power);
}

void Plant::powers(const omni_mav::State& s, const Terms<double>& t, const double* u, double* input_power,
                   double& internal_power) {
  internal_power = 0.0;
  for (int l = 0; l < 3; ++l) {
    const omni_mav::LinkTerms<double>& L = t.link[l];
    input_power[l] = L.W_app.dot(L.V);  // wrench . twist, both about the same point
    internal_power += L.tau1 * L.qd1 + L.tau2 * L.qd2;
  }
  // B5 turns with the servo rates about its joint centre: propeller 5's wrench works on B5's
  // twist, and the servos, holding the massless B5 against its drag torque, do the opposite
  // of the part due to their own rates (so the sum is the wrench on the base's twist).
  const Eigen::Vector3d ex = s.R.col(0), ey = s.R * omni_mav::rotX<double>(s.q5(0)) * Eigen::Vector3d::UnitY();
  const double servo1 = t.W1_app.dot(omni_mav::revoluteScrew<double>(ex, t.centre5)) * u[4];
  const double servo2 = t.W1_app.dot(omni_mav::revoluteScrew<double>(ey, t.centre5)) * u[5];
  input_power[3] = t.W1_app.dot(t.V1) + servo1 + servo2;
  input_power[4] = -servo1;
  input_power[5] = -servo2;
}

namespace {

/// x' of the mechanical part of x at its state s with the accelerations a and servo rates u[4..5].
void writeMechanicalDerivative(const double* x, const omni_mav::State& s, const omni_mav::Accel& a, const double* u,
                               double* xdot) {
  Eigen::Map<Eigen::Vector3d>(xdot + kP) = s.v;
  Eigen::Map<Eigen::Vector4d>(xdot + kQuat) =
      omni_mav::quaternionRateWorld<double>(Eigen::Map<const Eigen::Vector4d>(x + kQuat), s.w);
  Eigen::Map<Eigen::Vector3d>(xdot + kV) = a.p_dd;
  Eigen::Map<Eigen::Vector3d>(xdot + kW) = a.w_d;
  Eigen::Map<Eigen::Matrix<double, 6, 1>>(xdot + kQt) = s.qtd;
  Eigen::Map<Eigen::Matrix<double, 6, 1>>(xdot + kQtd) = a.qt_dd;
  xdot[kQ5] = u[4];
  xdot[kQ5 + 1] = u[5];
}

}  // namespace

void Plant::mechanicalDerivative(const Params& P, const double* x, const double* u, double* xdot) {
  const omni_mav::State s = stateOf(x);
  omni_mav::Input in;
  in.f << u[0], u[1], u[2], u[3];
  in.uv << u[4], u[5];
  writeMechanicalDerivative(x, s, omni_mav::accelerations(P, s, in), u, xdot);
}

void Plant::derivatives(double /*t*/, const double* x, const double* u_applied, double* xdot) const {
  double u[6];
  for (int j = 0; j < 6; ++j) u[j] = u_applied[j] + x[kBeta + j];  // actuator noise (27)
  const omni_mav::State s = stateOf(x);
  Terms<double> t;  // once for the accelerations (ABA about s.p) and the powers
  omni_mav::computeTerms<double>(truth_, s, Eigen::Vector4d(u[0], u[1], u[2], u[3]), t, s.p);
  writeMechanicalDerivative(x, s, omni_mav::accelerationsAbaFromTerms<double>(t, s), u, xdot);
  powers(s, t, u, xdot + kWork, xdot[kInternal]);
  for (int j = 0; j < 6; ++j) xdot[kBeta + j] = 0.0;  // held over the step, advanced in afterStep
}

void Plant::applyLimits(const double* u_cmd, double* u_applied, int8_t* saturated) const {
  const Limits& L = config_.limits;
  for (int j = 0; j < 6; ++j) {
    u_applied[j] = j < 4 ? std::clamp(u_cmd[j], L.thrust_min_n, L.thrust_max_n)
                         : std::clamp(u_cmd[j], -L.servo_rate_max_radps, L.servo_rate_max_radps);
    saturated[j] = u_applied[j] != u_cmd[j];
  }
}

bool Plant::afterStep(double t, double* x) {
  for (int i = 0; i < kWork; ++i)
    if (runsAway(x[i])) {
      const auto q = configurationNames(), v = velocityNames();
      const std::string what = i < kV     ? q[i]
                               : i < kQt  ? v[i - kV]
                               : i < kQtd ? q[i - kQt + 7]
                               : i < kQ5  ? v[i - kQtd + 6]
                                          : q[i - kQ5 + 13];
      throw stateRunawayError({t, what, x[i]});
    }
  Eigen::Map<Eigen::Vector4d> quat(x + kQuat);
  quat.normalize();  // back onto the unit sphere: the integrator drifts off it by ~1e-16 a step
  // Actuator noise (27), beta' = -k beta + mu, advanced exactly over one step for either reading
  // of mu (vehicles/omni_mav/config.h): a sample held over the step adds (1 - a)/k mu; white noise of
  // intensity l^2 adds a Gaussian of variance l^2 (1 - a^2) / 2k (an Ornstein-Uhlenbeck step).
  // Drawn even when disabled, so the stream stays aligned.
  const ActuatorNoise& n = config_.actuator_noise;
  const double a = std::exp(-n.k * step_s_);
  const double sd =
      n.mu == NoiseReading::PerStep ? n.l * (1.0 - a) / n.k : n.l * std::sqrt((1.0 - a * a) / (2.0 * n.k));
  for (int j = 0; j < 6; ++j) {
    const double draw = gauss_(rng_);
    x[kBeta + j] = n.enabled ? a * x[kBeta + j] + sd * draw : 0.0;
  }
  return true;
}

void Plant::fillState(const double* x, const double* u_applied, plant_state_t& m) const {
  const omni_mav::State s = stateOf(x);
  m.nq = 15;
  m.q.assign(x + kP, x + kP + 3);
  m.q.insert(m.q.end(), x + kQuat, x + kQuat + 4);
  m.q.insert(m.q.end(), x + kQt, x + kQt + 6);
  m.q.insert(m.q.end(), x + kQ5, x + kQ5 + 2);
  m.nv = 12;
  m.v.assign(x + kV, x + kV + 6);
  m.v.insert(m.v.end(), x + kQtd, x + kQtd + 6);
  m.kinetic_energy = omni_mav::kineticEnergy(truth_, s);
  m.gravity_energy = omni_mav::potentialEnergy(truth_, s);
  m.elastic_energy = 0.0;  // PJD2's spring torque has no potential (docs/errata.md, O10): internal work
  m.energy = m.kinetic_energy + m.gravity_energy;
  double u[6], internal = 0.0;
  for (int j = 0; j < 6; ++j) u[j] = u_applied[j] + x[kBeta + j];
  m.input_power.resize(6);
  powers(s, u, m.input_power.data(), internal);
  m.work.assign(x + kWork, x + kWork + 6);
  m.internal_work = x[kInternal];
  m.n_extra = 11;
  m.extra.resize(11);
  const auto props = omni_mav::propellers(truth_, s);
  double total = 0.0;
  for (int i = 0; i < 4; ++i) {
    m.extra[i] = std::acos(std::clamp(props[i].axis.z(), -1.0, 1.0));  // tilt from the vertical
    total += u[i];
  }
  m.extra[4] = total / (truth_.m_tot() * truth_.g);
  for (int j = 0; j < 6; ++j) m.extra[5 + j] = x[kBeta + j];
}

std::vector<std::string> Plant::inputNames() const {
  return {"f2[N]", "f3[N]", "f4[N]", "f5[N]", "u_v1[rad/s]", "u_v2[rad/s]"};
}
std::vector<std::string> Plant::configurationNames() const {
  return {"x[m]",     "y[m]",     "z[m]",     "quat_w",   "quat_x",   "quat_y",   "quat_z",  "q21[rad]",
          "q22[rad]", "q31[rad]", "q32[rad]", "q41[rad]", "q42[rad]", "q51[rad]", "q52[rad]"};
}
std::vector<std::string> Plant::velocityNames() const {
  return {"vx[m/s]",        "vy[m/s]",        "vz[m/s]",        "wx[rad/s]",      "wy[rad/s]",      "wz[rad/s]",
          "q21_dot[rad/s]", "q22_dot[rad/s]", "q31_dot[rad/s]", "q32_dot[rad/s]", "q41_dot[rad/s]", "q42_dot[rad/s]"};
}
std::vector<std::string> Plant::extraNames() const {
  return {"tilt2[rad]", "tilt3[rad]", "tilt4[rad]", "tilt5[rad]",      "thrust_ratio",   "beta_f2[N]",
          "beta_f3[N]", "beta_f4[N]", "beta_f5[N]", "beta_uv1[rad/s]", "beta_uv2[rad/s]"};
}

}  // namespace aerocosim::omni_mav
