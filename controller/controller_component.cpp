#include "controller/controller_component.h"

#include <cmath>

#include "aerocosim/actuator_cmd_t.hpp"
#include "aerocosim/event_t.hpp"
#include "aerocosim/reference_t.hpp"
#include "cosim/channels.h"
#include "cosim/run_identity.h"
#include "models/pvtol_arm/pvtol_arm_model.h"

namespace aerocosim {
namespace {

std::array<ChannelLoop, 3> loopsOf(const ControllerConfig& c) {
  return {placePoles(c.x_m), placePoles(c.z_m), placePoles(c.theta12)};
}

}  // namespace

Schedule ControllerComponent::scheduleFor(const Scenario& s) {
  const int64_t period = std::llround(s.rates.plant_hz / s.rates.controller_hz);
  return Schedule{period, 0};
}

ControllerComponent::ControllerComponent(lcm::LCM& lcm, const Scenario& scenario)
    : LockstepParticipant(lcm, "controller", scheduleFor(scenario), runIdOf(dumpScenario(scenario)),
                          scenario.lockstep),
      scenario_(scenario),
      nominal_(scenario.vehicle),
      trajectory_(scenario.trajectory),
      law_(scenario.vehicle, loopsOf(scenario.controller)),
      period_s_(scheduleFor(scenario).period * scenario.stepSeconds()) {
  inbox().on<sensor_position_t>(channels::kSensorPosition, [this](const sensor_position_t& m) { position_ = m; });
  inbox().on<sensor_attitude_t>(channels::kSensorAttitude, [this](const sensor_attitude_t& m) { attitude_ = m; });
  inbox().on<sensor_joint_t>(channels::kSensorJoint, [this](const sensor_joint_t& m) { joint_ = m; });
  // The extension starts at the nominal hover input of the trajectory's first point.
  nominal_.joint = JointType::Rigid;
  nominal_.d1.setZero();
  const Eigen::Vector3d& y0 = scenario.trajectory.start;
  const pvtol::Equilibrium eq = pvtol::hoverEquilibrium(nominal_, y0[0], y0[1], y0[2]);
  ext_.ut = eq.u[0];
  ext_.tau = eq.u[2];
}

void ControllerComponent::raiseEvent(const tick_t& tick, const std::string& kind, const std::string& detail,
                                     double value) {
  event_t e;
  e.source = name();
  e.kind = kind;
  e.detail = detail;
  e.value = value;
  publisher().publish(channels::forParticipant(channels::kEventPrefix, name()), e, tick.header.tick,
                      tick.header.sim_time_ns);
}

void ControllerComponent::onTick(const tick_t& tick) {
  if (!position_ || !attitude_ || !joint_) return;  // nothing measured yet: the plant holds its input
  const double t = tick.header.sim_time_ns * 1e-9;
  // Measured state (Remark 3). The camera sees P_C1; with the nominal d1 = 0, P_M = P_C1.
  const double th1 = attitude_->theta1, w1 = attitude_->theta1_dot;
  const Eigen::Vector2d d1 = nominal_.d1;
  const Eigen::Vector2d pm(position_->p[0] + std::cos(th1) * d1.x() + std::sin(th1) * d1.y(),
                           position_->p[1] - std::sin(th1) * d1.x() + std::cos(th1) * d1.y());
  const Eigen::Vector2d vm(position_->v[0] + (-std::sin(th1) * d1.x() + std::cos(th1) * d1.y()) * w1,
                           position_->v[1] + (-std::cos(th1) * d1.x() - std::sin(th1) * d1.y()) * w1);
  const Eigen::Vector4d q(pm.x(), pm.y(), th1, th1 + joint_->theta2);
  const Eigen::Vector4d qd(vm.x(), vm.y(), w1, w1 + joint_->theta2_dot);

  // Sampled-data timing. ext_ is the input model at A_k = t_k + delay, where the command
  // computed now starts to act; it is held for one period T. The law is evaluated at the
  // middle of that interval, on the state predicted there by the model (delay compensation
  // without numerical differentiation), so y^(4) = v holds on average over the interval.
  // The measured state is as old as the attitude sample it is built on (the 30 Hz position
  // is zero-order held, as in the paper); predict from the sample's time.
  const double delay = scenario_.controller.delay_ticks * scenario_.stepSeconds();
  const double T = period_s_;
  const double age = t - attitude_->header.sim_time_ns * 1e-9;
  const double s_pred = age + delay + 0.5 * T;
  const RcExtension ext_now = ext_.advanced(-(age + delay), ubar_prev_);  // the input acting at the sample
  Eigen::Vector4d q_pred, qd_pred;
  law_.predict(q, qd, ext_now, ubar_prev_, s_pred, q_pred, qd_pred);
  RcExtension ext_pred = ext_now.advanced(s_pred, ubar_prev_);

  // Singularity guard: Gbar is singular at u_t = 0 (43); never invert it below the guard.
  const double guard = scenario_.controller.thrust_guard_n;
  if (ext_pred.ut < guard) {
    if (!guard_active_) raiseEvent(tick, "thrust_guard", "u_t below the guard in the decoupling inverse", ext_pred.ut);
    ext_pred.ut = guard;
    guard_active_ = true;
  } else {
    guard_active_ = false;
  }
  const FlatOutputReference ref = trajectory_.at(t - age + s_pred);
  const RcDflLaw::Result r = law_.compute(q_pred, qd_pred, ext_pred, ref, integral_e_);
  for (int i = 0; i < 3; ++i) integral_e_[i] += (ref.d[0][i] - r.lin.y[0][i]) * T;

  // The plant holds the command over [A_k, A_k + T]: send the input model's midpoint value.
  const RcExtension mid = ext_.advanced(0.5 * T, r.ubar);
  actuator_cmd_t cmd;
  cmd.u_t = mid.ut;
  cmd.u_r = r.ubar[1];
  cmd.tau = mid.tau;
  publisher().publish(channels::kActuatorCmd, cmd, tick.header.tick, tick.header.sim_time_ns);

  const FlatOutputReference ref_now = trajectory_.at(t);
  reference_t rm;
  for (int i = 0; i < 3; ++i) {
    rm.y[i] = ref_now.d[0][i];
    rm.y_d1[i] = ref_now.d[1][i];
    rm.y_d2[i] = ref_now.d[2][i];
    rm.y_d3[i] = ref_now.d[3][i];
    rm.y_d4[i] = ref_now.d[4][i];
  }
  publisher().publish(channels::kReference, rm, tick.header.tick, tick.header.sim_time_ns);

  ext_ = ext_.advanced(T, r.ubar);  // now at A_k+1
  ubar_prev_ = r.ubar;
}

}  // namespace aerocosim
