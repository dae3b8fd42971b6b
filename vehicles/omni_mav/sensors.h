#pragma once
/// @file
/// The omni MAV's sensors, like the PVTOL's: camera + IMU position and velocity of the base
/// (OMNI_POSITION, 30 Hz), IMU attitude and gyro (OMNI_ATTITUDE, 500 Hz), joint encoders
/// (OMNI_JOINTS, 500 Hz), each with seeded Gaussian noise of the same 3-sigma values
/// (stream "sensor.noise"). The attitude noise is a small rotation (a random rotation vector)
/// applied to the true attitude, so the measured quaternion stays a unit quaternion.

#include "cosim/gaussian_noise.h"
#include "cosim/sample_clock.h"
#include "cosim/vehicle.h"
#include "vehicles/omni_mav/config.h"

namespace aerocosim::omni_mav {

class Sensors : public MeasurementMap {
 public:
  explicit Sensors(const Scenario& s);
  double fastestRateHz() const override;
  void sample(const plant_state_t& truth, int64_t tick, int64_t sim_time_ns, Publisher& out) override;

 private:
  const Config& config_;
  GaussianNoise noise_;
  SampleClock position_clock_, attitude_clock_, joints_clock_;
};

}  // namespace aerocosim::omni_mav
