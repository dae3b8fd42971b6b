#pragma once
/// @file
/// The PVTOL aerial manipulator with a rigid or elastic joint (paper 000) as a vehicle
/// package: `vehicle.type: pvtol_arm`.

#include "cosim/vehicle_package.h"
#include "vehicles/pvtol_arm/pvtol_analysis.h"
#include "vehicles/pvtol_arm/pvtol_config.h"
#include "vehicles/pvtol_arm/pvtol_controller.h"
#include "vehicles/pvtol_arm/pvtol_plant_model.h"
#include "vehicles/pvtol_arm/pvtol_sensors.h"
#include "vehicles/pvtol_arm/pvtol_tabulator.h"

namespace aerocosim {

class PvtolVehicle
    : public VehiclePackage<PvtolConfig, PvtolPlantModel, PvtolSensors, PvtolController, PvtolAnalyzer,
                            PvtolTabulator> {
 public:
  std::string description() const override;
  void declareChannels() const override;
};

}  // namespace aerocosim
