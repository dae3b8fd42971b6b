#include "vehicles/pvtol_arm/package.h"

#include "aerocosim/pvtol_arm_state_t.hpp"
#include "aerocosim/reference_t.hpp"
#include "aerocosim/sensor_attitude_t.hpp"
#include "aerocosim/sensor_joint_t.hpp"
#include "aerocosim/sensor_position_t.hpp"

#include "cosim/bus.h"
#include "cosim/named_state.h"
#include "vehicles/pvtol_arm/channels.h"
#include "vehicles/pvtol_arm/reference_stage.h"

namespace aerocosim::pvtol_arm {

std::string Package::description() const {
  return "PVTOL aerial manipulator, rigid or elastic joint (cases RC, RG, EC, EG)";
}

void Package::declareChannels() const {
  registerChannel<sensor_position_t>(vehicle_channels::kSensorPosition);
  registerChannel<sensor_attitude_t>(vehicle_channels::kSensorAttitude);
  registerChannel<sensor_joint_t>(vehicle_channels::kSensorJoint);
  registerChannel<reference_t>(vehicle_channels::kReference);
  registerChannel<pvtol_arm_state_t>(vehicle_channels::kNamedState);
}

std::unique_ptr<ControllerCore> Package::makeControllerStage(const Scenario& s) const {
  return std::make_unique<ReferenceStage>(s);
}

std::unique_ptr<NamedState> Package::makeNamedState(const Scenario& s, Inbox& inbox) const {
  return namedStateHearing<reference_t>(s, inbox, vehicle_channels::kNamedState, "pvtol_arm_state_t",
                                        vehicle_channels::kReference);
}

}  // namespace aerocosim::pvtol_arm
