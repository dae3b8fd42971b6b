#include "sensors/sensor_component.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>

#include "aerocosim/sensor_attitude_t.hpp"
#include "aerocosim/sensor_joint_t.hpp"
#include "aerocosim/sensor_position_t.hpp"
#include "cosim/channels.h"
#include "cosim/run_identity.h"
#include "models/pvtol_arm/pvtol_arm_model.h"
#include "cosim/true_parameters.h"

namespace aerocosim {

Schedule SensorComponent::scheduleFor(const Scenario& s) {
  const double fastest = std::max({s.rates.position_hz, s.rates.attitude_hz, s.rates.joint_hz});
  return Schedule{std::max<int64_t>(1, static_cast<int64_t>(std::floor(s.rates.plant_hz / fastest + 1e-9))), 0};
}

SensorComponent::SensorComponent(lcm::LCM& lcm, const Scenario& scenario)
    : LockstepParticipant(lcm, "sensor", scheduleFor(scenario), scenario),
      scenario_(scenario),
      truth_(trueParameters(scenario)),
      rng_(streamSeed(scenario.seed, "sensor.noise")),
      position_clock_(scenario.rates.position_hz),
      attitude_clock_(scenario.rates.attitude_hz),
      joint_clock_(scenario.rates.joint_hz) {
  inbox().on<plant_state_t>(channels::kPlantState, [this](const plant_state_t& m) {
    latest_ = m;
    has_state_ = true;
  });
}

double SensorComponent::noise(double three_sigma) {
  const double draw = gauss_(rng_);  // drawn even when disabled: the stream stays aligned
  return scenario_.noise.enabled ? draw * three_sigma / 3.0 : 0.0;
}

void SensorComponent::onTick(const tick_t& tick) {
  if (!has_state_ || latest_.header.tick != tick.header.tick)
    throw LockstepError("sensor: no plant state for tick " + std::to_string(tick.header.tick));
  const double t = tick.header.sim_time_ns * 1e-9;
  const int64_t k = tick.header.tick, t_ns = tick.header.sim_time_ns;
  const int n = latest_.nq;
  const Eigen::Map<const Eigen::VectorXd> q(latest_.q.data(), n), qd(latest_.qd.data(), n);
  const Noise& nz = scenario_.noise;

  if (position_clock_.due(t)) {
    const pvtol::Points pt = pvtol::points(truth_, q, qd);
    sensor_position_t m;
    for (int i = 0; i < 2; ++i) m.p[i] = pt.p_c1[i] + noise(nz.position_m);
    for (int i = 0; i < 2; ++i) m.v[i] = pt.v_c1[i] + noise(nz.velocity_mps);
    publisher().publish(channels::kSensorPosition, m, k, t_ns);
    position_clock_.taken(t);
  }
  if (attitude_clock_.due(t)) {
    sensor_attitude_t m;
    m.theta1 = q[2] + noise(nz.theta1_rad);
    m.theta1_dot = qd[2] + noise(nz.theta1_dot_radps);
    publisher().publish(channels::kSensorAttitude, m, k, t_ns);
    attitude_clock_.taken(t);
  }
  if (joint_clock_.due(t)) {
    sensor_joint_t m;
    m.theta2 = q[3] - q[2] + noise(nz.joint_rad);
    m.theta2_dot = qd[3] - qd[2] + noise(nz.joint_dot_radps);
    m.has_motor = n == 5;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    m.theta_m = m.has_motor ? q[4] - q[2] + noise(nz.joint_rad) : nan;
    m.theta_m_dot = m.has_motor ? qd[4] - qd[2] + noise(nz.joint_dot_radps) : nan;
    publisher().publish(channels::kSensorJoint, m, k, t_ns);
    joint_clock_.taken(t);
  }
}

}  // namespace aerocosim
