#include "vehicles/omni_mav/omni_controller.h"

#include <Eigen/Geometry>
#include <cmath>

#include "aerocosim/actuator_cmd_t.hpp"
#include "aerocosim/pose_setpoint_t.hpp"
#include "cosim/bus.h"
#include "cosim/channels.h"
#include "vehicles/omni_mav/omni_channels.h"

namespace aerocosim {
namespace {

omni::OmniControllerGains gainsOf(const OmniControllerConfig& c) {
  omni::OmniControllerGains g;
  g.Kp.setConstant(c.kp);
  g.Kd_bar.setConstant(c.kd);
  g.Ka_bar.setConstant(c.ka);
  g.KI.setConstant(c.integral ? c.ki : 0.0);
  g.f5_min = c.guard_f5_min_n;
  g.rcond_min = c.guard_rcond_min;
  return g;
}

}  // namespace

OmniController::OmniController(const Scenario& s)
    : config_(omniConfig(s)),
      period_s_(std::llround(s.rates.plant_hz / s.rates.controller_hz) * s.stepSeconds()),
      law_(config_.params, gainsOf(config_.controller)) {
  // The precompensator starts at the thrusts the plant holds before the first command.
  z_.setConstant(config_.initial.thrust_scale * config_.params.fbar());
}

void OmniController::subscribe(Inbox& inbox) {
  inbox.on<omni_position_t>(omni_channels::kPosition, [this](const omni_position_t& m) { position_ = m; });
  inbox.on<omni_attitude_t>(omni_channels::kAttitude, [this](const omni_attitude_t& m) { attitude_ = m; });
  inbox.on<omni_joints_t>(omni_channels::kJoints, [this](const omni_joints_t& m) { joints_ = m; });
}

int OmniController::phaseAt(double t) const {
  int i = 0;
  while (i + 1 < static_cast<int>(config_.phases.size()) && t + 1e-12 >= config_.phases[i + 1].t0_s) ++i;
  return i;
}

omni::State OmniController::measuredState() const {
  omni::State s;
  s.p = Eigen::Vector3d(position_->p[0], position_->p[1], position_->p[2]);
  s.v = Eigen::Vector3d(position_->v[0], position_->v[1], position_->v[2]);
  const Eigen::Quaterniond q(attitude_->quat[0], attitude_->quat[1], attitude_->quat[2], attitude_->quat[3]);
  s.R = q.normalized().toRotationMatrix();
  s.w = s.R * Eigen::Vector3d(attitude_->omega_body[0], attitude_->omega_body[1], attitude_->omega_body[2]);
  for (int i = 0; i < 6; ++i) {
    s.qt[i] = joints_->q_t[i];
    s.qtd[i] = joints_->q_t_dot[i];
  }
  s.q5 = Eigen::Vector2d(joints_->q5[0], joints_->q5[1]);
  return s;
}

void OmniController::act(const tick_t& tick, ControllerContext& ctx) {
  if (!position_ || !attitude_ || !joints_) return;  // nothing measured yet: the plant holds its input
  const double t = tick.header.sim_time_ns * 1e-9;
  const int phase = phaseAt(t);
  const OmniPhase& ph = config_.phases[phase];
  omni::OmniSetpoint sp;
  sp.p = ph.p;
  sp.R = rotationXyzDeg(ph.rpy_deg);
  if (phase != phase_) {
    if (phase_ >= 0) ctx.event("phase", "set-point phase " + std::to_string(phase) + " begins", phase);
    phase_ = phase;
  }
  const omni::OmniDflController::Output out = law_.compute(measuredState(), z_, sp, integral_);
  if (out.guard_active != guard_active_)
    ctx.event(out.guard_active ? "singularity_guard" : "singularity_guard_off",
              out.guard_active ? "D2 near singular (tilted propeller's thrust or conditioning): damped command"
                               : "D2 regular again",
              out.rcond_D2);
  guard_active_ = out.guard_active;

  // The plant holds the command over one controller period: send the precompensator's thrust
  // at the middle of it, then advance the controller's own states to the next action.
  const double T = period_s_;
  actuator_cmd_t cmd;
  cmd.nu = 6;
  cmd.u.resize(6);
  for (int i = 0; i < 4; ++i) cmd.u[i] = z_[i] + 0.5 * T * out.f_dot[i];
  cmd.u[4] = out.u_v[0];
  cmd.u[5] = out.u_v[1];
  ctx.out.publish(channels::kActuatorCmd, cmd, tick.header.tick, tick.header.sim_time_ns);
  z_ += T * out.f_dot;
  integral_ += T * out.integrand;

  pose_setpoint_t m;
  m.phase = phase;
  for (int i = 0; i < 3; ++i) m.p[i] = sp.p[i];
  const Eigen::Quaterniond qe(sp.R);
  m.quat[0] = qe.w();
  m.quat[1] = qe.x();
  m.quat[2] = qe.y();
  m.quat[3] = qe.z();
  m.det_d2 = out.det_D2;
  m.guard_active = out.guard_active ? 1 : 0;
  ctx.out.publish(omni_channels::kSetpoint, m, tick.header.tick, tick.header.sim_time_ns);
}

}  // namespace aerocosim
