#include "vehicles/pvtol_arm/pvtol_vehicle.h"

#include "aerocosim/reference_t.hpp"
#include "aerocosim/sensor_attitude_t.hpp"
#include "aerocosim/sensor_joint_t.hpp"
#include "aerocosim/sensor_position_t.hpp"
#include "cosim/bus.h"
#include "vehicles/pvtol_arm/pvtol_analysis.h"
#include "vehicles/pvtol_arm/pvtol_channels.h"
#include "vehicles/pvtol_arm/pvtol_config.h"
#include "vehicles/pvtol_arm/pvtol_controller.h"
#include "vehicles/pvtol_arm/pvtol_plant_model.h"
#include "vehicles/pvtol_arm/pvtol_sensors.h"

namespace aerocosim {

std::string PvtolVehicle::type() const { return PvtolConfig::kType; }
std::string PvtolVehicle::description() const {
  return "PVTOL aerial manipulator, rigid or elastic joint (cases RC, RG, EC, EG)";
}
void PvtolVehicle::declareChannels() const {
  registerChannel<sensor_position_t>(pvtol_channels::kSensorPosition);
  registerChannel<sensor_attitude_t>(pvtol_channels::kSensorAttitude);
  registerChannel<sensor_joint_t>(pvtol_channels::kSensorJoint);
  registerChannel<reference_t>(pvtol_channels::kReference);
}
std::shared_ptr<const VehicleConfig> PvtolVehicle::read(FieldReader& section, const Scenario& run) const {
  return PvtolConfig::read(section, run);
}
std::unique_ptr<PlantModel> PvtolVehicle::makePlant(const Scenario& s) const {
  return std::make_unique<PvtolPlantModel>(s);
}
std::unique_ptr<MeasurementMap> PvtolVehicle::makeSensors(const Scenario& s) const {
  return std::make_unique<PvtolSensors>(s);
}
std::unique_ptr<ControllerCore> PvtolVehicle::makeController(const Scenario& s) const {
  return std::make_unique<PvtolController>(s);
}
std::unique_ptr<LogAnalyzer> PvtolVehicle::makeAnalyzer(const Scenario& s) const {
  return std::make_unique<PvtolAnalyzer>(s);
}

}  // namespace aerocosim
