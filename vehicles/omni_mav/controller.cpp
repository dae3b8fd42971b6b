#include "vehicles/omni_mav/controller.h"

#include <cmath>

#include <Eigen/Geometry>

#include "aerocosim/actuator_cmd_t.hpp"
#include "aerocosim/pose_setpoint_t.hpp"

#include "cosim/bus.h"
#include "cosim/channels.h"
#include "vehicles/omni_mav/channels.h"
#include "vehicles/omni_mav/initial_state.h"
#include "vehicles/omni_mav/plant_model.h"

namespace aerocosim::omni_mav {
namespace {

/// Time constant of the disturbance observer [s]: slower than the error system (poles -1.85,
/// -1.85 +- 2.16j with K_I = 15), so it does not fight (108), and slow enough to average the
/// 30 Hz velocity noise differenced over 2 ms (1 s: PJD2's phase-1 attitude 2.5 deg; 3 s: 1.8 deg).
constexpr double kBiasTau = 3.0;

}  // namespace

ControllerGains gainsOf(const ControllerConfig& c) {
  ControllerGains g;
  g.Kp.setConstant(c.kp);
  g.Kd_bar.setConstant(c.kd);
  g.Ka_bar.setConstant(c.ka);
  g.KI.setConstant(c.integral ? c.ki : 0.0);
  g.f5_min = c.guard_f5_min_n;
  g.rcond_min = c.guard_rcond_min;
  return g;
}

int setpointAt(const Config& c, double t, int& last_phase, ControllerContext& ctx, Setpoint& sp) {
  const int phase = c.phaseAt(t);
  const Phase& ph = c.phases[phase];
  sp.p = ph.p;
  sp.R = rotationXyzDeg(ph.rpy_deg);
  if (phase != last_phase) {
    if (last_phase >= 0) ctx.event("phase", "set-point phase " + std::to_string(phase) + " begins", phase);
    last_phase = phase;
  }
  return phase;
}

KinematicReference carried(const KinematicReference& r, double h) {
  KinematicReference c;
  c.zeta1e = r.zeta1e + h * r.zeta1e_dot + 0.5 * h * h * r.zeta1e_ddot;
  c.zeta1e_dot = r.zeta1e_dot + h * r.zeta1e_ddot;
  c.zeta1e_ddot = r.zeta1e_ddot;
  return c;
}

Controller::Controller(const Scenario& s)
    : config_(configOf(s)),
      period_s_(s.controllerPeriodTicks() * s.stepSeconds()),
      step_s_(s.stepSeconds()),
      period_ticks_(s.controllerPeriodTicks()),
      delay_ticks_(s.controller_delay_ticks),
      law_(config_.params, gainsOf(config_.controller)),
      cascade_(s.splitController()) {
  age_.stage_channel = vehicle_channels::kTwistCommand;
  // The precompensator starts at the thrusts the plant holds before the first command (as the
  // controller computes them, with the nominal parameters).
  initial_command_ = startOf(config_.initial, config_.params).u;
  z_ = Eigen::Vector4d(initial_command_[0], initial_command_[1], initial_command_[2], initial_command_[3]);
}

void Controller::subscribe(Inbox& inbox) {
  inbox.on<omni_position_t>(vehicle_channels::kPosition, [this](const omni_position_t& m) { position_ = m; });
  inbox.on<omni_attitude_t>(vehicle_channels::kAttitude, [this](const omni_attitude_t& m) { attitude_ = m; });
  inbox.on<omni_joints_t>(vehicle_channels::kJoints, [this](const omni_joints_t& m) { joints_ = m; });
  if (cascade_)
    inbox.on<omni_twist_command_t>(vehicle_channels::kTwistCommand, [this](const omni_twist_command_t& m) {
      if (!outer_ || m.header.sim_time_ns >= outer_->header.sim_time_ns) outer_ = m;  // the newest only
    });
}

void measuredBase(const omni_position_t& position, const omni_attitude_t& attitude, double* x) {
  const double age = (attitude.header.sim_time_ns - position.header.sim_time_ns) * 1e-9;
  for (int i = 0; i < 3; ++i) {
    x[i] = position.p[i] + position.v[i] * age;  // the 30 Hz sample carried to the attitude's time
    x[7 + i] = position.v[i];
  }
  const Eigen::Quaterniond q =
      Eigen::Quaterniond(attitude.quat[0], attitude.quat[1], attitude.quat[2], attitude.quat[3]).normalized();
  x[3] = q.w();
  x[4] = q.x();
  x[5] = q.y();
  x[6] = q.z();
  const Eigen::Vector3d w =
      q.toRotationMatrix() * Eigen::Vector3d(attitude.omega_body[0], attitude.omega_body[1], attitude.omega_body[2]);
  for (int i = 0; i < 3; ++i) x[10 + i] = w[i];
}

int64_t Controller::measuredState(double* x) const {
  measuredBase(*position_, *attitude_, x);
  for (int i = 0; i < 6; ++i) {
    x[13 + i] = joints_->q_t[i];
    x[19 + i] = joints_->q_t_dot[i];
  }
  x[25] = joints_->q5[0];
  x[26] = joints_->q5[1];
  return attitude_->header.tick;
}

const Controller::Command& Controller::commandAt(int64_t tick) const {
  const Command* c = &initial_command_;
  for (const auto& [from, u] : sent_)
    if (from <= tick) c = &u;
  return *c;
}

void Controller::predict(double* x, int64_t from, int64_t to, const Eigen::Vector3d& o) const {
  constexpr int n = Plant::kMechanicalSize;
  double k1[n], k2[n], k3[n], k4[n], y[n];
  const double h = step_s_;
  for (int64_t j = from; j < to; ++j) {
    const double* u = commandAt(j).data();
    auto f = [&](const double* xs, double* d) {
      Plant::mechanicalDerivative(config_.params, xs, u, d);
      // The observed mismatch (alpha_w, alpha_o) of the spatial acceleration about o:
      // w_dot += alpha_w, p_ddot += alpha_o + alpha_w x (p - o) (so that v_o_dot += alpha_o).
      const Eigen::Vector3d aw = vdot_bias_.head<3>(), ao = vdot_bias_.tail<3>();
      const Eigen::Vector3d dp = ao + aw.cross(Eigen::Vector3d(xs[0], xs[1], xs[2]) - o);
      for (int i = 0; i < 3; ++i) {
        d[7 + i] += dp[i];
        d[10 + i] += aw[i];
      }
      for (int i = 0; i < 6; ++i) d[19 + i] += qtdd_bias_[i];
    };
    f(x, k1);
    for (int i = 0; i < n; ++i) y[i] = x[i] + 0.5 * h * k1[i];
    f(y, k2);
    for (int i = 0; i < n; ++i) y[i] = x[i] + 0.5 * h * k2[i];
    f(y, k3);
    for (int i = 0; i < n; ++i) y[i] = x[i] + h * k3[i];
    f(y, k4);
    for (int i = 0; i < n; ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    Eigen::Map<Eigen::Vector4d>(x + 3).normalize();
  }
}

void Controller::act(const tick_t& tick, ControllerContext& ctx) {
  if (!position_ || !attitude_ || !joints_) return;  // nothing measured yet: the plant holds its input
  if (cascade_ && !outer_) return;                   // cascade, no command of the outer loop yet: the same
  const double t = tick.header.sim_time_ns * 1e-9;
  Setpoint sp;
  int phase = 0;
  if (cascade_) {  // the outer loop's set-point (it says when a phase begins)
    phase = outer_->phase;
    sp.p = Eigen::Vector3d(outer_->p_e[0], outer_->p_e[1], outer_->p_e[2]);
    sp.R = Eigen::Quaterniond(outer_->quat_e[0], outer_->quat_e[1], outer_->quat_e[2], outer_->quat_e[3])
               .normalized()
               .toRotationMatrix();
  } else {
    phase = setpointAt(config_, t, phase_, ctx, sp);
  }
  // The state where the new command starts to act (tick + delay), predicted from the sample.
  const int64_t apply_tick = tick.header.tick + delay_ticks_;
  double x[Plant::kMechanicalSize];
  const int64_t sample_tick = measuredState(x);
  const Eigen::Vector3d o = law_.origin(sp);
  // Disturbance observer. zeta_2 of the law is the nominal model's Vdot_1; with the +5 % plant it
  // is off by a slowly varying bias c (gravity, inertia and lever-arm mismatch), which (108) can
  // only absorb in its integral, and that integral of zeta_1e - zeta_1 is a position-level state:
  // every change of c (e.g. when the attitude turns) reappears as a pose error that decays only
  // at the kinematic rate K_p (10 s). So c is estimated: the previous sample predicted to this
  // sample's tick (nominal model + bias, the commands sent) against this sample; the innovation of
  // the twist over that interval, divided by it, drives an integrator with time constant kBiasTau.
  if (prev_sample_tick_ >= 0 && sample_tick > prev_sample_tick_) {
    double xp[Plant::kMechanicalSize];
    const Prediction& c = last_prediction_;
    if (c.from == prev_sample_tick_ && c.at == sample_tick && c.origin == o && c.vdot_bias == vdot_bias_ &&
        c.qtdd_bias == qtdd_bias_) {
      std::copy(c.x.begin(), c.x.end(), xp);  // computed on the way to the last command's tick
    } else {
      std::copy(prev_x_.begin(), prev_x_.end(), xp);
      predict(xp, prev_sample_tick_, sample_tick, o);
    }
    const double dt = (sample_tick - prev_sample_tick_) * step_s_;
    const omni_mav::Vector6d innovation =
        (DflController::spatialTwist(Plant::stateOf(x), o) - DflController::spatialTwist(Plant::stateOf(xp), o)) / dt;
    omni_mav::Vector6d joint_innovation;
    for (int i = 0; i < 6; ++i) joint_innovation[i] = (x[19 + i] - xp[19 + i]) / dt;
    if (config_.controller.disturbance_observer && innovation.allFinite() && joint_innovation.allFinite()) {
      vdot_bias_ += (dt / kBiasTau) * innovation;
      qtdd_bias_ += (dt / kBiasTau) * joint_innovation;
    }
  }
  if (sample_tick != prev_sample_tick_) {
    std::copy(x, x + Plant::kMechanicalSize, prev_x_.begin());
    prev_sample_tick_ = sample_tick;
  }
  // The next sample is expected one period on: the prediction passes it on its way when the
  // command acts later than that (the sample is older than the tick acted on).
  last_prediction_ = {sample_tick, sample_tick + period_ticks_, {}, vdot_bias_, qtdd_bias_, o};
  const int64_t next_sample = last_prediction_.at;
  if (next_sample > sample_tick && next_sample <= apply_tick) {
    predict(x, sample_tick, next_sample, o);
    std::copy(x, x + Plant::kMechanicalSize, last_prediction_.x.begin());
    predict(x, next_sample, apply_tick, o);
  } else {
    last_prediction_.from = -1;  // not on the way
    predict(x, sample_tick, apply_tick, o);
  }
  std::optional<KinematicReference> outer;  // cascade: the outer loop's command at the tick it acts from
  if (cascade_) {
    KinematicReference heard;
    for (int i = 0; i < 6; ++i) {
      heard.zeta1e[i] = outer_->zeta1e[i];
      heard.zeta1e_dot[i] = outer_->zeta1e_d1[i];
      heard.zeta1e_ddot[i] = outer_->zeta1e_d2[i];
    }
    outer = carried(heard, (apply_tick - outer_->header.tick) * step_s_);
  }
  const DflController::Output out =
      law_.compute(Plant::stateOf(x), z_, sp, integral_, vdot_bias_, qtdd_bias_, outer ? &*outer : nullptr);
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
  Command sent;
  std::copy(cmd.u.begin(), cmd.u.end(), sent.begin());
  sent_.emplace_back(apply_tick, sent);
  while (sent_.size() > 2 && sent_[1].first <= sample_tick) sent_.pop_front();  // no longer needed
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
  ctx.out.publish(vehicle_channels::kSetpoint, m, tick.header.tick, tick.header.sim_time_ns);
  if (cascade_) {
    age_.stage_tick = outer_->header.tick;
    age_.age_s = (tick.header.tick - outer_->header.tick) * step_s_;
    age_.carried_s = (apply_tick - outer_->header.tick) * step_s_;
    ctx.out.publish(channels::kReferenceAge, age_, tick.header.tick, tick.header.sim_time_ns);
  }
}

}  // namespace aerocosim::omni_mav
