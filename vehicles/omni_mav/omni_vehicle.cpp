#include "vehicles/omni_mav/omni_vehicle.h"

#include "aerocosim/omni_attitude_t.hpp"
#include "aerocosim/omni_joints_t.hpp"
#include "aerocosim/omni_position_t.hpp"
#include "aerocosim/pose_setpoint_t.hpp"
#include "cosim/bus.h"
#include "vehicles/omni_mav/omni_channels.h"

namespace aerocosim {

std::string OmniVehicle::description() const {
  return "omnidirectional MAV, three passive pendulum propeller links and one tilted by servos (PJD1, PJD2)";
}

void OmniVehicle::declareChannels() const {
  registerChannel<omni_position_t>(omni_channels::kPosition);
  registerChannel<omni_attitude_t>(omni_channels::kAttitude);
  registerChannel<omni_joints_t>(omni_channels::kJoints);
  registerChannel<pose_setpoint_t>(omni_channels::kSetpoint);
}

}  // namespace aerocosim
