#pragma once
/// @file
/// The controller host: a lockstep participant that runs the vehicle's controller core
/// (cosim/vehicle.h) every plant_hz / controller_hz ticks, on the sensors' ticks (it uses
/// the samples the barrier covers, i.e. those of the previous sensor ticks). In real time it
/// acts when the TICK of one of its ticks arrives, on the newest samples it has.
///
/// A split controller (controller.processes: split, docs/controller_processes.md) has two such
/// hosts: the law ("controller") and the vehicle's first stage ("reference", "outer") at its own
/// rate, each in a process of its own (aerocosim-controller, aerocosim-<stage>).

#include <memory>

#include "cosim/lockstep.h"
#include "cosim/protocol_floor.h"
#include "cosim/scenario.h"

namespace aerocosim {

enum class ControllerPart {
  Law,    ///< the controller (the whole of a single one)
  Stage,  ///< a split controller's first stage
};

class ControllerComponent : public LockstepParticipant {
 public:
  ControllerComponent(BusRef bus, const Scenario& scenario, RunMode mode = {},
                      ControllerPart part = ControllerPart::Law);
  static Schedule scheduleFor(const Scenario& s, ControllerPart part = ControllerPart::Law);

 private:
  void onTick(const tick_t& tick) override;
  bool actsOffSchedule(int64_t) const override { return stage_ && !has_published_; }

  bool stage_;                  ///< a split controller's first stage
  bool has_published_ = false;  ///< its core has published something
  std::unique_ptr<ControllerCore> core_;
  std::unique_ptr<RecordedOutputs> floor_;  ///< the protocol floor (cosim/protocol_floor.h)
};

}  // namespace aerocosim
