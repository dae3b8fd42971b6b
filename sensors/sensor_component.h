#pragma once
/// @file
/// The sensors: sample the truth at their own rates (undersampling), add seeded Gaussian
/// noise with Table IV's 3-sigma values, stamp each sample with its sim time.
///  - camera + IMU: position and velocity of P_C1 (default 30 Hz)
///  - IMU: theta1, theta1_dot (default 500 Hz)
///  - encoders: link (and motor, elastic joint) angle and rate relative to the PVTOL (500 Hz)

#include <random>

#include "aerocosim/plant_state_t.hpp"
#include "cosim/lockstep.h"
#include "cosim/scenario.h"

namespace aerocosim {

/// Sample times n / rate, taken on the first sensor tick at or after them.
class SampleClock {
 public:
  explicit SampleClock(double rate_hz) : period_s_(1.0 / rate_hz) {}
  bool due(double t) const { return t + 1e-12 >= next_ * period_s_; }
  void taken(double t) {
    while (due(t)) ++next_;
  }

 private:
  double period_s_;
  int64_t next_ = 0;
};

class SensorComponent : public LockstepParticipant {
 public:
  SensorComponent(lcm::LCM& lcm, const Scenario& scenario);
  /// Ticks between sensor actions: the plant rate over the fastest sensor rate.
  static Schedule scheduleFor(const Scenario& s);

 private:
  void onTick(const tick_t& tick) override;
  double noise(double three_sigma);

  const Scenario& scenario_;
  PvtolArmParams truth_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> gauss_{0.0, 1.0};
  SampleClock position_clock_, attitude_clock_, joint_clock_;
  plant_state_t latest_;
  bool has_state_ = false;
};

}  // namespace aerocosim
