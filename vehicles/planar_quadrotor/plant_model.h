#pragma once
/// @file
/// The planar quadrotor as a first-order plant model for the plant host:
/// x = [q (x z theta), q', work of u_t, work of u_r], x' = [q', q'' (models/planar_quadrotor/),
/// input power]. It starts hovering, level, at the trajectory's start, held by the true
/// plant's hover input [m g, 0], as if a controller had flown it there.

#include <string>
#include <vector>

#include "cosim/vehicle.h"
#include "models/planar_quadrotor/params.h"
#include "vehicles/planar_quadrotor/config.h"

namespace aerocosim::planar_quadrotor {

class Plant : public PlantModel {
 public:
  static constexpr int kStateSize = 8;

  explicit Plant(const Scenario& s);

  int stateSize() const override { return kStateSize; }
  int inputSize() const override { return 2; }
  void initialState(double* x, double* u) const override;
  void derivatives(double t, const double* x, const double* u, double* xdot) const override;
  void applyLimits(const double* u_cmd, double* u_applied, int8_t* saturated) const override;
  bool afterStep(double t, double* x) override;
  void fillState(const double* x, const double* u_applied, plant_state_t& m) const override;
  std::vector<std::string> inputNames() const override;
  std::vector<std::string> configurationNames() const override;
  std::vector<std::string> velocityNames() const override;
  std::vector<std::string> extraNames() const override;

  const Params& trueParams() const { return truth_; }

 private:
  const Config& config_;
  Params truth_;
};

}  // namespace aerocosim::planar_quadrotor
