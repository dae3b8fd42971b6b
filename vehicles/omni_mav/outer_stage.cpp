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
  Setpoint sp;
  const int phase = setpointAt(config_, t, phase_, ctx, sp);
  // The measured pose and twist at the attitude sample's time, as the law measures them.
  const double t_sample = attitude_->header.sim_time_ns * 1e-9;
  double x[13];
  measuredBase(*position_, *attitude_, x);
  State base;
  base.p = Eigen::Vector3d(x[0], x[1], x[2]);
  base.R = Eigen::Quaterniond(x[3], x[4], x[5], x[6]).toRotationMatrix();
  base.v = Eigen::Vector3d(x[7], x[8], x[9]);
  base.w = Eigen::Vector3d(x[10], x[11], x[12]);
  const Eigen::Vector3d o = law_.origin(sp);
  const KinematicReference at_sample =
      DflController::kinematicReference(base.R, Eigen::Vector3d(base.p - o), DflController::spatialTwist(base, o),
                                        Vector6d::Zero(), sp.R, Eigen::Vector3d(sp.p - o), law_.gains().Kp);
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
