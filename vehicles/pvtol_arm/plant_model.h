#pragma once
/// @file
/// The PVTOL aerial manipulator as a first-order plant model for the plant host:
/// x = [q, qd, work of each input], x' = [qd, qdd from the Lagrangian model (1), input power].
/// It starts hovering at the trajectory's first point (of P_M, or of the CoM for the RG/EG
/// laws), held by the true equilibrium input, as if a controller had flown it there.
///
/// With `vehicle.grasp` enabled x also carries the internal work (the energy the grasp adds or
/// takes that no input does), and at t_g the model switches to the link carrying the object
/// and applies the impact force over T_i (models/pvtol_arm/grasp.h); both switches
/// happen between steps and restart the integrator, and each raises an event (grasp,
/// impact_end).
///
/// With `vehicle.throw` the link carries the plan's object from the start; at the plan's t_L
/// (on a tick) the model switches back to the empty-handed link and the object flies on
/// ballistically from the end effector's true position and velocity (exact: constant gravity)
/// to the ground z_g. Events: release, then landing at the first tick at or after it lands, with
/// the distance past the end effector (the paper's d_f) as its value.

#include <vector>

#include <Eigen/Core>

#include "cosim/vehicle.h"
#include "models/pvtol_arm/params.h"
#include "vehicles/pvtol_arm/config.h"

namespace aerocosim::pvtol_arm {

class Plant : public PlantModel {
 public:
  explicit Plant(const Scenario& s);

  int stateSize() const override { return 2 * nq_ + 3 + (tracksInternalWork() ? 1 : 0); }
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
  std::vector<Event> takeEvents() override;

  const Params& trueParams() const { return truth_; }

 private:
  /// The parameters in force: the link with the object while it is held.
  const Params& now() const { return holding_ ? grasped_ : truth_; }
  /// A grasp or a throw changes the robot's mass: x carries the internal work (the energy the
  /// object brings or takes that no input does), so the energy balance still closes.
  bool tracksInternalWork() const { return config_.grasp.enabled || config_.throwing.enabled; }
  bool afterGraspStep(double t, double* x);
  bool afterThrowStep(double t, double* x);

  const Config& config_;
  Params truth_;
  int nq_;
  Params grasped_;  ///< truth_ with the object at P_E
  bool holding_ = false;
  bool impact_ = false;                                     ///< the impact force acts (t_g <= t < t_g + T_i)
  Eigen::Vector2d impact_force_ = Eigen::Vector2d::Zero();  ///< [N, world] at P_E
  std::vector<Event> events_;
  bool released_ = false, landed_ = false;
  double landing_t_ = 0.0;    ///< [s] when the thrown object reaches z_g
  double landing_x_ = 0.0;    ///< [m] where
  double release_x_e_ = 0.0;  ///< [m] x of the end effector at the release
};

/// Canonical coordinate names with units: x_m[m], z_m[m], theta1[rad], theta12[rad], theta1m[rad].
std::vector<std::string> coordinateNames(int nq, const std::string& suffix, const char* linear_unit,
                                         const char* angular_unit);

}  // namespace aerocosim::pvtol_arm
