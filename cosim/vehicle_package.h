#pragma once
/// @file
/// The usual shape of a vehicle package: one class per interface of cosim/vehicle.h, each
/// constructed from the scenario. A vehicle then only names its parts, says what it is and
/// declares its channels:
///   class MyVehicle : public VehiclePackage<MyConfig, MyPlant, MySensors, MyController, MyAnalyzer, MyTabulator>
///   {...};

#include <memory>

#include "cosim/vehicle.h"

namespace aerocosim {

template <typename Config, typename Plant, typename Sensors, typename Controller, typename Analyzer, typename Tabulator>
class VehiclePackage : public Vehicle {
 public:
  std::string type() const override { return Config::kType; }
  std::shared_ptr<const VehicleConfig> read(FieldReader& section, const Scenario& run) const override {
    return Config::read(section, run);
  }
  std::unique_ptr<PlantModel> makePlant(const Scenario& s) const override { return std::make_unique<Plant>(s); }
  std::unique_ptr<MeasurementMap> makeSensors(const Scenario& s) const override { return std::make_unique<Sensors>(s); }
  std::unique_ptr<ControllerCore> makeController(const Scenario& s) const override {
    return std::make_unique<Controller>(s);
  }
  std::unique_ptr<LogAnalyzer> makeAnalyzer(const Scenario& s) const override { return std::make_unique<Analyzer>(s); }
  std::unique_ptr<LogTabulator> makeTabulator(const Scenario& s) const override {
    return std::make_unique<Tabulator>(s);
  }
};

}  // namespace aerocosim
