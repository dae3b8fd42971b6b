#include "vehicles/pvtol_arm/pvtol_vehicle.h"

#include "aerocosim/reference_t.hpp"
#include "aerocosim/sensor_attitude_t.hpp"
#include "aerocosim/sensor_joint_t.hpp"
#include "aerocosim/sensor_position_t.hpp"
#include "cosim/bus.h"
#include "vehicles/pvtol_arm/pvtol_channels.h"

namespace aerocosim {

std::string PvtolVehicle::description() const {
  return "PVTOL aerial manipulator, rigid or elastic joint (cases RC, RG, EC, EG)";
}

void PvtolVehicle::declareChannels() const {
  registerChannel<sensor_position_t>(pvtol_channels::kSensorPosition);
  registerChannel<sensor_attitude_t>(pvtol_channels::kSensorAttitude);
  registerChannel<sensor_joint_t>(pvtol_channels::kSensorJoint);
  registerChannel<reference_t>(pvtol_channels::kReference);
}

}  // namespace aerocosim
