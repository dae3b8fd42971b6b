#include "vehicles/pvtol_arm/reference_stage.h"

#include "cosim/bus.h"
#include "vehicles/pvtol_arm/channels.h"
#include "vehicles/pvtol_arm/config.h"

namespace aerocosim::pvtol_arm {

ReferenceStage::ReferenceStage(const Scenario& s)
    : trajectory_(configOf(s)), center_of_mass_(configOf(s).referenceIsCenterOfMass()) {}

void ReferenceStage::act(const tick_t& tick, ControllerContext& ctx) {
  reference_t m = referenceMessage(trajectory_.at(tick.header.sim_time_ns * 1e-9), center_of_mass_);
  ctx.out.publish(vehicle_channels::kReference, m, tick.header.tick, tick.header.sim_time_ns);
}

}  // namespace aerocosim::pvtol_arm
