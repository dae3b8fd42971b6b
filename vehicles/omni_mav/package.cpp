#include "vehicles/omni_mav/package.h"

#include "aerocosim/omni_attitude_t.hpp"
#include "aerocosim/omni_joints_t.hpp"
#include "aerocosim/omni_mav_state_t.hpp"
#include "aerocosim/omni_position_t.hpp"
#include "aerocosim/omni_twist_command_t.hpp"
#include "aerocosim/pose_setpoint_t.hpp"

#include "cosim/bus.h"
#include "cosim/named_state.h"
#include "vehicles/omni_mav/channels.h"
#include "vehicles/omni_mav/outer_stage.h"

namespace aerocosim::omni_mav {

std::string Package::description() const {
  return "omnidirectional MAV, three passive pendulum propeller links and one tilted by servos (PJD1, PJD2)";
}

void Package::declareChannels() const {
  registerChannel<omni_position_t>(vehicle_channels::kPosition);
  registerChannel<omni_attitude_t>(vehicle_channels::kAttitude);
  registerChannel<omni_joints_t>(vehicle_channels::kJoints);
  registerChannel<pose_setpoint_t>(vehicle_channels::kSetpoint);
  registerChannel<omni_mav_state_t>(vehicle_channels::kNamedState);
  registerChannel<omni_twist_command_t>(vehicle_channels::kTwistCommand);
}

std::unique_ptr<ControllerCore> Package::makeControllerStage(const Scenario& s) const {
  return std::make_unique<OuterStage>(s);
}

std::unique_ptr<NamedState> Package::makeNamedState(const Scenario& s, Inbox& inbox) const {
  return namedStateHearing<pose_setpoint_t>(s, inbox, vehicle_channels::kNamedState, "omni_mav_state_t",
                                            vehicle_channels::kSetpoint);
}

}  // namespace aerocosim::omni_mav
