#pragma once
/// @file
/// The omnidirectional MAV with three passive pendulum propeller links and one actively
/// tilted one (paper 001, designs PJD1 and PJD2) as a vehicle package: `vehicle.type: omni_mav`.

#include "cosim/vehicle.h"

namespace aerocosim {

class OmniVehicle : public Vehicle {
 public:
  std::string type() const override;
  std::string description() const override;
  void declareChannels() const override;
  std::shared_ptr<const VehicleConfig> read(FieldReader& section, const Scenario& run) const override;
  std::unique_ptr<PlantModel> makePlant(const Scenario& s) const override;
  std::unique_ptr<MeasurementMap> makeSensors(const Scenario& s) const override;
  std::unique_ptr<ControllerCore> makeController(const Scenario& s) const override;
  std::unique_ptr<LogAnalyzer> makeAnalyzer(const Scenario& s) const override;
};

}  // namespace aerocosim
