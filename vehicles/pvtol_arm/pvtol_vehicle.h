#pragma once
/// @file
/// The PVTOL aerial manipulator with a rigid or elastic joint (paper 000) as a vehicle
/// package: `vehicle.type: pvtol_arm`.

#include "cosim/vehicle.h"

namespace aerocosim {

class PvtolVehicle : public Vehicle {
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
