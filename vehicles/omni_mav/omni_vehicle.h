#pragma once
/// @file
/// The omnidirectional MAV with three passive pendulum propeller links and one actively
/// tilted one (paper 001, designs PJD1 and PJD2) as a vehicle package: `vehicle.type: omni_mav`.

#include "cosim/vehicle_package.h"
#include "vehicles/omni_mav/omni_analysis.h"
#include "vehicles/omni_mav/omni_config.h"
#include "vehicles/omni_mav/omni_controller.h"
#include "vehicles/omni_mav/omni_plant_model.h"
#include "vehicles/omni_mav/omni_sensors.h"
#include "vehicles/omni_mav/omni_tabulator.h"

namespace aerocosim {

class OmniVehicle : public VehiclePackage<OmniConfig, OmniPlantModel, OmniSensors, OmniController, OmniAnalyzer,
                                           OmniTabulator> {
 public:
  std::string description() const override;
  void declareChannels() const override;
};

}  // namespace aerocosim
