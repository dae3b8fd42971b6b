#pragma once
/// @file
/// The planar quadrotor (the PVTOL of B. Yüksel, A. Franchi, "PVTOL Aerial Manipulators with a
/// Rigid or an Elastic Joint: Analysis, Control, and Comparison", 2016, HAL hal-01388462,
/// without its arm) as a vehicle package: `vehicle.type: planar_quadrotor`.

#include "cosim/vehicle_package.h"
#include "vehicles/planar_quadrotor/analysis.h"
#include "vehicles/planar_quadrotor/config.h"
#include "vehicles/planar_quadrotor/controller.h"
#include "vehicles/planar_quadrotor/plant_model.h"
#include "vehicles/planar_quadrotor/sensors.h"
#include "vehicles/planar_quadrotor/tabulator.h"

namespace aerocosim::planar_quadrotor {

class Package : public VehiclePackage<Config, Plant, Sensors, Controller, Analyzer, Tabulator> {
 public:
  std::string description() const override;
  void declareChannels() const override;
  std::unique_ptr<NamedState> makeNamedState(const Scenario& s, Inbox& inbox) const override;
};

}  // namespace aerocosim::planar_quadrotor
