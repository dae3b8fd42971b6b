#include "vehicles/planar_quadrotor/sensors.h"

#include <algorithm>

#include "aerocosim/sensor_attitude_t.hpp"
#include "aerocosim/sensor_position_t.hpp"

#include "cosim/bus.h"
#include "cosim/run_identity.h"
#include "vehicles/planar_quadrotor/channels.h"

namespace aerocosim::planar_quadrotor {

Sensors::Sensors(const Scenario& s)
    : config_(configOf(s)),
      noise_(streamSeed(s.seed, "sensor.noise"), config_.noise.enabled),
      position_clock_(config_.sensor_rates.position_hz),
      attitude_clock_(config_.sensor_rates.attitude_hz) {}

double Sensors::fastestRateHz() const {
  return std::max(config_.sensor_rates.position_hz, config_.sensor_rates.attitude_hz);
}

void Sensors::sample(const plant_state_t& truth, int64_t k, int64_t t_ns, Publisher& out) {
  const double t = t_ns * 1e-9;
  const Noise& nz = config_.noise;
  // truth.q = [x z theta], truth.v = their rates
  if (position_clock_.due(t)) {
    sensor_position_t m;
    for (int i = 0; i < 2; ++i) m.p[i] = truth.q[i] + noise_(nz.position_m);
    for (int i = 0; i < 2; ++i) m.v[i] = truth.v[i] + noise_(nz.velocity_mps);
    out.publish(vehicle_channels::kPosition, m, k, t_ns);
    position_clock_.taken(t);
  }
  if (attitude_clock_.due(t)) {
    sensor_attitude_t m;
    m.theta1 = truth.q[2] + noise_(nz.attitude_rad);
    m.theta1_dot = truth.v[2] + noise_(nz.rate_radps);
    out.publish(vehicle_channels::kAttitude, m, k, t_ns);
    attitude_clock_.taken(t);
  }
}

}  // namespace aerocosim::planar_quadrotor
