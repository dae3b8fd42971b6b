#include "vehicles/pvtol_arm/sensors.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "aerocosim/sensor_attitude_t.hpp"
#include "aerocosim/sensor_joint_t.hpp"
#include "aerocosim/sensor_position_t.hpp"

#include "cosim/bus.h"
#include "cosim/channels.h"
#include "cosim/run_identity.h"
#include "models/pvtol_arm/model.h"
#include "vehicles/pvtol_arm/channels.h"
#include "vehicles/pvtol_arm/true_parameters.h"

namespace aerocosim::pvtol_arm {

Sensors::Sensors(const Scenario& s)
    : config_(configOf(s)),
      truth_(trueParameters(s)),
      noise_(streamSeed(s.seed, "sensor.noise"), config_.noise.enabled),
      position_clock_(config_.sensor_rates.position_hz),
      attitude_clock_(config_.sensor_rates.attitude_hz),
      joint_clock_(config_.sensor_rates.joint_hz) {}

double Sensors::fastestRateHz() const {
  const SensorRates& r = config_.sensor_rates;
  return std::max({r.position_hz, r.attitude_hz, r.joint_hz});
}

void Sensors::sample(const plant_state_t& truth, int64_t k, int64_t t_ns, Publisher& out) {
  const double t = t_ns * 1e-9;
  const int n = truth.nq;
  // Copied into vectors kept across samples: pvtol_arm::points takes VectorXd, and a Map passed
  // to it would build two temporaries, an allocation each.
  q_ = Eigen::Map<const Eigen::VectorXd>(truth.q.data(), n);
  qd_ = Eigen::Map<const Eigen::VectorXd>(truth.v.data(), n);
  const Eigen::VectorXd& q = q_;
  const Eigen::VectorXd& qd = qd_;
  const Noise& nz = config_.noise;

  if (position_clock_.due(t)) {
    const pvtol_arm::Points pt = pvtol_arm::points(truth_, q, qd);
    sensor_position_t m;
    for (int i = 0; i < 2; ++i) m.p[i] = pt.p_c1[i] + noise_(nz.position_m);
    for (int i = 0; i < 2; ++i) m.v[i] = pt.v_c1[i] + noise_(nz.velocity_mps);
    out.publish(vehicle_channels::kSensorPosition, m, k, t_ns);
    position_clock_.taken(t);
  }
  if (attitude_clock_.due(t)) {
    sensor_attitude_t m;
    m.theta1 = q[2] + noise_(nz.theta1_rad);
    m.theta1_dot = qd[2] + noise_(nz.theta1_dot_radps);
    out.publish(vehicle_channels::kSensorAttitude, m, k, t_ns);
    attitude_clock_.taken(t);
  }
  if (joint_clock_.due(t)) {
    sensor_joint_t m;
    m.theta2 = q[3] - q[2] + noise_(nz.joint_rad);
    m.theta2_dot = qd[3] - qd[2] + noise_(nz.joint_dot_radps);
    m.has_motor = n == 5;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    m.theta_m = m.has_motor ? q[4] - q[2] + noise_(nz.joint_rad) : nan;
    m.theta_m_dot = m.has_motor ? qd[4] - qd[2] + noise_(nz.joint_dot_radps) : nan;
    out.publish(vehicle_channels::kSensorJoint, m, k, t_ns);
    joint_clock_.taken(t);
  }
}

}  // namespace aerocosim::pvtol_arm
