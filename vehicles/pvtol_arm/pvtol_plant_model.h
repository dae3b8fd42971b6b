#pragma once
/// @file
/// The PVTOL aerial manipulator as a first-order plant model for the plant host:
/// x = [q, qd, work of each input], x' = [qd, qdd from the Lagrangian model (1), input power].
/// It starts hovering at the trajectory's first point (of P_M, or of the CoM for the RG/EG
/// laws), held by the true equilibrium input, as if a controller had flown it there.

#include "cosim/vehicle.h"
#include "models/pvtol_arm/pvtol_arm_params.h"
#include "vehicles/pvtol_arm/pvtol_config.h"

namespace aerocosim {

class PvtolPlantModel : public PlantModel {
 public:
  explicit PvtolPlantModel(const Scenario& s);

  int stateSize() const override { return 2 * nq_ + 3; }
  int inputSize() const override { return 3; }
  void initialState(double* x, double* u) const override;
  void derivatives(double t, const double* x, const double* u, double* xdot) const override;
  void applyLimits(const double* u_cmd, double* u_applied, int8_t* saturated) const override;
  bool afterStep(double t, double* x) override;
  void fillState(const double* x, const double* u_applied, plant_state_t& m) const override;
  std::vector<std::string> inputNames() const override;
  std::vector<std::string> configurationNames() const override;
  std::vector<std::string> velocityNames() const override;
  std::vector<std::string> extraNames() const override;

  const PvtolArmParams& trueParams() const { return truth_; }

 private:
  const PvtolConfig& config_;
  PvtolArmParams truth_;
  int nq_;
};

/// Canonical coordinate names with units: x_m[m], z_m[m], theta1[rad], theta12[rad], theta1m[rad].
std::vector<std::string> pvtolCoordinateNames(int nq, const std::string& suffix, const char* linear_unit,
                                              const char* angular_unit);

}  // namespace aerocosim
