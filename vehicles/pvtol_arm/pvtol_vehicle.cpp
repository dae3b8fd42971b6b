#include "vehicles/pvtol_arm/pvtol_vehicle.h"

#include "vehicles/pvtol_arm/pvtol_analysis.h"
#include "vehicles/pvtol_arm/pvtol_config.h"
#include "vehicles/pvtol_arm/pvtol_controller.h"
#include "vehicles/pvtol_arm/pvtol_plant_model.h"
#include "vehicles/pvtol_arm/pvtol_sensors.h"

namespace aerocosim {

std::string PvtolVehicle::type() const { return PvtolConfig::kType; }
std::string PvtolVehicle::description() const {
  return "PVTOL aerial manipulator, rigid or elastic joint (cases RC, RG, EC, EG)";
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
