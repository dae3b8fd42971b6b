#include "vehicles/planar_quadrotor/controller.h"

#include <cmath>

#include "controller/planar_quadrotor/flatness_map.h"
#include "cosim/bus.h"
#include "cosim/channels.h"
#include "vehicles/planar_quadrotor/channels.h"

namespace aerocosim::planar_quadrotor {

Reference referenceOf(const Config& c) {
  std::vector<Move> moves;
  for (const MoveConfig& m : c.trajectory.moves) moves.push_back({m.output == "z" ? 1 : 0, m.t0_s, m.t1_s, m.delta});
  return Reference(c.trajectory.start, moves);
}

namespace {

ChannelGains gainsOf(const OutputLoop& l) { return ChannelGains{l.pole_radps, l.integral}; }

}  // namespace

Controller::Controller(const Scenario& s)
    : config_(configOf(s)),
      delay_s_(s.controller_delay_ticks * s.stepSeconds()),
      period_s_(s.controllerPeriodTicks() * s.stepSeconds()),
      reference_(referenceOf(config_)),
      law_(config_.params, gainsOf(config_.controller.x), gainsOf(config_.controller.z)) {
  // The extension and the last new input start where the flatness map of the reference puts
  // them at A_0 (the nominal hover input, for a reference that starts at rest).
  const FlatState start = flatnessMap(law_.model(), reference_.jets(delay_s_));
  ext_ = start.x;
  ubar_prev_ = start.ubar;
}

void Controller::subscribe(Inbox& inbox) {
  inbox.on<sensor_position_t>(vehicle_channels::kPosition, [this](const sensor_position_t& m) { position_ = m; });
  inbox.on<sensor_attitude_t>(vehicle_channels::kAttitude, [this](const sensor_attitude_t& m) { attitude_ = m; });
}

void Controller::measuredState(ExtendedState& x) const {
  const double th = attitude_->theta1;
  x.q[2] = th;
  x.v[2] = attitude_->theta1_dot;
  // Position and velocity carried from their sample to the attitude's, to second order with
  // the nominal model's acceleration under the law's thrust.
  const double dt = (attitude_->header.sim_time_ns - position_->header.sim_time_ns) * 1e-9;
  const Params& p = law_.model();
  const Eigen::Vector2d a(-x.ut * std::sin(th) / p.m, p.g - x.ut * std::cos(th) / p.m);
  for (int i = 0; i < 2; ++i) {
    x.q[i] = position_->p[i] + position_->v[i] * dt + 0.5 * a[i] * dt * dt;
    x.v[i] = position_->v[i] + a[i] * dt;
  }
}

void Controller::act(const tick_t& tick, ControllerContext& ctx) {
  if (!position_ || !attitude_) return;  // nothing measured yet: the plant holds its input
  const double t = tick.header.sim_time_ns * 1e-9;
  const double T = period_s_;

  // The extension at the sample's time, the measured state there, then predicted to A_k.
  const double back = (t - attitude_->header.sim_time_ns * 1e-9) + delay_s_;  // sample -> A_k
  ExtendedState sample = DflLaw::advanceExtension(ext_, ubar_prev_, -back);
  measuredState(sample);
  ExtendedState at_start = law_.predict(sample, ubar_prev_, back);
  at_start.ut = ext_.ut;  // the controller's own states exactly as it holds them
  at_start.ut_dot = ext_.ut_dot;
  ExtendedState mid = law_.predict(at_start, ubar_prev_, 0.5 * T);

  // G is singular at u_t = 0 (det G = -u_t / (m^2 J)).
  const double guard = config_.controller.thrust_guard_n;
  if (mid.ut < guard) {
    if (!guard_active_) ctx.event("thrust_guard", "u_t below the guard in the decoupling inverse", mid.ut);
    mid.ut = guard;
    guard_active_ = true;
  } else {
    guard_active_ = false;
  }
  const double t_mid = t + delay_s_ + 0.5 * T;
  const FlatReference ref = reference_.at(t_mid);
  const DflLaw::Result r = law_.compute(mid, ref, integral_e_);
  integral_e_ += (ref.d[0] - r.lin.y[0]) * T;

  // The plant holds the command over [A_k, A_k + T]: send the thrust at its middle. The same
  // expansion gives the extension at A_k+1.
  const double times[2] = {0.5 * T, T};
  ExtendedState at_mid_and_next[2];
  law_.predict(at_start, r.ubar, times, 2, at_mid_and_next);
  const Eigen::Vector2d u = DflLaw::inputs(at_mid_and_next[0], r.ubar);
  cmd_.nu = 2;
  cmd_.u.assign(u.data(), u.data() + 2);
  ctx.out.publish(channels::kActuatorCmd, cmd_, tick.header.tick, tick.header.sim_time_ns);

  // The reference at this tick, with the attitude the flatness map asks for along it.
  const auto y = reference_.jets(t);
  const ReferenceJet theta = attitudeOf(law_.model(), y);
  reference_t rm;
  rm.center_of_mass = 1;  // the body CoM
  double* rows[5] = {rm.y, rm.y_d1, rm.y_d2, rm.y_d3, rm.y_d4};
  for (int j = 0; j < 5; ++j) {
    rows[j][0] = y[0].derivative(j);
    rows[j][1] = y[1].derivative(j);
    rows[j][2] = theta.derivative(j);
  }
  ctx.out.publish(vehicle_channels::kReference, rm, tick.header.tick, tick.header.sim_time_ns);

  ext_.ut = at_mid_and_next[1].ut;
  ext_.ut_dot = at_mid_and_next[1].ut_dot;
  ubar_prev_ = r.ubar;
}

}  // namespace aerocosim::planar_quadrotor
