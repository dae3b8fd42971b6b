#include "vehicles/omni_mav/sensors.h"

#include <algorithm>

#include <Eigen/Geometry>

#include "aerocosim/omni_attitude_t.hpp"
#include "aerocosim/omni_joints_t.hpp"
#include "aerocosim/omni_position_t.hpp"

#include "cosim/bus.h"
#include "cosim/run_identity.h"
#include "vehicles/omni_mav/channels.h"

namespace aerocosim::omni_mav {

Sensors::Sensors(const Scenario& s)
    : config_(configOf(s)),
      noise_(streamSeed(s.seed, "sensor.noise"), config_.noise.enabled),
      position_clock_(config_.sensor_rates.position_hz),
      attitude_clock_(config_.sensor_rates.attitude_hz),
      joints_clock_(config_.sensor_rates.joints_hz) {}

double Sensors::fastestRateHz() const {
  const SensorRates& r = config_.sensor_rates;
  return std::max({r.position_hz, r.attitude_hz, r.joints_hz});
}

void Sensors::sample(const plant_state_t& truth, int64_t k, int64_t t_ns, Publisher& out) {
  const double t = t_ns * 1e-9;
  const SensorNoise& nz = config_.noise;
  // truth.q = [p, quat, q_t, q5], truth.v = [v, omega (world), q_t_dot]
  if (position_clock_.due(t)) {
    omni_position_t m;
    for (int i = 0; i < 3; ++i) m.p[i] = truth.q[i] + noise_(nz.position_m);
    for (int i = 0; i < 3; ++i) m.v[i] = truth.v[i] + noise_(nz.velocity_mps);
    out.publish(vehicle_channels::kPosition, m, k, t_ns);
    position_clock_.taken(t);
  }
  if (attitude_clock_.due(t)) {
    const Eigen::Quaterniond q(truth.q[3], truth.q[4], truth.q[5], truth.q[6]);
    Eigen::Vector3d rv;
    for (int i = 0; i < 3; ++i) rv[i] = noise_(nz.attitude_rad);
    Eigen::Quaterniond measured = q;
    if (rv.norm() > 0) measured = q * Eigen::Quaterniond(Eigen::AngleAxisd(rv.norm(), rv.normalized()));
    if (measured.w() < 0) measured.coeffs() = -measured.coeffs();
    const Eigen::Vector3d w_body =
        q.toRotationMatrix().transpose() * Eigen::Vector3d(truth.v[3], truth.v[4], truth.v[5]);
    omni_attitude_t m;
    m.quat[0] = measured.w();
    m.quat[1] = measured.x();
    m.quat[2] = measured.y();
    m.quat[3] = measured.z();
    for (int i = 0; i < 3; ++i) m.omega_body[i] = w_body[i] + noise_(nz.angular_rate_radps);
    out.publish(vehicle_channels::kAttitude, m, k, t_ns);
    attitude_clock_.taken(t);
  }
  if (joints_clock_.due(t)) {
    omni_joints_t m;
    for (int i = 0; i < 6; ++i) m.q_t[i] = truth.q[7 + i] + noise_(nz.joint_rad);
    for (int i = 0; i < 6; ++i) m.q_t_dot[i] = truth.v[6 + i] + noise_(nz.joint_rate_radps);
    for (int i = 0; i < 2; ++i) m.q5[i] = truth.q[13 + i] + noise_(nz.joint_rad);
    out.publish(vehicle_channels::kJoints, m, k, t_ns);
    joints_clock_.taken(t);
  }
}

}  // namespace aerocosim::omni_mav
