#pragma once
/// @file
/// The planar quadrotor's sensors: each samples the truth at its own rate and adds seeded
/// Gaussian noise of its 3-sigma value (stream "sensor.noise"), stamped with its sim time.
///  - camera + IMU: position and velocity of the body CoM (PQ_POSITION, default 30 Hz)
///  - IMU: attitude theta and its rate (PQ_ATTITUDE, default 500 Hz)

#include "cosim/gaussian_noise.h"
#include "cosim/sample_clock.h"
#include "cosim/vehicle.h"
#include "vehicles/planar_quadrotor/config.h"

namespace aerocosim::planar_quadrotor {

class Sensors : public MeasurementMap {
 public:
  explicit Sensors(const Scenario& s);
  double fastestRateHz() const override;
  void sample(const plant_state_t& truth, int64_t tick, int64_t sim_time_ns, Publisher& out) override;

 private:
  const Config& config_;
  GaussianNoise noise_;
  SampleClock position_clock_, attitude_clock_;
};

}  // namespace aerocosim::planar_quadrotor
