#pragma once
/// @file
/// The PVTOL's sensors: sample the truth at their own rates (undersampling), add seeded
/// Gaussian noise with Table IV's 3-sigma values (stream "sensor.noise"), stamp each sample
/// with its sim time.
///  - camera + IMU: position and velocity of P_C1 (SENSOR_POSITION, default 30 Hz)
///  - IMU: theta1, theta1_dot (SENSOR_ATTITUDE, 500 Hz)
///  - encoders: link (and motor, elastic joint) angle and rate relative to the PVTOL (SENSOR_JOINT, 500 Hz)

#include <Eigen/Core>

#include "cosim/gaussian_noise.h"
#include "cosim/sample_clock.h"
#include "cosim/vehicle.h"
#include "models/pvtol_arm/params.h"
#include "vehicles/pvtol_arm/config.h"

namespace aerocosim::pvtol_arm {

class Sensors : public MeasurementMap {
 public:
  explicit Sensors(const Scenario& s);
  double fastestRateHz() const override;
  void sample(const plant_state_t& truth, int64_t tick, int64_t sim_time_ns, Publisher& out) override;

 private:
  const Config& config_;
  Params truth_;
  GaussianNoise noise_;
  SampleClock position_clock_, attitude_clock_, joint_clock_;
  Eigen::VectorXd q_, qd_;  ///< the truth's q and qd (capacity kept)
};

}  // namespace aerocosim::pvtol_arm
