#pragma once
/// @file
/// The PVTOL aerial manipulator with a rigid or elastic joint (the PVTOL paper) as a vehicle
/// package: `vehicle.type: pvtol_arm`.

#include "cosim/vehicle_package.h"
#include "vehicles/pvtol_arm/analysis.h"
#include "vehicles/pvtol_arm/config.h"
#include "vehicles/pvtol_arm/controller.h"
#include "vehicles/pvtol_arm/plant_model.h"
#include "vehicles/pvtol_arm/sensors.h"
#include "vehicles/pvtol_arm/tabulator.h"

namespace aerocosim::pvtol_arm {

class Package : public VehiclePackage<Config, Plant, Sensors, Controller, Analyzer, Tabulator> {
 public:
  std::string description() const override;
  void declareChannels() const override;
  std::optional<ControllerStage> controllerStage() const override {
    return ControllerStage{"reference", "reference_hz"};
  }
  std::unique_ptr<ControllerCore> makeControllerStage(const Scenario& s) const override;
  std::unique_ptr<NamedState> makeNamedState(const Scenario& s, Inbox& inbox) const override;
};

}  // namespace aerocosim::pvtol_arm
