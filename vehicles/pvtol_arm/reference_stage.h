#pragma once
/// @file
/// The PVTOL's reference process (controller.processes: split; aerocosim-reference): at each of
/// its ticks (rates.reference_hz) it publishes on REFERENCE the flat outputs y of the scenario's
/// trajectory or throw plan and their first four derivatives, valid at the tick it stamps the
/// message with. The law (Controller, split) hears it at its own rate and carries it forward.

#include "cosim/vehicle.h"
#include "vehicles/pvtol_arm/reference.h"

namespace aerocosim::pvtol_arm {

class ReferenceStage : public ControllerCore {
 public:
  explicit ReferenceStage(const Scenario& s);
  void subscribe(Inbox& inbox) override { (void)inbox; }  // it hears nothing: the reference is open loop
  void act(const tick_t& tick, ControllerContext& ctx) override;

 private:
  Reference trajectory_;
  bool center_of_mass_;
};

}  // namespace aerocosim::pvtol_arm
