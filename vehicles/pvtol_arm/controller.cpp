#include "vehicles/pvtol_arm/controller.h"

#include <cmath>

#include "aerocosim/actuator_cmd_t.hpp"
#include "aerocosim/reference_t.hpp"

#include "controller/pvtol_arm/flatness_map.h"
#include "cosim/bus.h"
#include "cosim/channels.h"
#include "models/pvtol_arm/grasp.h"
#include "vehicles/pvtol_arm/channels.h"

namespace aerocosim::pvtol_arm {

namespace {

/// The scenario's law (its case, gains, EG compensator) on the parameters it believes.
DflLaw lawOf(const Config& c, const Params& believed) {
  return DflLaw(c.controllerCase(), believed, {c.controller.x_m, c.controller.z_m, c.controller.theta12},
                CompensatorParams{c.controller.compensator_Jr, c.controller.compensator_kr});
}

}  // namespace

Controller::Controller(const Scenario& s)
    : config_(configOf(s)),
      step_s_(s.stepSeconds()),
      delay_s_(s.controller_delay_ticks * s.stepSeconds()),
      period_s_(s.controllerPeriodTicks() * s.stepSeconds()),
      law_(lawOf(config_, config_.params)) {
  const Throw& th = config_.throwing;
  if (th.enabled && th.controller_knows_mass) {  // the object is at P_E until the release
    law_ = lawOf(config_, pvtol_arm::withGraspedObject(config_.params, th.loaded->object_mass_kg));
    law_holds_object_ = true;
  }
  if (!s.splitController()) {
    trajectory_.emplace(config_);
    startOnReference();
  }
  age_.stage_channel = vehicle_channels::kReference;
}

FlatOutputReference Controller::referenceAt(double t) const {
  if (trajectory_) return trajectory_->at(t);
  FlatOutputReference r;  // y^(5), y^(6) stay 0: split refuses the EG law, the one that uses them
  const double h = t - heard_.stampNs() * 1e-9;
  for (int n = 0; n <= 4; ++n)
    for (int i = 0; i < 3; ++i) r.d[n][i] = heard_.derivativeAfter(n, i, h);
  return r;
}

void Controller::startOnReference() {
  std::array<TrajectoryJet, 3> jets;
  if (trajectory_) {
    jets = trajectory_->jets(delay_s_);
  } else {
    const FlatOutputReference r = referenceAt(delay_s_);
    double factorial = 1.0;
    for (int n = 0; n <= 4; ++n) {
      factorial *= n > 0 ? n : 1;
      for (int i = 0; i < 3; ++i) jets[i].c[n] = r.d[n][i] / factorial;
    }
  }
  const FlatState start = flatnessMap(law_, jets);
  ext_ = start.x;
  ubar_prev_ = start.ubar;
  started_ = true;
}

void Controller::subscribe(Inbox& inbox) {
  inbox.on<sensor_position_t>(vehicle_channels::kSensorPosition, [this](const sensor_position_t& m) { position_ = m; });
  inbox.on<sensor_attitude_t>(vehicle_channels::kSensorAttitude, [this](const sensor_attitude_t& m) { attitude_ = m; });
  inbox.on<sensor_joint_t>(vehicle_channels::kSensorJoint, [this](const sensor_joint_t& m) { joint_ = m; });
  if (!trajectory_)
    inbox.on<reference_t>(vehicle_channels::kReference, [this](const reference_t& m) {
      if (m.header.sim_time_ns >= heard_.stampNs() || !heard_.valid()) heard_.set(m);  // the newest only
    });
}

void Controller::measuredState(DflState& x) const {
  // Remark 3: only measured states. The camera sees P_C1; P_M = P_C1 + R1 d1 with the
  // nominal d1 (zero for the RC and EC laws).
  const double th1 = attitude_->theta1, w1 = attitude_->theta1_dot;
  const Eigen::Vector2d d1 = law_.model().d1;
  const double s1 = std::sin(th1), c1 = std::cos(th1);
  x.q[0] = position_->p[0] + c1 * d1.x() + s1 * d1.y();
  x.q[1] = position_->p[1] - s1 * d1.x() + c1 * d1.y();
  x.qd[0] = position_->v[0] + (-s1 * d1.x() + c1 * d1.y()) * w1;
  x.qd[1] = position_->v[1] + (-c1 * d1.x() - s1 * d1.y()) * w1;
  x.q[2] = th1;
  x.qd[2] = w1;
  x.q[3] = th1 + joint_->theta2;
  x.qd[3] = w1 + joint_->theta2_dot;
  if (law_.model().joint == JointType::Elastic) {  // motor encoder
    x.q[4] = th1 + joint_->theta_m;
    x.qd[4] = w1 + joint_->theta_m_dot;
  }
}

void Controller::act(const tick_t& tick, ControllerContext& ctx) {
  if (!position_ || !attitude_ || !joint_) return;  // nothing measured yet: the plant holds its input
  if (!trajectory_ && !heard_.valid()) return;      // split, no reference heard yet: the same
  if (!started_) startOnReference();
  const double t = tick.header.sim_time_ns * 1e-9;

  // Sampled-data timing. ext_ holds the extension at A_k = t_k + delay, where the command
  // computed now starts to act; the plant holds it for one period T. The law is evaluated
  // at the middle of that interval, on the state predicted there by the model from the
  // measured sample (delay compensation without numerical differentiation), so that
  // y^(r) = v holds on average over the interval. The measured state is as old as the
  // attitude sample it is built on; the 30 Hz position is zero-order held, as in the paper.
  const double delay = delay_s_;
  const double T = period_s_;
  const Grasp& grasp = config_.grasp;
  if (grasp.enabled && grasp.controller_knows_mass && !law_holds_object_ && t + delay >= grasp.t_g_s - 0.5e-9) {
    // The commands acting from the grasp on are computed with the link carrying the object.
    law_ = lawOf(config_, pvtol_arm::withGraspedObject(config_.params, grasp.object_mass_kg));
    law_holds_object_ = true;
    ctx.event("model_switch", "the law takes the grasped object into its model", grasp.object_mass_kg);
  }
  const Throw& th = config_.throwing;
  if (th.enabled && law_holds_object_ && t + delay >= th.loaded->release_time_s - 0.5e-9) {
    // The commands acting from the release on are computed for the empty-handed arm.
    law_ = lawOf(config_, config_.params);
    law_holds_object_ = false;
    ctx.event("model_switch", "the law lets the thrown object go from its model", th.loaded->object_mass_kg);
  }
  const double back = (t - attitude_->header.sim_time_ns * 1e-9) + delay;  // sample -> A_k
  DflState sample = law_.advanceIntegrators(ext_, ubar_prev_, -back);
  measuredState(sample);
  if (law_.structure().compensator) {  // the compensator state at the sample time, to second order
    const CompensatorParams& cp = law_.compensator();
    const double acc = (ubar_prev_[1] - cp.kr * (ext_.theta_r - sample.q[2])) / cp.Jr;
    sample.theta_r = ext_.theta_r - ext_.theta_r_dot * back + 0.5 * acc * back * back;
    sample.theta_r_dot = ext_.theta_r_dot - acc * back;
  }
  // The state at A_k, with the controller's own states exactly as it holds them.
  DflState at_start = law_.predict(sample, ubar_prev_, back);
  at_start.u = ext_.u;
  at_start.theta_r = ext_.theta_r;
  at_start.theta_r_dot = ext_.theta_r_dot;
  DflState mid = law_.predict(at_start, ubar_prev_, 0.5 * T);

  // Singularity guard: Gbar is singular at u_t = 0 ((17), (43), (68), (88)).
  const double guard = config_.controller.thrust_guard_n;
  if (mid.u[0][0] < guard) {
    if (!guard_active_) ctx.event("thrust_guard", "u_t below the guard in the decoupling inverse", mid.u[0][0]);
    mid.u[0][0] = guard;
    guard_active_ = true;
  } else {
    guard_active_ = false;
  }
  const double t_mid = t + delay + 0.5 * T;
  const FlatOutputReference ref = referenceAt(t_mid);
  const DflLaw::Result r = law_.compute(mid, ref, integral_e_);
  for (int i = 0; i < 3; ++i) integral_e_[i] += (ref.d[0][i] - r.lin.y[i][0]) * T;

  // The plant holds the command over [A_k, A_k + T]: send the inputs at its middle. The
  // same expansion gives the controller's own states at A_k+1.
  const double times[2] = {0.5 * T, T};
  DflState at_mid_and_next[2];
  law_.predict(at_start, r.ubar, times, 2, at_mid_and_next);
  const Eigen::Vector3d u = law_.inputs(at_mid_and_next[0], r.ubar);
  actuator_cmd_t& cmd = cmd_;  // reused: its array keeps its capacity (no allocation per tick)
  cmd.nu = 3;
  cmd.u.assign(u.data(), u.data() + 3);
  ctx.out.publish(channels::kActuatorCmd, cmd, tick.header.tick, tick.header.sim_time_ns);

  if (trajectory_) {
    reference_t rm = referenceMessage(trajectory_->at(t), law_.structure().com_output);
    ctx.out.publish(vehicle_channels::kReference, rm, tick.header.tick, tick.header.sim_time_ns);
  } else {
    age_.stage_tick = heard_.stampTick();
    age_.age_s = t - heard_.stampNs() * 1e-9;
    age_.carried_s = t_mid - heard_.stampNs() * 1e-9;
    ctx.out.publish(channels::kReferenceAge, age_, tick.header.tick, tick.header.sim_time_ns);
  }

  // Advance the controller's own states to A_k+1 under the new input.
  const DflState& next = at_mid_and_next[1];
  ext_.u = next.u;
  ext_.theta_r = next.theta_r;
  ext_.theta_r_dot = next.theta_r_dot;
  ubar_prev_ = r.ubar;
}

}  // namespace aerocosim::pvtol_arm
