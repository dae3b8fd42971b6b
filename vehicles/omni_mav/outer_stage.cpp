#include "vehicles/omni_mav/outer_stage.h"

#include <Eigen/Geometry>

#include "cosim/bus.h"
#include "vehicles/omni_mav/channels.h"
#include "vehicles/omni_mav/controller.h"

namespace aerocosim::omni_mav {

OuterStage::OuterStage(const Scenario& s) : config_(configOf(s)), law_(config_.params, gainsOf(config_.controller)) {}

void OuterStage::subscribe(Inbox& inbox) {
  inbox.on<omni_position_t>(vehicle_channels::kPosition, [this](const omni_position_t& m) { position_ = m; });
  inbox.on<omni_attitude_t>(vehicle_channels::kAttitude, [this](const omni_attitude_t& m) { attitude_ = m; });
}

void OuterStage::act(const tick_t& tick, ControllerContext& ctx) {
  if (!position_ || !attitude_) return;  // nothing measured yet: the law holds its input
  const double t = tick.header.sim_time_ns * 1e-9;
  const int phase = config_.phaseAt(t);
  const Phase& ph = config_.phases[phase];
  Setpoint sp;
  sp.p = ph.p;
  sp.R = rotationXyzDeg(ph.rpy_deg);
  if (phase != phase_) {
    if (phase_ >= 0) ctx.event("phase", "set-point phase " + std::to_string(phase) + " begins", phase);
    phase_ = phase;
  }
  // The measured pose and twist at the attitude sample's time.
  const double t_sample = attitude_->header.sim_time_ns * 1e-9;
  const double age = t_sample - position_->header.sim_time_ns * 1e-9;
  const Eigen::Vector3d v(position_->v[0], position_->v[1], position_->v[2]);
  const Eigen::Vector3d p = Eigen::Vector3d(position_->p[0], position_->p[1], position_->p[2]) + v * age;
  const Eigen::Matrix3d R =
      Eigen::Quaterniond(attitude_->quat[0], attitude_->quat[1], attitude_->quat[2], attitude_->quat[3])
          .normalized()
          .toRotationMatrix();
  const Eigen::Vector3d w =
      R * Eigen::Vector3d(attitude_->omega_body[0], attitude_->omega_body[1], attitude_->omega_body[2]);
  const Eigen::Vector3d o = law_.origin(sp);
  Vector6d V;
  V << w, v - w.cross(p - o);
  const KinematicReference at_sample = DflController::kinematicReference(R, p - o, V, Vector6d::Zero(), sp.R,
                                                                         Eigen::Vector3d(sp.p - o), law_.gains().Kp);
  const KinematicReference now = carried(at_sample, t - t_sample);  // valid at this tick, as stamped
  omni_twist_command_t& m = command_;
  m.phase = phase;
  const Eigen::Quaterniond qe(sp.R);
  const double quat[4] = {qe.w(), qe.x(), qe.y(), qe.z()};
  for (int i = 0; i < 4; ++i) m.quat_e[i] = quat[i];
  for (int i = 0; i < 3; ++i) {
    m.p_e[i] = sp.p[i];
    m.origin[i] = o[i];
  }
  for (int i = 0; i < 6; ++i) {
    m.zeta1e[i] = now.zeta1e[i];
    m.zeta1e_d1[i] = now.zeta1e_dot[i];
    m.zeta1e_d2[i] = now.zeta1e_ddot[i];
  }
  ctx.out.publish(vehicle_channels::kTwistCommand, m, tick.header.tick, tick.header.sim_time_ns);
}

}  // namespace aerocosim::omni_mav
