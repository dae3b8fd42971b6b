#include "vehicles/omni_mav/omni_vehicle.h"

#include "aerocosim/omni_attitude_t.hpp"
#include "aerocosim/omni_joints_t.hpp"
#include "aerocosim/omni_position_t.hpp"
#include "aerocosim/pose_setpoint_t.hpp"
#include "cosim/bus.h"
#include "vehicles/omni_mav/omni_analysis.h"
#include "vehicles/omni_mav/omni_channels.h"
#include "vehicles/omni_mav/omni_config.h"
#include "vehicles/omni_mav/omni_controller.h"
#include "vehicles/omni_mav/omni_plant_model.h"
#include "vehicles/omni_mav/omni_sensors.h"

namespace aerocosim {

std::string OmniVehicle::type() const { return OmniConfig::kType; }
std::string OmniVehicle::description() const {
  return "omnidirectional MAV, three passive pendulum propeller links and one tilted by servos (PJD1, PJD2)";
}
void OmniVehicle::declareChannels() const {
  registerChannel<omni_position_t>(omni_channels::kPosition);
  registerChannel<omni_attitude_t>(omni_channels::kAttitude);
  registerChannel<omni_joints_t>(omni_channels::kJoints);
  registerChannel<pose_setpoint_t>(omni_channels::kSetpoint);
}
std::shared_ptr<const VehicleConfig> OmniVehicle::read(FieldReader& section, const Scenario& run) const {
  return OmniConfig::read(section, run);
}
std::unique_ptr<PlantModel> OmniVehicle::makePlant(const Scenario& s) const { return std::make_unique<OmniPlantModel>(s); }
std::unique_ptr<MeasurementMap> OmniVehicle::makeSensors(const Scenario& s) const {
  return std::make_unique<OmniSensors>(s);
}
std::unique_ptr<ControllerCore> OmniVehicle::makeController(const Scenario& s) const {
  return std::make_unique<OmniController>(s);
}
std::unique_ptr<LogAnalyzer> OmniVehicle::makeAnalyzer(const Scenario& s) const {
  return std::make_unique<OmniAnalyzer>(s);
}

}  // namespace aerocosim
