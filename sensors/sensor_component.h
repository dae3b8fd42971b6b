#pragma once
/// @file
/// The sensor host: a lockstep participant that hands the truth of each sensor tick to the
/// vehicle's measurement map (cosim/vehicle.h), which samples, adds its noise and publishes.
/// In real time it samples as each PLANT_STATE of a sensor tick arrives.

#include <memory>

#include "aerocosim/plant_state_t.hpp"

#include "cosim/lockstep.h"
#include "cosim/protocol_floor.h"
#include "cosim/scenario.h"

namespace aerocosim {

class SensorComponent : public LockstepParticipant {
 public:
  SensorComponent(BusRef bus, const Scenario& scenario, RunMode mode = {});
  /// Ticks between sensor actions: the plant rate over the fastest sensor rate.
  static Schedule scheduleFor(const Scenario& s, const MeasurementMap& sensors);

 private:
  SensorComponent(BusRef bus, const Scenario& scenario, RunMode mode, std::unique_ptr<MeasurementMap> sensors);
  void onTick(const tick_t& tick) override;
  void sample(int64_t tick, int64_t sim_time_ns);

  std::unique_ptr<MeasurementMap> sensors_;
  plant_state_t latest_;
  std::unique_ptr<RecordedOutputs> floor_;  ///< the protocol floor (cosim/protocol_floor.h)
  bool has_state_ = false;
};

}  // namespace aerocosim
