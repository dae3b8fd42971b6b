#pragma once
/// @file
/// The omnidirectional MAV with three passive pendulum propeller links and one actively
/// tilted one (the omni MAV paper, designs PJD1 and PJD2) as a vehicle package: `vehicle.type: omni_mav`.

#include "cosim/vehicle_package.h"
#include "vehicles/omni_mav/analysis.h"
#include "vehicles/omni_mav/config.h"
#include "vehicles/omni_mav/controller.h"
#include "vehicles/omni_mav/plant_model.h"
#include "vehicles/omni_mav/sensors.h"
#include "vehicles/omni_mav/tabulator.h"

namespace aerocosim::omni_mav {

class Package : public VehiclePackage<Config, Plant, Sensors, Controller, Analyzer, Tabulator> {
 public:
  std::string description() const override;
  void declareChannels() const override;
  std::optional<ControllerStage> controllerStage() const override { return ControllerStage{"outer", "outer_hz", 1}; }
  std::unique_ptr<ControllerCore> makeControllerStage(const Scenario& s) const override;
  std::unique_ptr<NamedState> makeNamedState(const Scenario& s, Inbox& inbox) const override;
};

}  // namespace aerocosim::omni_mav
