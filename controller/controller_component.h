#pragma once
/// @file
/// The controller host: a lockstep participant that runs the vehicle's controller core
/// (cosim/vehicle.h) every plant_hz / controller_hz ticks, on the sensors' ticks (it uses
/// the samples the barrier covers, i.e. those of the previous sensor ticks). In real time it
/// acts when the TICK of one of its ticks arrives, on the newest samples it has.

#include <memory>

#include "cosim/lockstep.h"
#include "cosim/protocol_floor.h"
#include "cosim/scenario.h"

namespace aerocosim {

class ControllerComponent : public LockstepParticipant {
 public:
  ControllerComponent(BusRef bus, const Scenario& scenario, RunMode mode = {});
  static Schedule scheduleFor(const Scenario& s);

 private:
  void onTick(const tick_t& tick) override;

  std::unique_ptr<ControllerCore> core_;
  std::unique_ptr<RecordedOutputs> floor_;  ///< the protocol floor (cosim/protocol_floor.h)
};

}  // namespace aerocosim
